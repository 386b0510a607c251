#pragma once
// What the planner does once the robot has stood still: it looks on the costmap for the shortest
// way to its target that the footprint's centre can take clear of the inscribed band (a
// wavefront from the target, unknown cells free), and steers to a point along it for a while.
// Standing still can beat every sampled and primitive motion in clutter (each long enough to
// gain meets an obstacle within the horizon); a point on the way, near and clear, is a target
// toward which moving wins.

#include <optional>
#include <string>
#include <vector>

#include "config/field.hpp"
#include "mppi/optimizer.hpp"

namespace gpmppi::mppi {

struct EscapeParams {
  /// The robot has stood still when it has moved less than stall_distance and turned less than
  /// stall_turn over the last stall_time (0: never recover, the paper).
  double stall_time = 2.0;       ///< [s]
  double stall_distance = 0.05;  ///< [m]
  double stall_turn = 0.2;       ///< [rad]
  /// The point steered to lies this far along the way (or at its end, when nearer).
  double lookahead = 1.2;  ///< [m]
  /// Escape lasts until the robot is release_distance from where it stood, or release_time.
  double release_distance = 1.0;  ///< [m]
  double release_time = 6.0;      ///< [s]
  /// A cell on the way costs its length times 1 + clearance_weight * (its cost / 253): the way
  /// keeps to the middle of a gap.
  double clearance_weight = 2.0;

  std::vector<std::string> validate() const;
  template <class V>
  void visit(V& v) {
    using namespace config;
    v("stall_time", stall_time, ge(0, "s"));
    v("stall_distance", stall_distance, ge(0, "m"));
    v("stall_turn", stall_turn, ge(0, "rad"));
    v("lookahead", lookahead, gt(0, "m"));
    v("release_distance", release_distance, gt(0, "m"));
    v("release_time", release_time, gt(0, "s"));
    v("clearance_weight", clearance_weight, ge(0));
  }
};

/// The way on a map: cells the centre may take are those below `passable` (the inscribed cost);
/// the target outside the map is reached through the map's edge (the straight line beyond it
/// counts). Cells [j * width + i] of the way from the cell of (x, y), first to last; empty when
/// there is none.
std::vector<int> way_on_map(const CrashMap& map, double x, double y, const Target& target,
                            float passable, double clearance_weight);

class Escape {
 public:
  explicit Escape(const EscapeParams& params);
  /// Called every cycle at time t [s] from the pose, toward target over map: the point to steer
  /// to instead while recovering, else nothing.
  std::optional<Target> update(double t, double x, double y, double yaw, const Target& target,
                               const CrashMap& map);
  bool active() const { return active_; }
  /// Forgets the pose history (a new goal).
  void reset();

 private:
  EscapeParams params_;
  struct Stamped {
    double t, x, y, yaw;
  };
  std::vector<Stamped> history_;  ///< the last stall_time of poses, oldest first
  bool active_ = false;
  double since_ = 0, from_x_ = 0, from_y_ = 0;  ///< when and where the escape began
};

}  // namespace gpmppi::mppi
