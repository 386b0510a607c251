#include "mppi/params.hpp"

#include <cmath>

#include "config/violations.hpp"
#include "mppi/kernels.hpp"

namespace gpmppi::mppi {

std::vector<std::string> MppiParams::validate() const {
  config::Violations v("mppi");
  config::check_ranges(*this, v);
  v.require(
      sg_window == 0 || (sg_window % 2 == 1 && sg_window >= 3 && sg_window <= horizon * 2 - 1),
      "sg_window", sg_window, kSgWindowRule);
  v.require(sg_order >= 0 && (sg_window == 0 || sg_order < sg_window), "sg_order", sg_order,
            kSgOrderRule);
  const bool room =
      1 + kernels::primitive_rollouts(primitive_speeds, primitive_pivots) + way_rollouts < samples;
  v.require(primitive_speeds >= 0 && room, "primitive_speeds", primitive_speeds, kPrimitivesRule);
  v.require(std::isfinite(align_radius) && align_radius >= 0 && align_radius <= approach_radius,
            "align_radius", align_radius, kAlignRule);
  return v.take();
}

}  // namespace gpmppi::mppi
