#pragma once
// Named sets of planner parameters, defined here once (docs/paper.md):
//   gpmppi   the defaults: the paper's method plus this project's navigation changes
//            (crash_stop_time, primitive_speeds, crash_level, proximity_cost, q_distance,
//            approach_radius,
//            RM hysteresis, sm_goal_radius, the escape once stalled; the costmap's
//            inflation_radius of 0.6 m)
//   paper    the paper's method and nothing else
//   authors  the paper plus the released code's choices (dt-scaled cost, 0.6 clamp, heading aim)

#include <string>
#include <vector>

#include "mppi/escape.hpp"
#include "mppi/guidance.hpp"
#include "mppi/params.hpp"

namespace gpmppi::mppi {

const std::vector<std::string>& preset_names();
/// Sets, on structs holding their defaults, the fields preset `name` changes; false for an
/// unknown name.
bool apply_preset(const std::string& name, MppiParams& mppi, GuidanceParams& guidance,
                  EscapeParams& escape);

}  // namespace gpmppi::mppi
