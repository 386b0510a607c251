#pragma once
// Between planner messages and core MPPI types; every incoming message is checked here.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mppi/guidance.hpp"
#include "mppi/optimizer.hpp"
#include "runtime/component/bounds.hpp"

namespace gpmppi_msgs::msg {
class Odometry;
class Costmap;
class Subgoal;
class Goal;
class Plan;
}  // namespace gpmppi_msgs::msg

namespace gpmppi::planner {

struct Pose {
  double x = 0, y = 0, yaw = 0;
};

/// What the planner accepts besides positions within runtime::kWorldExtent: headings within
/// kMaxYaw (an unwrapped yaw of 1,600 turns), speeds within kMaxSpeed (m/s and rad/s), costmap
/// cells up to kMaxResolution. Finite but larger values (yaw = 1e30) made every rollout's cost
/// non-finite.
using runtime::kWorldExtent;
inline constexpr double kMaxYaw = 1e4;        ///< [rad]
inline constexpr double kMaxSpeed = 100;      ///< [m/s], [rad/s]
inline constexpr double kMaxResolution = 10;  ///< [m/cell]

/// Each returns an error text (what is wrong) or nothing when the message is usable.
std::optional<std::string> check(const gpmppi_msgs::msg::Odometry& m);
std::optional<std::string> check(const gpmppi_msgs::msg::Costmap& m);
std::optional<std::string> check(const gpmppi_msgs::msg::Subgoal& m);
std::optional<std::string> check(const gpmppi_msgs::msg::Goal& m);

Pose from_message(const gpmppi_msgs::msg::Odometry& m);
mppi::Target from_message(const gpmppi_msgs::msg::Goal& m);
/// The recommended subgoal (a frontier, or the goal in sight), then the other candidates by
/// ascending cost (yaw 0: the planner faces a subgoal along its bearing); empty when the message
/// says neither was found.
std::vector<mppi::Candidate> from_message(const gpmppi_msgs::msg::Subgoal& m);
/// Occupied = any cell > 0 but unknown (255), which counts as free (the paper's rule).
void to_crash_map(const gpmppi_msgs::msg::Costmap& m, mppi::CrashMap& out);

/// What one cycle planned: its result, the poses of the plan (Optimizer::predict) and of the
/// sampled rollouts shown (Optimizer::sampled_rollouts, every rollout_stride-th step).
struct PlanOf {
  std::int64_t stamp_ns = 0;
  mppi::Mode mode = mppi::Mode::kDirect;
  mppi::Target target;
  const mppi::StepResult& result;
  const std::vector<std::array<float, 3>>& poses;
  const std::vector<std::array<float, 3>>& rollouts;
  int rollout_stride = 1;
};
void to_message(const PlanOf& plan, gpmppi_msgs::msg::Plan& m);

}  // namespace gpmppi::planner
