#pragma once
// Where a world's movers are at a time. A mover's place depends on the time alone, so a lockstep
// run with movers is as repeatable as one without.

#include <array>
#include <vector>

#include "sim/world.hpp"

namespace gpmppi::sim {

/// A mover at a time: its centre [m], heading [rad] and velocity [m/s].
struct MoverPose {
  double x = 0, y = 0, yaw = 0, vx = 0, vy = 0;
};

/// The polyline a mover walks at its speed: a segment back and forth; a loop, or a walk's
/// waypoints (drawn from its seed inside its region), round and round.
class MoverPath {
 public:
  explicit MoverPath(const Motion& motion);
  MoverPose at(double t) const;
  /// The corners of the polyline, the first again at the end when it is closed.
  const std::vector<std::array<double, 2>>& corners() const { return corners_; }

 private:
  std::vector<std::array<double, 2>> corners_;
  std::vector<double> along_;  // distance along the polyline at each corner [m]
  bool back_and_forth_ = false;
  double speed_ = 0;
};

/// Every mover of a world, placed at a time.
class Movers {
 public:
  explicit Movers(const std::vector<Mover>& movers);
  void place(double t);
  const std::vector<Mover>& movers() const { return movers_; }
  const std::vector<MoverPath>& paths() const { return paths_; }
  /// Where each mover is at the last time placed.
  const std::vector<MoverPose>& poses() const { return poses_; }
  bool empty() const { return movers_.empty(); }

 private:
  std::vector<Mover> movers_;
  std::vector<MoverPath> paths_;
  std::vector<MoverPose> poses_;
};

/// A walk's waypoints: this many, then it starts again from the first.
inline constexpr int kWalkWaypoints = 64;

}  // namespace gpmppi::sim
