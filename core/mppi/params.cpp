#include "mppi/params.hpp"

#include <cmath>
#include <sstream>

namespace gpmppi::mppi {

std::vector<std::string> MppiParams::validate() const {
  std::vector<std::string> out;
  auto require = [&](bool ok, const char* field, double v, const char* must) {
    if (!ok) {
      std::ostringstream s;
      s << "mppi." << field << " (" << v << ") must be " << must;
      out.push_back(s.str());
    }
  };
  auto positive = [&](const char* field, double v) {
    require(std::isfinite(v) && v > 0, field, v, "> 0");
  };
  require(samples >= 2 && samples <= 65536, "samples", samples, "in 2..65536");
  require(horizon >= 2 && horizon <= 1000, "horizon", horizon, "in 2..1000");
  positive("dt", dt);
  positive("lambda", lambda);
  positive("sigma_v", sigma_v);
  positive("sigma_w", sigma_w);
  positive("log_sigma_v", log_sigma_v);
  positive("log_sigma_w", log_sigma_w);
  require(std::isfinite(log_mu_y) && std::abs(log_mu_y) < 10, "log_mu_y", log_mu_y, "in (-10, 10)");
  require(std::isfinite(log_s_y) && log_s_y >= 0 && log_s_y < 3, "log_s_y", log_s_y, "in [0, 3)");
  require(std::isfinite(nu) && nu >= 1, "nu", nu, ">= 1");
  require(std::isfinite(q_x) && q_x >= 0, "q_x", q_x, ">= 0");
  require(std::isfinite(q_y) && q_y >= 0, "q_y", q_y, ">= 0");
  require(std::isfinite(q_yaw) && q_yaw >= 0, "q_yaw", q_yaw, ">= 0");
  require(std::isfinite(crash_cost) && crash_cost >= 0, "crash_cost", crash_cost, ">= 0");
  positive("footprint_half", footprint_half);
  positive("max_linear", max_linear);
  positive("max_angular", max_angular);
  require(sg_window == 0 || (sg_window % 2 == 1 && sg_window >= 3 && sg_window <= horizon * 2 - 1),
          "sg_window", sg_window, "0 or odd, >= 3 and < 2 * horizon");
  require(sg_order >= 0 && (sg_window == 0 || sg_order < sg_window), "sg_order", sg_order,
          ">= 0 and < sg_window");
  require(threads >= 1 && threads <= 64, "threads", threads, "in 1..64");
  require(rollout_clamp > 0 && rollout_clamp <= 1, "rollout_clamp", rollout_clamp, "in (0, 1]");
  require(std::isfinite(q_yaw_heading) && q_yaw_heading >= 0, "q_yaw_heading", q_yaw_heading,
          ">= 0");
  return out;
}

}  // namespace gpmppi::mppi
