#include "mppi/guidance.hpp"

#include <cmath>
#include <stdexcept>

#include "config/violations.hpp"

namespace gpmppi::mppi {

const std::vector<std::string>& controller_names() {
  static const std::vector<std::string> names{"mppi", "log_mppi", "gp_mppi_sm", "gp_mppi_rm"};
  return names;
}

Controller parse_controller(const std::string& name) {
  const auto& names = controller_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<Controller>(i);
  }
  throw std::invalid_argument("controller (" + name +
                              ") must be mppi, log_mppi, gp_mppi_sm or gp_mppi_rm");
}

Sampler sampler_of(Controller controller) {
  return controller == Controller::kLogMppi ? Sampler::kNormalLogNormal : Sampler::kGaussian;
}

std::vector<std::string> GuidanceParams::validate() const {
  config::Violations v("guidance");
  v.require(std::isfinite(u_th) && u_th >= 0, "u_th", u_th, ">= 0");
  v.require(std::isfinite(goal_radius) && goal_radius >= 0, "goal_radius", goal_radius, ">= 0");
  v.require(hysteresis >= 0, "hysteresis", hysteresis, ">= 0");
  v.require(std::isfinite(sm_goal_radius) && sm_goal_radius >= 0, "sm_goal_radius", sm_goal_radius,
            ">= 0");
  return v.take();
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
    case Controller::kGpMppiSm: {
      const bool near = std::hypot(goal.x - x, goal.y - y) < params_.sm_goal_radius;
      mode_ = subgoal && !near ? Mode::kSimple : Mode::kDirect;
      return mode_ == Mode::kSimple ? *subgoal : goal;
    }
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
