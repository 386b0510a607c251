#pragma once
// What MPPI steers to (Section III-C): the goal (MPPI, log-MPPI), always the GP subgoal (GP-MPPI
// simple mode), or the goal with the subgoal taking over while the robot is about to stall
// (GP-MPPI recovery mode).

#include <optional>
#include <string>
#include <vector>

#include "mppi/optimizer.hpp"

namespace gpmppi::mppi {

enum class Controller { kMppi, kLogMppi, kGpMppiSm, kGpMppiRm };
/// "mppi", "log_mppi", "gp_mppi_sm", "gp_mppi_rm"; throws std::invalid_argument otherwise.
Controller parse_controller(const std::string& name);

enum class Mode { kDirect = 0, kSimple = 1, kRecovery = 2 };  ///< as Plan.mode

struct GuidanceParams {
  double u_th = 0.55;  ///< RM engages while the mean |v| of the optimal sequence is below [m/s]
  double goal_radius = 1.0;  ///< RM never engages this close to the goal [m]
  int hysteresis =
      0;  ///< once engaged, RM stays for at least this many cycles (0: none, as the paper)

  std::vector<std::string> validate() const;
};

class Guidance {
 public:
  Guidance(Controller controller, const GuidanceParams& params);
  /// The target of the next cycle. mean_speed is mu_u of the previous cycle; subgoal is the latest
  /// GP recommendation, if any.
  Target choose(double x, double y, const Target& goal, const std::optional<Target>& subgoal,
                double mean_speed);
  Mode mode() const { return mode_; }

 private:
  Controller controller_;
  GuidanceParams params_;
  Mode mode_ = Mode::kDirect;
  int engaged_for_ = 0;
};

}  // namespace gpmppi::mppi
