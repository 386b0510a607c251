#include "sim/diff_drive.hpp"

#include <algorithm>
#include <cmath>

#include "config/violations.hpp"

namespace gpmppi::sim {

std::vector<std::string> DiffDriveParams::validate() const {
  return config::range_violations(*this, "base");
}

DiffDrive::DiffDrive(const DiffDriveParams& params, const BaseState& start)
    : params_(params), state_(start) {}

bool DiffDrive::command(double v, double omega, double t) {
  if (!std::isfinite(v) || !std::isfinite(omega)) {
    cmd_v_ = 0;
    cmd_omega_ = 0;
    cmd_time_ = t;
    return false;
  }
  cmd_v_ = std::clamp(v, -params_.max_linear, params_.max_linear);
  cmd_omega_ = std::clamp(omega, -params_.max_angular, params_.max_angular);
  cmd_time_ = t;
  return true;
}

void DiffDrive::step(double t, double dt) {
  const bool fresh = t - cmd_time_ <= params_.command_timeout;
  const double target_v = fresh ? cmd_v_ : 0.0;
  const double target_omega = fresh ? cmd_omega_ : 0.0;
  const double dv = params_.max_linear_accel * dt, dw = params_.max_angular_accel * dt;
  state_.v += std::clamp(target_v - state_.v, -dv, dv);
  state_.omega += std::clamp(target_omega - state_.omega, -dw, dw);
  const double v = state_.v, w = state_.omega;
  if (std::abs(w) < 1e-9) {
    state_.x += v * dt * std::cos(state_.yaw);
    state_.y += v * dt * std::sin(state_.yaw);
  } else {
    const double yaw1 = state_.yaw + w * dt;
    state_.x += v / w * (std::sin(yaw1) - std::sin(state_.yaw));
    state_.y -= v / w * (std::cos(yaw1) - std::cos(state_.yaw));
    state_.yaw = yaw1;
  }
  state_.yaw = std::remainder(state_.yaw, 2 * M_PI);
  if (state_.yaw <= -M_PI) state_.yaw += 2 * M_PI;
}

}  // namespace gpmppi::sim
