#include "mppi/guidance.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace gpmppi::mppi {

Controller parse_controller(const std::string& name) {
  if (name == "mppi") return Controller::kMppi;
  if (name == "log_mppi") return Controller::kLogMppi;
  if (name == "gp_mppi_sm") return Controller::kGpMppiSm;
  if (name == "gp_mppi_rm") return Controller::kGpMppiRm;
  throw std::invalid_argument("controller (" + name +
                              ") must be mppi, log_mppi, gp_mppi_sm or gp_mppi_rm");
}

std::vector<std::string> GuidanceParams::validate() const {
  std::vector<std::string> out;
  auto require = [&](bool ok, const char* field, double v, const char* must) {
    if (!ok) {
      std::ostringstream s;
      s << "guidance." << field << " (" << v << ") must be " << must;
      out.push_back(s.str());
    }
  };
  require(std::isfinite(u_th) && u_th >= 0, "u_th", u_th, ">= 0");
  require(std::isfinite(goal_radius) && goal_radius >= 0, "goal_radius", goal_radius, ">= 0");
  require(hysteresis >= 0, "hysteresis", hysteresis, ">= 0");
  return out;
}

Guidance::Guidance(Controller controller, const GuidanceParams& params)
    : controller_(controller), params_(params) {}

Target Guidance::choose(double x, double y, const Target& goal,
                        const std::optional<Target>& subgoal, double mean_speed) {
  switch (controller_) {
    case Controller::kMppi:
    case Controller::kLogMppi:
      mode_ = Mode::kDirect;
      return goal;
    case Controller::kGpMppiSm:
      mode_ = subgoal ? Mode::kSimple : Mode::kDirect;
      return subgoal ? *subgoal : goal;
    case Controller::kGpMppiRm: {
      const bool far = std::hypot(goal.x - x, goal.y - y) > params_.goal_radius;
      const bool slow = mean_speed < params_.u_th;
      const bool held = mode_ == Mode::kRecovery && engaged_for_ < params_.hysteresis;
      if (subgoal && far && (slow || held)) {
        engaged_for_ = mode_ == Mode::kRecovery ? engaged_for_ + 1 : 1;
        mode_ = Mode::kRecovery;
        return *subgoal;
      }
      mode_ = Mode::kDirect;
      engaged_for_ = 0;
      return goal;
    }
  }
  return goal;
}

}  // namespace gpmppi::mppi
