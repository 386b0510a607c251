#pragma once
// MPPI parameters (Section II-B and IV of the paper; docs/paper.md). Defaults are the paper's.

#include <cstdint>
#include <string>
#include <vector>

namespace gpmppi::mppi {

enum class Sampler {
  kGaussian,         ///< MPPI: du ~ N(0, Sigma_u)
  kNormalLogNormal,  ///< log-MPPI: du = sigma_n * z * exp(y), z ~ N(0, 1), y ~ N(mu_y, s_y)
};

struct MppiParams {
  int samples = 2528;    ///< rollouts M (a multiple of 16 is fastest)
  int horizon = 180;     ///< steps N
  double dt = 1.0 / 30;  ///< [s]
  Sampler sampler = Sampler::kGaussian;
  double lambda = 0.572;   ///< inverse temperature (log-MPPI: 0.169)
  double sigma_v = 0.152;  ///< noise std of v [m/s] (Sigma_u = diag(0.023, 0.028))
  double sigma_w = 0.166;  ///< noise std of omega [rad/s]
  /// log-MPPI: the normal part's std sigma_n, and the mean and std of y, the normal whose
  /// exponential multiplies it. The authors' code has mu_y 1.0233, s_y 0.2220: with these the std
  /// of du is sigma_n exp(mu_y + s_y^2) = (0.131, 0.137), the figure docs/paper.md gives.
  double log_sigma_v = 0.045, log_sigma_w = 0.047;
  double log_mu_y = 1.0233, log_s_y = 0.2220;
  double nu = 1200;                          ///< exploration variance; gamma_u = (nu - 1) / (2 nu)
  double q_x = 2.5, q_y = 2.5, q_yaw = 5.0;  ///< Q
  double crash_cost = 1000;      ///< added per step while a footprint point is on an occupied cell
  double footprint_half = 0.22;  ///< footprint points at +-this along the body axes [m]
  double max_linear = 1.5;       ///< [m/s]
  double max_angular = 2.0;      ///< [rad/s]
  int sg_window = 51;            ///< Savitzky–Golay window (odd), 0 = no smoothing
  int sg_order = 2;
  int threads = 2;  ///< results do not depend on it
  std::uint64_t seed = 1;

  // The authors' released code, as options (docs/paper.md):
  bool dt_scaled_cost = false;  ///< multiply each step's cost by dt
  /// Once a rollout's footprint has hit, every later step of it pays the crash cost too (a crash
  /// ends a real robot's run). Off: the paper's cost, under which a rollout that crosses a thin
  /// wall pays only for the steps inside it.
  bool crash_persists = false;
  double rollout_clamp = 1.0;  ///< over-limit sampled controls become rollout_clamp * limit
  bool aim_heading = false;    ///< yaw target = bearing to the target (flipped by pi when
                               ///< behind), goal yaw within 0.35 m; yaw weight then q_yaw_heading
  double q_yaw_heading = 30;
  bool hold_last_control = false;  ///< re-initialise u_{N-1} to u_{N-2} instead of 0

  double gamma_u() const { return (nu - 1) / (2 * nu); }
  std::vector<std::string> validate() const;
};

}  // namespace gpmppi::mppi
