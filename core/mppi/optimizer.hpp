#pragma once
// The MPPI optimiser (Algorithm 1, lines 3–25): sample, roll out, weigh, update, smooth, shift.
// One object per planner; step() never allocates.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "mppi/kernels.hpp"
#include "mppi/params.hpp"

namespace gpmppi::mppi {

/// A robot-centred cost grid in costmap_2d's units: 0 free, 253 inscribed, 254 lethal (unknown
/// counts as free, as in the paper).
struct CrashMap {
  static constexpr float kInscribed = 253;
  std::vector<float> cells;  ///< [j * width + i]
  int width = 0, height = 0;
  double origin_x = 0, origin_y = 0;  ///< world position of the corner of cell (0, 0) [m]
  double resolution = 0.05;           ///< [m/cell]
  /// The movers tracked at the map's scan: x, y [m], vx, vy [m/s], radius [m] each, and how long
  /// before the step that scan was [s].
  std::vector<std::array<float, 5>> movers;
  double movers_age = 0;
};

/// What MPPI steers to: a position [m] and heading [rad] in the world frame.
struct Target {
  double x = 0, y = 0, yaw = 0;
};

/// World positions [m] of the cells of a way to the target (way.hpp), from the robot's end.
using Way = std::vector<std::array<double, 2>>;

struct StepResult {
  double v = 0, omega = 0;  ///< the first control of the optimal sequence
  double min_cost = 0;      ///< S_min
  double mean_speed = 0;    ///< mean |v| of the optimal sequence, mu_u (before the shift)
  /// The optimal sequence drives the footprint onto a crash cell (>= crash_level) after a free
  /// pose: the best plan toward the target goes through an obstacle (the paper's cost lets it).
  bool plan_blocked = false;
  /// The update was not finite (a cost overflowed): the optimiser reset, and v = omega = 0.
  bool reset = false;
  /// The optimal sequence's cost per term (kernels::Term), as a rollout from the same pose.
  kernels::TermCosts terms{};
  /// Per term, the share of the cycle's rollouts it made pay the crash cost (only collision and
  /// inscribed can): 1 for both when every way ahead was blocked.
  kernels::TermCosts lethal_share{};
};

class Optimizer {
 public:
  /// sampler: MPPI's Gaussian noise or log-MPPI's normal–log-normal (the controller decides it,
  /// sampler_of()). Throws std::invalid_argument listing every violation of params.validate().
  explicit Optimizer(const MppiParams& params, Sampler sampler = Sampler::kGaussian);
  ~Optimizer();
  Optimizer(const Optimizer&) = delete;
  Optimizer& operator=(const Optimizer&) = delete;

  /// One control cycle from the robot pose (x, y, yaw) toward target over map; `way_rollouts` of
  /// the rollouts follow `way` when it has one (way.hpp). Inputs are finite (the planner component
  /// checks them).
  StepResult step(double x, double y, double yaw, const Target& target, const CrashMap& map,
                  const Way& way = {});

  /// Forgets the control sequence (all zero) and restarts the noise stream's cycle count.
  void reset();

  /// The optimal sequence after the last step, before its shift.
  const std::vector<float>& optimal_v() const { return optimal_v_; }
  const std::vector<float>& optimal_w() const { return optimal_w_; }
  /// Poses the optimal sequence leads to from (x, y, yaw), one per step.
  void predict(double x, double y, double yaw, std::vector<std::array<float, 3>>& out) const;
  /// Poses of `count` of the last cycle's rollouts, evenly spread over the samples, from
  /// (x, y, yaw): rollout r's pose after step k at out[r * steps + s] for every `stride`-th step
  /// (the last step always included), steps = ceil(horizon / stride). For pictures: a rollout that
  /// crashed is drawn on as its controls would drive it.
  void sampled_rollouts(double x, double y, double yaw, int count, int stride,
                        std::vector<std::array<float, 3>>& out) const;
  /// Costs of the last cycle's rollouts, [samples].
  const std::vector<float>& costs() const { return costs_; }
  /// Normalised weights of the last cycle, [samples].
  const std::vector<float>& weights() const { return weights_; }

  const MppiParams& params() const { return params_; }

  /// What the next step()'s rollouts would get from this pose (its noise buffers are the last
  /// cycle's): for a speed bench that times the kernel alone beside its floor.
  kernels::RolloutInputs cycle_inputs(double x, double y, double yaw, const Target& target,
                                      const CrashMap& map, bool has_map) const;

 private:
  struct Team;
  /// The yaw the state cost pulls toward from (x, y, yaw), distance from target, and its weight.
  std::pair<double, double> yaw_target(double x, double y, double yaw, double distance,
                                       const Target& target) const;
  kernels::RolloutInputs constant_inputs();
  // The stages of step(), in order.
  void sample_noise();
  float weigh();
  void update();
  void keep_clear(double x, double y, double yaw, const CrashMap& map, int steps);
  /// Fills result's terms and lethal shares from the cycle's inputs in and its rollouts.
  void explain(kernels::RolloutInputs in, StepResult& result);
  /// Sets the noise of the way rollouts so that they follow way (MppiParams::way_rollouts).
  void follow_in_rollouts(double x, double y, double yaw, const CrashMap& map, const Way& way);
  /// The footprint's centre crashes on this cost: the inscribed band, or crash_level if lower.
  float centre_crash_level() const {
    return std::min(static_cast<float>(params_.crash_level), CrashMap::kInscribed);
  }
  int crash_stop_steps() const {
    return static_cast<int>(std::lround(params_.crash_stop_time / params_.dt));
  }
  /// The first of the first `steps` steps at which the sequence (v, w) driven from (x, y, yaw)
  /// touches a crash cell after a free pose (the rollouts' crash model), or `steps` if none.
  int first_touch(double x, double y, double yaw, const CrashMap& map, const std::vector<float>& v,
                  const std::vector<float>& w, int steps) const;
  MppiParams params_;
  Sampler sampler_;
  int padded_ = 0;
  std::uint64_t cycle_ = 0;
  std::vector<float> u_v_, u_w_, dv_, dw_, costs_, weights_, delta_v_, delta_w_, smooth_;
  std::vector<float> optimal_v_, optimal_w_;
  std::vector<float> sampled_v_, sampled_w_;  ///< the nominal the last cycle's noise was added to
  std::vector<float> follow_v_, follow_w_;    ///< a way rollout's controls
  std::vector<float> empty_grid_;
  std::vector<float> lethal_;                   ///< per rollout (kernels::rollouts)
  std::vector<float> nominal_dv_, nominal_dw_;  ///< zero noise, for explain()
  kernels::RolloutInputs constant_inputs_;
  float mu_y_ = 0, s_y_ = 0;
  std::unique_ptr<class SavitzkyGolay> filter_;
  std::unique_ptr<Team> team_;
};

}  // namespace gpmppi::mppi
