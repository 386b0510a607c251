#pragma once
// Named sets of the planner's parameters, defined here once (docs/paper.md lists each change):
//   gpmppi   the defaults: the paper's method plus this project's changes
//   paper    the paper's planner and nothing else (the costmap's radii are the costmap's params:
//            docs/measurements.md gives the --costmap that goes with it)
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
