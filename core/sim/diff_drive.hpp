#pragma once
// Differential-drive kinematics of a Jackal-like base, with the base driver's command time-out.

#include <string>
#include <vector>

#include "config/field.hpp"

namespace gpmppi::sim {

struct DiffDriveParams {
  double max_linear = 1.5;          ///< |v| limit [m/s]
  double max_angular = 2.0;         ///< |omega| limit [rad/s]
  double max_linear_accel = 20.0;   ///< [m/s^2] (Jackal's controller default)
  double max_angular_accel = 25.0;  ///< [rad/s^2]
  double command_timeout = 0.25;    ///< no command for this long: stop [s]

  template <class V>
  void visit(V& v) {
    using namespace config;
    v("max_linear", max_linear, gt(0, "m/s"));
    v("max_angular", max_angular, gt(0, "rad/s"));
    v("max_linear_accel", max_linear_accel, gt(0, "m/s^2"));
    v("max_angular_accel", max_angular_accel, gt(0, "rad/s^2"));
    v("command_timeout", command_timeout, gt(0, "s"));
  }

  std::vector<std::string> validate() const;
};

struct BaseState {
  double x = 0, y = 0, yaw = 0;  ///< pose [m, rad], yaw wrapped to (-pi, pi]
  double v = 0, omega = 0;       ///< body velocities [m/s, rad/s]
};

class DiffDrive {
 public:
  DiffDrive(const DiffDriveParams& params, const BaseState& start);

  /// A velocity command received at time t [s]; values beyond the limits are saturated, as the
  /// base driver does. A non-finite command is refused (returns false) and stops the base.
  bool command(double v, double omega, double t);
  /// Advances to time t + dt: velocities move toward the command within the acceleration limits
  /// (toward zero once the command is older than command_timeout), then the pose follows the arc.
  void step(double t, double dt);

  const BaseState& state() const { return state_; }

 private:
  DiffDriveParams params_;
  BaseState state_;
  double cmd_v_ = 0, cmd_omega_ = 0;
  double cmd_time_ = -1e300;
};

}  // namespace gpmppi::sim
