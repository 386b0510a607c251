#pragma once
// MPPI parameters (Section II-B and IV of the paper; docs/paper.md). Defaults are the paper's
// except where a field says otherwise; presets.hpp names the paper's and the authors' sets.

#include <cstdint>
#include <string>
#include <vector>

#include "config/field.hpp"

namespace gpmppi::mppi {

enum class Sampler {
  kGaussian,         ///< MPPI: du ~ N(0, Sigma_u)
  kNormalLogNormal,  ///< log-MPPI: du = sigma_n * z * exp(y), z ~ N(0, 1), y ~ N(mu_y, s_y)
};

struct MppiParams {
  int samples = 2528;         ///< rollouts M (a multiple of 16 is fastest)
  int horizon = 180;          ///< steps N
  double dt = 1.0 / 30;       ///< control period [s]; the planner's realtime rate is 1 / dt
  double lambda = 0.572;      ///< inverse temperature of MPPI's Gaussian sampler
  double log_lambda = 0.169;  ///< inverse temperature of log-MPPI's normal–log-normal sampler
  double sigma_v = 0.152;     ///< noise std of v [m/s] (Sigma_u = diag(0.023, 0.028))
  double sigma_w = 0.166;     ///< noise std of omega [rad/s]
  /// log-MPPI: the normal part's std sigma_n, and the mean and std of y, the normal whose
  /// exponential multiplies it. The authors' code has mu_y 1.0233, s_y 0.2220: with these the std
  /// of du is sigma_n exp(mu_y + s_y^2) = (0.131, 0.137), the figure docs/paper.md gives.
  double log_sigma_v = 0.045, log_sigma_w = 0.047;
  double log_mu_y = 1.0233, log_s_y = 0.2220;
  double nu = 1200;                          ///< exploration variance; gamma_u = (nu - 1) / (2 nu)
  double q_x = 2.5, q_y = 2.5, q_yaw = 5.0;  ///< Q
  double crash_cost = 1000;                  ///< paid per step in collision
  double footprint_half = 0.22;              ///< half the side of the square footprint [m]
  double max_linear = 1.5;                   ///< [m/s]
  double max_angular = 2.0;                  ///< [rad/s]
  int sg_window = 51;                        ///< Savitzky–Golay window (odd), 0 = no smoothing
  int sg_order = 2;
  int threads = 2;  ///< results do not depend on it
  int seed = 1;     ///< of the noise stream (>= 0)

  // Beyond the paper (docs/paper.md; the preset "paper" turns them off):
  /// A rollout whose footprint touches a lethal cell within this time [s] stops there and pays
  /// crash_cost for that step and every later one, so that no plan goes through a wall it is
  /// about to meet; later touches pay as in the paper (0), since they will be planned again. Only
  /// a touch after a free step stops a rollout: one that starts in contact may leave.
  double crash_stop_time = 2.0;
  /// Motion primitives: 17 * primitive_speeds rollouts after rollout 0 hold a fixed speed
  /// (0, 1/n, … (n-1)/n of max_linear) until they have covered the distance to the target, then
  /// stop; they turn at one of 17 rates over -max..max angular for primitive_turn_time, then drive
  /// straight. The noise alone turns a rollout by some 0.03 rad a second, too little to brake
  /// before a wall seen late or to find a corner's turn (docs/paper.md).
  int primitive_speeds = 3;
  /// 17 more primitives turn in place at one of the 17 rates for primitive_turn_time, then drive
  /// at max_linear / primitive_speeds: between a wall ahead and one beside, every primitive that
  /// turns while it drives touched one, and standing still won for 30 s.
  bool primitive_pivots = true;
  /// A footprint point on a cell whose cost (costmap_2d's units: 254 lethal, 253 inscribed) is
  /// at least crash_level is a crash: 254, only the obstacles, as the episode judges a collision;
  /// the inscribed band then pays proximity (the paper: 1, any cell > 0; docs/paper.md says why).
  double crash_level = 254;
  /// The rollouts' square is the footprint grown on every side by footprint_padding (nav2's
  /// footprint_padding) plus padding_per_speed times the step's |v|: what the robot drives departs
  /// from the rollout that chose it more the faster it goes (unpadded, plain MPPI clipped a
  /// cell's corner by 1.5 mm at 1.2 m/s), while a door 8 cm wider than the robot is threaded
  /// slowly. The costmap's inscribed_radius is footprint_half + footprint_padding.
  double footprint_padding = 0.02;  ///< [m]
  double padding_per_speed = 0.02;  ///< [m per m/s]
  /// Below crash_level, each footprint point pays proximity_cost times its cell's cost as a
  /// fraction of the inscribed cost per step: the robot keeps away from walls instead of grazing
  /// them. Within approach_radius of the target it fades out linearly, to nothing at align_radius.
  double proximity_cost = 20;
  /// Per step, times the distance to the target [1/m]: the quadratic state cost is flat at the
  /// target, and with it alone the robot stalls a few centimetres short of the goal tolerance.
  double q_distance = 10;
  /// Movers tracked by the costmap (CrashMap::movers): a step pays mover_cost when its footprint's
  /// circle comes within mover_margin of where the mover will be at that step's time (constant
  /// velocity), ramping down to nothing mover_spread farther out; within crash_stop_time the
  /// circle touching the mover there is a crash, as a wall's touch is. 0 (the default): no
  /// prediction, the movers only where the last scan saw them; 1000 turns it on. Off by default
  /// because the tracker still finds movers in static worlds, at the edges of what comes into view,
  /// and the robot slows for them (docs/measurements.md, Moving obstacles).
  double mover_cost = 0;
  double mover_margin = 0.1;         ///< [m]
  double mover_spread = 0.5;         ///< [m]
  double primitive_turn_time = 1.0;  ///< [s]
  /// Rollouts after the primitives that follow the costmap's shortest way to the target (way.hpp)
  /// at 1 / (n + 1) .. n / (n + 1) of max_linear, toward a point way_lookahead ahead on it: in a
  /// field of clutter the only motions that gain thread doors a few centimetres wider than the
  /// padded square, which neither the noise nor the primitives' arcs find
  /// (docs/constrained_fields.md).
  int way_rollouts = 2;
  double way_lookahead = 0.3;  ///< [m]
  /// A cell on the way costs its length times 1 + way_clearance * (its cost / 253): the way keeps
  /// to the middle of a gap.
  double way_clearance = 2.0;
  /// Within this distance of the target, and beyond align_radius, the yaw target is the bearing to
  /// the target (so the robot faces where it still has to go); within align_radius it is the
  /// target's own yaw. 0: the target's yaw everywhere (the paper).
  double approach_radius = 1.5;  ///< [m]
  double align_radius = 0.25;    ///< [m]; the planner's goal_tolerance: there, only the yaw is left

