#pragma once
// How a trial ends: reached, collided, stuck (no progress toward the goal), or timed out.

#include <string>
#include <vector>

#include "config/field.hpp"
#include "sim/diff_drive.hpp"
#include "sim/scene.hpp"

namespace gpmppi::sim {

/// How an episode ends (the values of gpmppi_msgs/Episode's outcome). kCollided is the robot's
/// fault: it drove into an obstacle, or toward a mover that met it; kStruck is a mover's: it ran
/// into the robot standing still or moving away. kStalled and kStopped are the simulator's (no
/// command in lockstep; ended from outside), not the episode's own judgement.
enum class Outcome {
  kRunning,
  kReached,
  kCollided,
  kStuck,
  kTimedOut,
  kStalled,
  kStopped,
  kStruck
};
const char* to_string(Outcome outcome);

struct EpisodeParams {
  double reach_distance = 0.25;  ///< [m]
  double reach_yaw = 0.15;       ///< [rad]
  /// Stuck: the distance to the goal has not shrunk by stuck_progress within stuck_time.
  double stuck_time = 15.0;      ///< [s]
  double stuck_progress = 0.5;   ///< [m]
  double time_limit = 300.0;     ///< [s]
  double footprint_half = 0.22;  ///< the footprint is a square of twice this side [m]
  double body_height = 0.5;      ///< the body spans [0.05, body_height] above the ground [m]

  template <class V>
  void visit(V& v) {
    using namespace config;
    v("reach_distance", reach_distance, gt(0, "m"));
    v("reach_yaw", reach_yaw, gt(0, "rad"));
    v("stuck_time", stuck_time, gt(0, "s"));
    v("stuck_progress", stuck_progress, gt(0, "m"));
    v("time_limit", time_limit, gt(0, "s"));
    v("footprint_half", footprint_half, gt(0, "m"));
    v("body_height", body_height, gt(0.05, "m"));
  }

  std::vector<std::string> validate() const;
};

/// Where an episode ends [m, m, rad].
struct Goal {
  double x = 0, y = 0, yaw = 0;
};

class Episode {
 public:
  Episode(const EpisodeParams& params, const Goal& goal);
  /// The outcome once the robot is at state at time t [s]; stays final once not kRunning.
  Outcome update(double t, const BaseState& state, const Scene& scene);
  Outcome outcome() const { return outcome_; }
  /// True when the footprint's square at that pose (edges or area) meets a static obstacle.
  bool collides(const BaseState& state, const Scene& scene) const;
  /// Highest speed toward a mover [m/s] at which meeting it is still the mover's fault.
  static constexpr double kFleeing = 0.05;

 private:
  EpisodeParams params_;
  Goal goal_;
  Outcome outcome_ = Outcome::kRunning;
  double best_distance_ = 1e300;
  double best_time_ = 0;
};

}  // namespace gpmppi::sim
