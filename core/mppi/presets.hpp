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

enum class Preset { kGpmppi, kPaper, kAuthors };
/// "gpmppi", "paper", "authors", in the order of Preset.
const std::vector<std::string>& preset_names();
/// Sets, on structs holding their defaults, the fields the preset changes.
void apply_preset(Preset preset, MppiParams& mppi, GuidanceParams& guidance, EscapeParams& escape);

}  // namespace gpmppi::mppi