  // The authors' released code, as options (docs/paper.md; the preset "authors"):
  bool dt_scaled_cost = false;  ///< multiply each step's cost by dt
  double rollout_clamp = 1.0;   ///< over-limit sampled controls become rollout_clamp * limit
  bool aim_heading = false;     ///< yaw target = bearing to the target (flipped by pi when
                                ///< behind) beyond 0.35 m; yaw weight then q_yaw_heading
  double q_yaw_heading = 30;
  bool hold_last_control = false;  ///< re-initialise u_{N-1} to u_{N-2} instead of 0

  double gamma_u() const { return (nu - 1) / (2 * nu); }
  /// lambda or log_lambda, as the sampler needs.
  double temperature(Sampler sampler) const {
    return sampler == Sampler::kNormalLogNormal ? log_lambda : lambda;
  }
  std::vector<std::string> validate() const;

  template <class V>
  void visit(V& v) {
    using namespace config;
    v("samples", samples, in(2, 65536));
    v("horizon", horizon, in(2, 512).because("Plan capacity"));
    v("dt", dt, gt(0, "s"));
    v("lambda", lambda, gt(0));
    v("log_lambda", log_lambda, gt(0));
    v("sigma_v", sigma_v, gt(0, "m/s"));
    v("sigma_w", sigma_w, gt(0, "rad/s"));
    v("log_sigma_v", log_sigma_v, gt(0, "m/s"));
    v("log_sigma_w", log_sigma_w, gt(0, "rad/s"));
    v("log_mu_y", log_mu_y, in_open(-10, 10));
    v("log_s_y", log_s_y, in_below(0, 3));
    v("nu", nu, ge(1));
    v("q_x", q_x, ge(0));
    v("q_y", q_y, ge(0));
    v("q_yaw", q_yaw, ge(0));
    v("crash_cost", crash_cost, ge(0));
    v("footprint_half", footprint_half, gt(0, "m"));
    v("max_linear", max_linear, gt(0, "m/s"));
    v("max_angular", max_angular, gt(0, "rad/s"));
    v("sg_window", sg_window, rule(kSgWindowRule, "steps"));
    v("sg_order", sg_order, rule(kSgOrderRule));
    v("threads", threads, in(1, 64));
    v("seed", seed, ge(0));
    v("crash_stop_time", crash_stop_time, ge(0, "s"));
    v("primitive_speeds", primitive_speeds, rule(kPrimitivesRule));
    v("primitive_pivots", primitive_pivots);
    v("crash_level", crash_level, in_above(0, 254));
    v("footprint_padding", footprint_padding, ge(0, "m"));
    v("padding_per_speed", padding_per_speed, ge(0, "s"));
    v("proximity_cost", proximity_cost, ge(0));
    v("q_distance", q_distance, ge(0, "1/m"));
    v("mover_cost", mover_cost, ge(0));
    v("mover_margin", mover_margin, ge(0, "m"));
    v("mover_spread", mover_spread, gt(0, "m"));
    v("primitive_turn_time", primitive_turn_time, ge(0, "s"));
    v("way_rollouts", way_rollouts, ge(0));
    v("way_lookahead", way_lookahead, gt(0, "m"));
    v("way_clearance", way_clearance, ge(0));
    v("approach_radius", approach_radius, ge(0, "m"));
    v("align_radius", align_radius, rule(kAlignRule, "m"));
    v("dt_scaled_cost", dt_scaled_cost);
    v("rollout_clamp", rollout_clamp, in_above(0, 1));
    v("aim_heading", aim_heading);
    v("q_yaw_heading", q_yaw_heading, ge(0));
    v("hold_last_control", hold_last_control);
  }
  static constexpr const char* kSgWindowRule = "0 or odd, >= 3 and < 2 * horizon";
  static constexpr const char* kSgOrderRule = ">= 0 and < sg_window";
  static constexpr const char* kPrimitivesRule =
      ">= 0 and leave room: 1 + 17 * (primitive_speeds + primitive_pivots) + way_rollouts < "
      "samples";
  static constexpr const char* kAlignRule = "in [0, approach_radius]";
};

}  // namespace gpmppi::mppi
