#include "mppi/optimizer.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "mppi/kernels.hpp"
#include "mppi/savitzky_golay.hpp"
#include "mppi/way.hpp"

namespace gpmppi::mppi {

// Persistent workers: run(f) calls f(t) for t in [0, size) on size threads (t = 0 on the caller)
// and returns when all are done. Work is split by t alone, so results never depend on timing.
// A cycle runs three jobs a few hundred microseconds apart, and waking a sleeping thread costs
// 10-50 us on a VM: so each side spins briefly for the other before it sleeps.
struct Optimizer::Team {
  explicit Team(int size) : size(size) {
    for (int t = 1; t < size; ++t) workers.emplace_back([this, t] { loop(t); });
  }
  ~Team() {
    {
      std::lock_guard lock(mutex);
      quit.store(true);
      generation.fetch_add(1, std::memory_order_release);
    }
    start.notify_all();
    for (auto& w : workers) w.join();
  }
  void run(const std::function<void(int)>& f) {
    if (size == 1) {
      f(0);
      return;
    }
    {
      std::lock_guard lock(mutex);
      job.store(&f, std::memory_order_relaxed);
      pending.store(size - 1, std::memory_order_relaxed);
      generation.fetch_add(1, std::memory_order_release);
    }
    start.notify_all();
    f(0);
    const auto finished = [&] { return pending.load(std::memory_order_acquire) == 0; };
    if (!spin_until(finished)) {
      std::unique_lock lock(mutex);
      done.wait(lock, finished);
    }
  }
  void loop(int t) {
    std::uint64_t seen = 0;
    for (;;) {
      const auto posted = [&] { return generation.load(std::memory_order_acquire) != seen; };
      if (!spin_until(posted)) {
        std::unique_lock lock(mutex);
        start.wait(lock, posted);
      }
      seen = generation.load(std::memory_order_acquire);
      if (quit.load()) return;
      (*job.load(std::memory_order_relaxed))(t);
      if (pending.fetch_sub(1, std::memory_order_acq_rel) == 1) {
        std::lock_guard lock(mutex);  // so that the caller cannot miss the notification
        done.notify_one();
      }
    }
  }
  // Polls ready() for up to about 100 us; false if it never held.
  template <class Ready>
  static bool spin_until(const Ready& ready) {
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::microseconds(100);
    for (int i = 0;; ++i) {
      if (ready()) return true;
      if (i % 64 == 63 && std::chrono::steady_clock::now() > give_up) return false;
      __builtin_ia32_pause();
    }
  }
  int size;
  std::vector<std::thread> workers;
  std::mutex mutex;
  std::condition_variable start, done;
  std::atomic<const std::function<void(int)>*> job{nullptr};
  std::atomic<int> pending{0};
  std::atomic<std::uint64_t> generation{0};
  std::atomic<bool> quit{false};
};

namespace {
// [begin, end) of part t of n items split into `parts`.
std::pair<int, int> share(int n, int parts, int t) { return {n * t / parts, n * (t + 1) / parts}; }
}  // namespace

Optimizer::Optimizer(const MppiParams& params, Sampler sampler)
    : params_(params), sampler_(sampler) {
  const auto problems = params_.validate();
  if (!problems.empty()) {
    std::string all;
    for (const auto& p : problems) all += (all.empty() ? "" : "; ") + p;
    throw std::invalid_argument(all);
  }
  const int lanes = kernels::kLanes;
  padded_ = (params_.samples + lanes - 1) / lanes * lanes;
  const std::size_t n = static_cast<std::size_t>(params_.horizon);
  const std::size_t grid = n * static_cast<std::size_t>(padded_);
  u_v_.assign(n, 0);
  u_w_.assign(n, 0);
  optimal_v_.assign(n, 0);
  optimal_w_.assign(n, 0);
  sampled_v_.assign(n, 0);
  sampled_w_.assign(n, 0);
  delta_v_.assign(n, 0);
  delta_w_.assign(n, 0);
  smooth_.assign(n, 0);
  follow_v_.assign(n, 0);
  follow_w_.assign(n, 0);
  dv_.assign(grid, 0);
  dw_.assign(grid, 0);
  costs_.assign(static_cast<std::size_t>(padded_), 0);
  weights_.assign(static_cast<std::size_t>(padded_), 0);
  empty_grid_.assign(1, 0);
  mu_y_ = static_cast<float>(params_.log_mu_y);
  s_y_ = static_cast<float>(params_.log_s_y);
  if (params_.sg_window > 0) {
    filter_ = std::make_unique<SavitzkyGolay>(params_.sg_window, params_.sg_order);
  }
  team_ = std::make_unique<Team>(params_.threads);
  lethal_.assign(static_cast<std::size_t>(padded_), 0);
  nominal_dv_.assign(n * kernels::kLanes, 0);
  nominal_dw_.assign(n * kernels::kLanes, 0);
  constant_inputs_ = constant_inputs();
}

// The part of a cycle's kernel inputs that only the parameters decide.
kernels::RolloutInputs Optimizer::constant_inputs() {
  const MppiParams& p = params_;
  const bool log_normal = sampler_ == Sampler::kNormalLogNormal;
  kernels::RolloutInputs in;
  in.samples = p.samples;
  in.padded = padded_;
  in.horizon = p.horizon;
  in.dt = static_cast<float>(p.dt);
  in.u_v = u_v_.data();
  in.u_w = u_w_.data();
  in.dv = dv_.data();
  in.dw = dw_.data();
  in.q_x = static_cast<float>(p.q_x);
  in.q_y = static_cast<float>(p.q_y);
  in.q_distance = static_cast<float>(p.q_distance);
  in.crash_cost = static_cast<float>(p.crash_cost);
  in.crash_level = static_cast<float>(p.crash_level);
  in.centre_crash_level = centre_crash_level();
  in.footprint_half = static_cast<float>(p.footprint_half + p.footprint_padding);
  in.mover_cost = static_cast<float>(p.mover_cost);
  // A mover touches the footprint's circumscribed circle, and is clear of it a margin farther.
  const double circumscribed = std::sqrt(2.0) * in.footprint_half;
  in.mover_touch = static_cast<float>(circumscribed);
  in.mover_clearance = static_cast<float>(circumscribed + p.mover_margin);
  in.mover_spread = static_cast<float>(p.mover_spread);
  in.padding_per_speed = static_cast<float>(p.padding_per_speed);
  const double lambda = p.temperature(sampler_);
  const double sigma_v = log_normal ? p.log_sigma_v : p.sigma_v;
  const double sigma_w = log_normal ? p.log_sigma_w : p.sigma_w;
  in.r_v = static_cast<float>(lambda / sigma_v);  // R = lambda Sigma^(-1/2)
  in.r_w = static_cast<float>(lambda / sigma_w);
  in.gamma_u = static_cast<float>(p.gamma_u());
  in.dt_scaled = p.dt_scaled_cost;
  in.crash_stop_steps = crash_stop_steps();
  in.primitive_speeds = p.primitive_speeds;
  in.primitive_pivots = p.primitive_pivots;
  in.primitive_turn_steps = static_cast<int>(std::lround(p.primitive_turn_time / p.dt));
  in.max_v = static_cast<float>(p.max_linear);
  in.max_w = static_cast<float>(p.max_angular);
  in.clamp_factor = static_cast<float>(p.rollout_clamp);
  return in;
}

Optimizer::~Optimizer() = default;

void Optimizer::reset() {
  std::fill(u_v_.begin(), u_v_.end(), 0.f);
  std::fill(u_w_.begin(), u_w_.end(), 0.f);
  cycle_ = 0;
}

StepResult Optimizer::step(double x, double y, double yaw, const Target& target,
                           const CrashMap& map, const Way& way) {
  const MppiParams& p = params_;
  const int n = p.horizon;
  sample_noise();
  if (!way.empty()) follow_in_rollouts(x, y, yaw, map, way);
  const bool has_map = map.width > 0 && map.height > 0 &&
                       map.cells.size() == static_cast<std::size_t>(map.width) * map.height;
  const kernels::RolloutInputs in = cycle_inputs(x, y, yaw, target, map, has_map);
  const int blocks = padded_ / kernels::kLanes;
  team_->run([&](int t) {
    const auto [b0, b1] = share(blocks, p.threads, t);
    kernels::rollouts(in, b0, b1, costs_.data(), lethal_.data());
  });
  const float s_min = weigh();
  update();
  // The weighted average, smoothed, is not a rollout that was costed: when it would crash within
  // crash_stop_time where the best rollout does not, the best rollout's controls are the plan.
  // (A smoothed turn past a post 0.35 m ahead cut its corner and drove plain MPPI into it.)
  if (in.crash_stop_steps > 0 && has_map) keep_clear(x, y, yaw, map, in.crash_stop_steps);
  const float vmax = static_cast<float>(p.max_linear), wmax = static_cast<float>(p.max_angular);
  double speed = 0, turn = 0;
  for (int k = 0; k < n; ++k) {
    u_v_[k] = std::clamp(u_v_[k], -vmax, vmax);
    u_w_[k] = std::clamp(u_w_[k], -wmax, wmax);
    speed += std::abs(u_v_[k]);
    turn += std::abs(u_w_[k]);
  }
  // NaN passes std::clamp, and would stay in the sequence for every later cycle.
  if (!std::isfinite(speed) || !std::isfinite(turn)) {
    reset();
    std::fill(optimal_v_.begin(), optimal_v_.end(), 0.f);
    std::fill(optimal_w_.begin(), optimal_w_.end(), 0.f);
    StepResult stop;
    stop.reset = true;
    return stop;
  }
  std::copy(u_v_.begin(), u_v_.end(), optimal_v_.begin());
  std::copy(u_w_.begin(), u_w_.end(), optimal_w_.begin());
  StepResult result{u_v_[0], u_w_[0], s_min, speed / n,
                    has_map && first_touch(x, y, yaw, map, optimal_v_, optimal_w_, n) < n};
  explain(in, result);

  // Shift, and re-initialise the last control.
  std::copy(u_v_.begin() + 1, u_v_.end(), u_v_.begin());
  std::copy(u_w_.begin() + 1, u_w_.end(), u_w_.begin());
  u_v_[n - 1] = p.hold_last_control ? u_v_[n - 2] : 0.f;
  u_w_[n - 1] = p.hold_last_control ? u_w_[n - 2] : 0.f;
  return result;
}

// The cycle's noise, split as the rollouts are, so that each thread's noise is still in its own
// cache when it rolls out.
void Optimizer::sample_noise() {
  const MppiParams& p = params_;
  const int blocks = padded_ / kernels::kLanes;
  team_->run([&](int t) {
    const auto [b0, b1] = share(blocks, p.threads, t);
    const int m0 = b0 * kernels::kLanes, m1 = b1 * kernels::kLanes;
    if (sampler_ == Sampler::kNormalLogNormal) {
      kernels::log_normal_noise(p.seed, cycle_, p.samples, padded_, 0, p.horizon, m0, m1,
                                static_cast<float>(p.log_sigma_v),
                                static_cast<float>(p.log_sigma_w), mu_y_, s_y_, dv_.data(),
                                dw_.data());
    } else {
      kernels::gaussian_noise(p.seed, cycle_, p.samples, padded_, 0, p.horizon, m0, m1,
                              static_cast<float>(p.sigma_v), static_cast<float>(p.sigma_w),
                              dv_.data(), dw_.data());
    }
  });
  ++cycle_;
}

// The kernel inputs of this cycle: toward the target's yaw, or its bearing (yaw_target()).
kernels::RolloutInputs Optimizer::cycle_inputs(double x, double y, double yaw, const Target& target,
                                               const CrashMap& map, bool has_map) const {
  const MppiParams& p = params_;
  const double to_target = std::hypot(target.x - x, target.y - y);
  const auto [goal_yaw, q_yaw] = yaw_target(x, y, yaw, to_target, target);
  kernels::RolloutInputs in = constant_inputs_;
  in.x0 = static_cast<float>(x);
  in.y0 = static_cast<float>(y);
  in.yaw0 = static_cast<float>(yaw);
  in.goal_x = static_cast<float>(target.x);
  in.goal_y = static_cast<float>(target.y);
  in.goal_yaw = static_cast<float>(goal_yaw);
  in.q_yaw = static_cast<float>(q_yaw);
  // Near its target the robot has to come close to whatever stands there: proximity fades out,
  // and is gone within align_radius, where only turning to the target's yaw is left (a corner
  // swinging into the inflation would cost more than the yaw it gains).
  const double fade =
      p.approach_radius > p.align_radius
          ? std::clamp((to_target - p.align_radius) / (p.approach_radius - p.align_radius), 0.0,
                       1.0)
          : 1.0;
  in.proximity_cost = static_cast<float>(p.proximity_cost / CrashMap::kInscribed * fade);
  in.grid.cells = has_map ? map.cells.data() : empty_grid_.data();
  in.grid.width = has_map ? map.width : 0;
  in.grid.height = has_map ? map.height : 0;
  in.grid.origin_x = static_cast<float>(map.origin_x);
  in.grid.origin_y = static_cast<float>(map.origin_y);
  in.grid.inv_resolution = static_cast<float>(1.0 / map.resolution);
  in.movers = has_map && p.mover_cost > 0 ? map.movers.data() : nullptr;
  in.mover_count = in.movers ? static_cast<int>(map.movers.size()) : 0;
  in.movers_age = static_cast<float>(map.movers_age);
  // Primitives stop at the target's distance: near it, one that held its speed for the whole
  // horizon would overshoot into whatever stands beyond, and standing still would win.
  in.primitive_reach = static_cast<float>(to_target);
  return in;
}

// The weights, shifted by S_min so the best rollout weighs exp(0) = 1; returns S_min.
float Optimizer::weigh() {
  const int samples = params_.samples;
  const float s_min = *std::min_element(costs_.begin(), costs_.begin() + samples);
  double eta = 0;
  for (int m = 0; m < samples; ++m) {
    const double w =
        std::exp(-(static_cast<double>(costs_[m]) - s_min) / params_.temperature(sampler_));
    weights_[m] = static_cast<float>(w);
    eta += w;
  }
  for (int m = 0; m < samples; ++m) weights_[m] = static_cast<float>(weights_[m] / eta);
  std::fill(weights_.begin() + samples, weights_.end(), 0.f);
  return s_min;
}

// u_k += sum_m w_m du_{k,m}, then the smoothing.
void Optimizer::update() {
  const int n = params_.horizon;
  std::copy(u_v_.begin(), u_v_.end(), sampled_v_.begin());
  std::copy(u_w_.begin(), u_w_.end(), sampled_w_.begin());
  team_->run([&](int t) {
    const auto [k0, k1] = share(n, params_.threads, t);
    kernels::weighted_sum(weights_.data(), dv_.data(), padded_, k0, k1, delta_v_.data());
    kernels::weighted_sum(weights_.data(), dw_.data(), padded_, k0, k1, delta_w_.data());
  });
  for (int k = 0; k < n; ++k) {
    u_v_[k] += delta_v_[k];
    u_w_[k] += delta_w_[k];
  }
  if (filter_) {
    filter_->apply(u_v_.data(), n, smooth_.data());
    std::copy(smooth_.begin(), smooth_.end(), u_v_.begin());
    filter_->apply(u_w_.data(), n, smooth_.data());
    std::copy(smooth_.begin(), smooth_.end(), u_w_.begin());
  }
}

// When the updated sequence touches within `steps`, the best rollout's controls replace it if
// they do not.
void Optimizer::keep_clear(double x, double y, double yaw, const CrashMap& map, int steps) {
  std::copy(u_v_.begin(), u_v_.end(), optimal_v_.begin());
  std::copy(u_w_.begin(), u_w_.end(), optimal_w_.begin());
  if (first_touch(x, y, yaw, map, optimal_v_, optimal_w_, steps) == steps) return;
  const int best = static_cast<int>(
      std::min_element(costs_.begin(), costs_.begin() + params_.samples) - costs_.begin());
  for (int k = 0; k < params_.horizon; ++k) {
    const std::size_t i = static_cast<std::size_t>(k) * padded_ + best;
    optimal_v_[k] = sampled_v_[k] + dv_[i];
    optimal_w_[k] = sampled_w_[k] + dw_[i];
  }
  if (first_touch(x, y, yaw, map, optimal_v_, optimal_w_, steps) == steps) {
    std::copy(optimal_v_.begin(), optimal_v_.end(), u_v_.begin());
    std::copy(optimal_w_.begin(), optimal_w_.end(), u_w_.begin());
  }
}

// The plan's cost term by term, and the share of the rollouts each crash term reached.
void Optimizer::explain(kernels::RolloutInputs in, StepResult& result) {
  in.samples = 1;
  in.padded = kernels::kLanes;
  in.u_v = optimal_v_.data();
  in.u_w = optimal_w_.data();
  std::fill(nominal_dv_.begin(), nominal_dv_.end(), 0.f);
  std::fill(nominal_dw_.begin(), nominal_dw_.end(), 0.f);
  in.dv = nominal_dv_.data();
  in.dw = nominal_dw_.data();
  in.primitive_speeds = 0;
  result.terms = kernels::nominal_terms(in);
  int collision = 0, inscribed = 0;
  for (int m = 0; m < params_.samples; ++m) {
    const int code = static_cast<int>(lethal_[m]);
    collision += code & 1;
    inscribed += (code >> 1) & 1;
  }
  const double samples = params_.samples;
  result.lethal_share[kernels::kCollision] = static_cast<float>(collision / samples);
  result.lethal_share[kernels::kInscribed] = static_cast<float>(inscribed / samples);
}

// The way rollouts, after the primitives, at 1 / (n + 1) .. n / (n + 1) of max_linear: their
// "noise" is what turns the nominal into their controls.
void Optimizer::follow_in_rollouts(double x, double y, double yaw, const CrashMap& map,
                                   const Way& way) {
  const MppiParams& p = params_;
  const int n = p.horizon;
  const int first = 1 + kernels::primitive_rollouts(p.primitive_speeds, p.primitive_pivots);
  for (int g = 0; g < p.way_rollouts; ++g) {
    const double speed = p.max_linear * (g + 1) / (p.way_rollouts + 1);
    follow_way(way, x, y, yaw, speed, p.way_lookahead, p, follow_v_.data(), follow_w_.data());
    // Along the way as far as the footprint stays clear, then standing: the way is clear for the
    // centre, not always for the corners.
    for (int k = first_touch(x, y, yaw, map, follow_v_, follow_w_, n); k < n; ++k) {
      follow_v_[k] = follow_w_[k] = 0;
    }
    for (int k = 0; k < n; ++k) {
      const std::size_t i = static_cast<std::size_t>(k) * padded_ + first + g;
      dv_[i] = follow_v_[k] - u_v_[k];
      dw_[i] = follow_w_[k] - u_w_[k];
    }
  }
}

std::pair<double, double> Optimizer::yaw_target(double x, double y, double yaw, double distance,
                                                const Target& target) const {
  const MppiParams& p = params_;
  // The authors' variant aims at the target everywhere beyond 0.35 m; the final approach only
  // near it, so that the last metres are driven facing where the robot still has to go.
  const bool aim =
      p.aim_heading ? distance > 0.35 : distance < p.approach_radius && distance > p.align_radius;
  if (!aim) return {target.yaw, p.q_yaw};
  double bearing = std::atan2(target.y - y, target.x - x);
  // Face the target, or back toward it when it is behind.
  if (std::abs(std::remainder(bearing - yaw, 2 * M_PI)) > M_PI / 2) bearing += M_PI;
  return {bearing, p.aim_heading ? p.q_yaw_heading : p.q_yaw};
}

int Optimizer::first_touch(double x, double y, double yaw, const CrashMap& map,
                           const std::vector<float>& v, const std::vector<float>& w,
                           int steps) const {
  const double h = params_.footprint_half + params_.footprint_padding;
  const float centre_level = centre_crash_level();
  // The rollouts' crash model (kernels.hpp): the perimeter on lethal while a touch stops a
  // rollout, the corners after; the centre on inscribed.
  const int perimeter_steps = crash_stop_steps();
  auto hits = [&](double px, double py, double th, double speed, int k) {
    const int points = k < perimeter_steps ? kernels::kFootprintPoints : kernels::kCornerPoints;
    const double hv = h + params_.padding_per_speed * std::abs(speed);
    const double c = std::cos(th) * hv, s = std::sin(th) * hv;
    for (int i = 0; i < points; ++i) {
      const double bx = kernels::kFootprintX[i], by = kernels::kFootprintY[i];
      const double fx = px + bx * c - by * s, fy = py + bx * s + by * c;
      const int ix = static_cast<int>(std::floor((fx - map.origin_x) / map.resolution));
      const int iy = static_cast<int>(std::floor((fy - map.origin_y) / map.resolution));
      if (ix < 0 || iy < 0 || ix >= map.width || iy >= map.height) continue;
      const float cell = map.cells[static_cast<std::size_t>(iy) * map.width + ix];
      if (cell >= (i == 0 ? centre_level : params_.crash_level)) return true;
    }
    return false;
  };
  steps = std::min(steps, params_.horizon);
  bool was_free = !hits(x, y, yaw, 0, 0);
  for (int k = 0; k < steps; ++k) {
    x += v[k] * std::cos(yaw) * params_.dt;
    y += v[k] * std::sin(yaw) * params_.dt;
    yaw += w[k] * params_.dt;
    const bool hit = hits(x, y, yaw, v[k], k);
    if (hit && was_free) return k;
    was_free = was_free || !hit;
  }
  return steps;
}

void Optimizer::predict(double x, double y, double yaw,
                        std::vector<std::array<float, 3>>& out) const {
  out.clear();
  for (int k = 0; k < params_.horizon; ++k) {
    x += optimal_v_[k] * std::cos(yaw) * params_.dt;
    y += optimal_v_[k] * std::sin(yaw) * params_.dt;
    yaw += optimal_w_[k] * params_.dt;
    out.push_back({static_cast<float>(x), static_cast<float>(y), static_cast<float>(yaw)});
  }
}

void Optimizer::sampled_rollouts(double x0, double y0, double yaw0, int count, int stride,
                                 std::vector<std::array<float, 3>>& out) const {
  out.clear();
  const int n = params_.horizon, samples = params_.samples;
  count = std::clamp(count, 0, samples);
  stride = std::max(1, stride);
  for (int r = 0; r < count; ++r) {
    const std::size_t m = static_cast<std::size_t>(r) * static_cast<std::size_t>(samples) /
                          static_cast<std::size_t>(count);
    double x = x0, y = y0, yaw = yaw0;
    for (int k = 0; k < n; ++k) {
      const std::size_t i = static_cast<std::size_t>(k) * static_cast<std::size_t>(padded_) + m;
      const double v = sampled_v_[k] + dv_[i], w = sampled_w_[k] + dw_[i];
      x += v * std::cos(yaw) * params_.dt;
      y += v * std::sin(yaw) * params_.dt;
      yaw += w * params_.dt;
      if ((k + 1) % stride == 0 || k == n - 1) {
        out.push_back({static_cast<float>(x), static_cast<float>(y), static_cast<float>(yaw)});
      }
    }
  }
}

}  // namespace gpmppi::mppi
