#pragma once
// What the planner does once the robot has stood still: it steers to a point along the costmap's
// shortest way to its target (way.hpp) for a while.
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
  }
};

class Escape {
 public:
  explicit Escape(const EscapeParams& params);
  /// Called every cycle at time t [s] with the pose: whether the robot is escaping (it stood still
  /// for stall_time and has not yet moved release_distance or spent release_time since).
  bool update(double t, double x, double y, double yaw);
  /// While escaping, the point to steer to instead of target, along way (to the target), and way
  /// cut there; nothing when the way has no step.
  std::optional<Target> point(const Target& target, Way& way) const;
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
