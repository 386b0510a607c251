#include "mppi/params.hpp"

#include <cmath>

#include "config/violations.hpp"
#include "mppi/kernels.hpp"

namespace gpmppi::mppi {

std::vector<std::string> MppiParams::validate() const {
  config::Violations v("mppi");
  auto positive = [&](const char* field, double x) {
    v.require(std::isfinite(x) && x > 0, field, x, "> 0");
  };
  auto non_negative = [&](const char* field, double x) {
    v.require(std::isfinite(x) && x >= 0, field, x, ">= 0");
  };
  v.require(samples >= 2 && samples <= 65536, "samples", samples, "in 2..65536");
  v.require(horizon >= 2 && horizon <= 1000, "horizon", horizon, "in 2..1000");
  positive("dt", dt);
  positive("lambda", lambda);
  positive("log_lambda", log_lambda);
  positive("sigma_v", sigma_v);
  positive("sigma_w", sigma_w);
  positive("log_sigma_v", log_sigma_v);
  positive("log_sigma_w", log_sigma_w);
  v.require(std::isfinite(log_mu_y) && std::abs(log_mu_y) < 10, "log_mu_y", log_mu_y,
            "in (-10, 10)");
  v.require(std::isfinite(log_s_y) && log_s_y >= 0 && log_s_y < 3, "log_s_y", log_s_y, "in [0, 3)");
  v.require(std::isfinite(nu) && nu >= 1, "nu", nu, ">= 1");
  non_negative("q_x", q_x);
  non_negative("q_y", q_y);
  non_negative("q_yaw", q_yaw);
  non_negative("crash_cost", crash_cost);
  positive("footprint_half", footprint_half);
  positive("max_linear", max_linear);
  positive("max_angular", max_angular);
  v.require(
      sg_window == 0 || (sg_window % 2 == 1 && sg_window >= 3 && sg_window <= horizon * 2 - 1),
      "sg_window", sg_window, "0 or odd, >= 3 and < 2 * horizon");
  v.require(sg_order >= 0 && (sg_window == 0 || sg_order < sg_window), "sg_order", sg_order,
            ">= 0 and < sg_window");
  v.require(threads >= 1 && threads <= 64, "threads", threads, "in 1..64");
  v.require(seed >= 0, "seed", seed, ">= 0");
  v.require(primitive_speeds >= 0 &&
                1 + kernels::primitive_rollouts(primitive_speeds, primitive_pivots) < samples,
            "primitive_speeds", primitive_speeds,
            ">= 0 and leave room: 1 + 17 * (primitive_speeds + primitive_pivots) < samples");
  non_negative("crash_stop_time", crash_stop_time);
  non_negative("primitive_turn_time", primitive_turn_time);
  v.require(std::isfinite(crash_level) && crash_level > 0 && crash_level <= 254, "crash_level",
            crash_level, "in (0, 254]");
  non_negative("proximity_cost", proximity_cost);
  non_negative("q_distance", q_distance);
  non_negative("approach_radius", approach_radius);
  v.require(std::isfinite(align_radius) && align_radius >= 0 && align_radius <= approach_radius,
            "align_radius", align_radius, "in [0, approach_radius]");
  v.require(rollout_clamp > 0 && rollout_clamp <= 1, "rollout_clamp", rollout_clamp, "in (0, 1]");
  non_negative("q_yaw_heading", q_yaw_heading);
  return v.take();
}

}  // namespace gpmppi::mppi
