// Compiled with GPMPPI_KERNEL_FLAGS (cmake/options.cmake): vectorised, but every operation rounds
// as written, so the results do not depend on the vector width or the CPU. Inputs are validated
// before they reach this file.
#include "mppi/kernels.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <type_traits>

namespace gpmppi::mppi::kernels {

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kTwoPi = 6.28318530717959f;

inline float rint_f(float x) { return __builtin_rintf(x); }
inline std::int32_t bits_of(float x) {
  std::int32_t i;
  std::memcpy(&i, &x, 4);
  return i;
}
inline float float_of(std::int32_t i) {
  float x;
  std::memcpy(&x, &i, 4);
  return x;
}

// sin and cos by reduction to [-pi/4, pi/4] and the quadrant; |error| < 2e-7 on [-100, 100].
inline void sincos_f(float x, float& s, float& c) {
  const float j = rint_f(x * 0.636619772367581f);
  const float r =
      ((x - j * 1.5703125f) - j * 4.837512969970703125e-4f) - j * 7.54978995489188216e-8f;
  const float r2 = r * r;
  const float sp =
      r +
      r * r2 * (-1.6666667e-1f + r2 * (8.3333337e-3f + r2 * (-1.9841270e-4f + r2 * 2.7557319e-6f)));
  const float cp =
      1.0f + r2 * (-0.5f + r2 * (4.1666668e-2f + r2 * (-1.3888889e-3f + r2 * 2.4801587e-5f)));
  const std::int32_t q = static_cast<std::int32_t>(j) & 3;
  const float sq = (q & 1) ? cp : sp;
  const float cq = (q & 1) ? sp : cp;
  s = (q & 2) ? -sq : sq;
  c = ((q + 1) & 2) ? -cq : cq;
}

// Natural log for x > 0 (normal floats): x = m 2^e with m in [sqrt(1/2), sqrt(2)).
inline float log_f(float x) {
  std::int32_t b = bits_of(x);
  std::int32_t e = ((b >> 23) & 0xff) - 127;
  float m = float_of((b & 0x007fffff) | 0x3f800000);  // [1, 2)
  const bool big = m > 1.41421356f;
  m = big ? m * 0.5f : m;
  e = big ? e + 1 : e;
  const float t = (m - 1.0f) / (m + 1.0f), t2 = t * t;
  const float lm =
      2.0f * t * (1.0f + t2 * (0.33333334f + t2 * (0.2f + t2 * (0.14285715f + t2 * 0.11111111f))));
  return static_cast<float>(e) * 0.693147180559945f + lm;
}

// e^x for |x| < 80.
inline float exp_f(float x) {
  const float n = rint_f(x * 1.44269504088896f);
  const float f = (x - n * 0.693145751953125f) - n * 1.428606765330187e-6f;
  const float p =
      1.0f +
      f * (1.0f + f * (0.5f + f * (1.6666667e-1f +
                                   f * (4.1666668e-2f + f * (8.3333338e-3f + f * 1.3888889e-3f)))));
  return p * float_of((static_cast<std::int32_t>(n) + 127) << 23);
}

inline std::uint32_t hash32(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x85ebca6bu;
  x ^= x >> 13;
  x *= 0xc2b2ae35u;
  x ^= x >> 16;
  return x;
}

// Keys for one cycle's stream of a channel.
inline std::uint32_t key(std::uint64_t seed, std::uint64_t cycle, std::uint32_t stream) {
  std::uint64_t z =
      seed * 0x9e3779b97f4a7c15ull + cycle * 0xbf58476d1ce4e5b9ull + stream * 0x94d049bb133111ebull;
  z ^= z >> 31;
  z *= 0xd6e8feb86659fd93ull;
  z ^= z >> 32;
  return static_cast<std::uint32_t>(z);
}

// Two standard normals from counter p under keys a, b (Box–Muller).
inline void normal_pair(std::uint32_t p, std::uint32_t a, std::uint32_t b, float& z0, float& z1) {
  const std::uint32_t h1 = hash32(p * 0x9e3779b1u + a);
  const std::uint32_t h2 = hash32(p * 0x85ebca77u + b);
  const float u1 = static_cast<float>((h1 >> 8) + 1) * 5.9604645e-8f;  // (0, 1]
  const float angle = static_cast<float>(h2 >> 8) * 5.9604645e-8f * kTwoPi - kPi;
  const float r = __builtin_sqrtf(-2.0f * log_f(u1));
  float s, c;
  sincos_f(angle, s, c);
  z0 = r * c;
  z1 = r * s;
}

}  // namespace

void sincos_poly(float x, float& s, float& c) { sincos_f(x, s, c); }
float log_poly(float x) { return log_f(x); }
float exp_poly(float x) { return exp_f(x); }

namespace {

// The rollout cost, one named term per function (kernels.hpp, Term): each gives one step's cost
// of one lane, its weight a field of RolloutInputs named after the MppiParams field.
#define GPMPPI_TERM [[gnu::always_inline]] inline

// kGoal: Q on the error to the target, q_x e_x^2 + q_y e_y^2 + q_yaw e_yaw^2 [1/m^2, 1/rad^2].
GPMPPI_TERM float goal_term(const RolloutInputs& in, float ex, float ey, float th) {
  float eth = th - in.goal_yaw;
  eth -= kTwoPi * rint_f(eth * (1.0f / kTwoPi));
  return in.q_x * ex * ex + in.q_y * ey * ey + in.q_yaw * eth * eth;
}

// kDistance: q_distance times the distance to the target [1/m].
GPMPPI_TERM float distance_term(const RolloutInputs& in, float ex, float ey) {
  return in.q_distance * __builtin_sqrtf(ex * ex + ey * ey);
}

// kProximity: proximity_cost times the corners' cells below crash_level, as a fraction of the
// inscribed cost [per corner and step].
GPMPPI_TERM float proximity_term(const RolloutInputs& in, float near) {
  return near * in.proximity_cost;
}

// kControl: the control cost of the noise actually applied (ev, ew) about the nominal (uv, uw),
// R = lambda / sigma per channel; `nominal` is its part that is the same for every rollout.
GPMPPI_TERM float control_term(const RolloutInputs& in, float uv, float uw, float ev, float ew,
                               float nominal) {
  return in.gamma_u * (in.r_v * ev * ev + in.r_w * ew * ew) +
         (in.r_v * uv * ev + in.r_w * uw * ew) + nominal;
}

// kMovers: mover_cost at the step's time t where a tracked mover will be, full within its
// radius plus mover_clearance of the robot's centre, to nothing mover_spread farther.
GPMPPI_TERM float mover_term(const RolloutInputs& in, float x, float y, float t, float& touch) {
  float near = 0;
  touch = 0;
  for (int j = 0; j < in.mover_count; ++j) {
    const std::array<float, 5>& m = in.movers[j];
    const float dx = x - (m[0] + m[2] * t), dy = y - (m[1] + m[3] * t);
    const float d = __builtin_sqrtf(dx * dx + dy * dy);
    const float over = (m[4] + in.mover_clearance + in.mover_spread - d) / in.mover_spread;
    near += over > 1.0f ? 1.0f : (over > 0.0f ? over : 0.0f);
    touch = d < m[4] + in.mover_touch ? 1.0f : touch;
  }
  return near * in.mover_cost;
}

// What the footprint's first `points` test points stand on: body (a perimeter point on a cell
// >= crash_level), band (the centre on a cell >= centre_crash_level) and near (the corners' cells
// below crash_level, summed), for the square of half side hv at (x, y) facing (c, s).
struct Footprint {
  float body, band, near;
};
template <int kPoints>
GPMPPI_TERM Footprint probe(const RolloutInputs& in, float x, float y, float c, float s, float hv) {
  const CrashGrid& g = in.grid;
  Footprint f{0, 0, 0};
  // Unrolled, or the lane loop around it does not vectorise.
#pragma GCC unroll 17
  for (int p = 0; p < kPoints; ++p) {
    const float bx = kFootprintX[p] * hv, by = kFootprintY[p] * hv;
    const float px = x + bx * c - by * s, py = y + bx * s + by * c;
    const int ix = static_cast<int>(__builtin_floorf((px - g.origin_x) * g.inv_resolution));
    const int iy = static_cast<int>(__builtin_floorf((py - g.origin_y) * g.inv_resolution));
    const bool inside = ix >= 0 && iy >= 0 && ix < g.width && iy < g.height;
    // Read every lane's cell (index 0 outside) and select after: a load under a condition
    // becomes a masked load, and the loop no longer vectorises with gathers.
    const float read = g.cells[inside ? iy * g.width + ix : 0];
    const float cell = inside ? read : 0.0f;
    const bool lethal = cell >= (p == 0 ? in.centre_crash_level : in.crash_level);
    f.band = p == 0 && lethal ? 1.0f : f.band;
    f.body = p > 0 && lethal ? 1.0f : f.body;
    f.near += lethal || p == 0 || p >= kCornerPoints ? 0.0f : cell;
  }
  return f;
}

// The state of a block's kLanes rollouts. Floats, not bools: a bool array in the lane loop stops
// GCC from vectorising it.
struct Lanes {
  float x[kLanes], y[kLanes], th[kLanes], cost[kLanes];
  // Motion primitives: rollouts 1..primitive_rollouts() hold a fixed speed and turn rate.
  float primitive[kLanes], prim_v[kLanes], prim_w[kLanes], prim_start[kLanes], prim_stop[kLanes];
  float crashed[kLanes], armed[kLanes], crashed_body[kLanes];  // the crash latch (kStops)
  float mover_armed[kLanes];                 // clear of every mover since step 0 (kStops)
  float hit_body[kLanes], hit_band[kLanes];  // paid the crash cost for the body, the band
  float term[kTerms][kLanes];                // per-term costs (kRecord)
};

template <bool kRecord>
void start_lanes(const RolloutInputs& in, int m0, Lanes& l) {
  const int primitives = primitive_rollouts(in.primitive_speeds, in.primitive_pivots);
  const float lim_v = in.max_v, lim_w = in.max_w;
  for (int i = 0; i < kLanes; ++i) {
    l.x[i] = in.x0;
    l.y[i] = in.y0;
    l.th[i] = in.yaw0;
    l.cost[i] = 0;
    const int j = m0 + i - 1;
    const bool is_primitive = j >= 0 && j < primitives;
    l.primitive[i] = is_primitive ? 1.0f : 0.0f;
    const int level = is_primitive ? j / kPrimitiveTurns : 0;
    const int turn = is_primitive ? j % kPrimitiveTurns : kPrimitiveTurns / 2;
    const bool pivot = level == in.primitive_speeds;
    const float speeds = static_cast<float>(in.primitive_speeds > 0 ? in.primitive_speeds : 1);
    l.prim_v[i] = lim_v * static_cast<float>(pivot ? 1 : level) / speeds;
    l.prim_w[i] = lim_w * static_cast<float>(turn - kPrimitiveTurns / 2) /
                  static_cast<float>(kPrimitiveTurns / 2);
    l.prim_start[i] = pivot ? static_cast<float>(in.primitive_turn_steps) : 0.0f;
    l.prim_stop[i] =
        l.prim_start[i] + (l.prim_v[i] > 0 ? in.primitive_reach / (l.prim_v[i] * in.dt) : 0.0f);
    l.crashed[i] = l.armed[i] = l.crashed_body[i] = l.hit_body[i] = l.hit_band[i] = 0;
    l.mover_armed[i] = 0;
    if constexpr (kRecord) {
      for (int t = 0; t < kTerms; ++t) l.term[t][i] = 0;
    }
  }
}

// kMovers for step k of a block, after advance(): a loop of its own, so that a world without
// movers runs the step as before.
template <bool kStops, bool kRecord>
void pay_movers(const RolloutInputs& in, int k, Lanes& l) {
  const float step_scale = in.dt_scaled ? in.dt : 1.0f;
  const float t = in.movers_age + static_cast<float>(k + 1) * in.dt;
  for (int i = 0; i < kLanes; ++i) {
    float touch;
    float mover = mover_term(in, l.x[i], l.y[i], t, touch) * step_scale;
    if constexpr (kStops) {
      // Within crash_stop_steps a touch after a clear step is a crash, as a wall's is.
      const float crash = touch * l.mover_armed[i] * (1.0f - l.crashed[i]);
      l.crashed[i] = crash > 0 ? 1.0f : l.crashed[i];
      l.crashed_body[i] = crash > 0 ? 1.0f : l.crashed_body[i];
      l.hit_body[i] = crash > l.hit_body[i] ? crash : l.hit_body[i];
      l.mover_armed[i] = touch > 0 ? l.mover_armed[i] : 1.0f;
      mover += crash * in.crash_cost * step_scale;
    }
    l.cost[i] += mover;
    if constexpr (kRecord) l.term[kMovers][i] += mover;
  }
}

// Step k of the block at m0, testing the first kPoints footprint points. kStops: a touch within
// crash_stop_steps stops a rollout (a template parameter, so that the paper's cost keeps a loop
// without the latch); kRecord: the per-term costs are kept.
template <bool kStops, bool kRecord, int kPoints>
[[gnu::always_inline]] inline void advance(const RolloutInputs& in, int m0, int k, Lanes& l) {
  const float dt = in.dt, lim_v = in.max_v, lim_w = in.max_w;
  const float set_v = in.clamp_factor * lim_v, set_w = in.clamp_factor * lim_w;
  const float step_scale = in.dt_scaled ? dt : 1.0f;
  const float uv = in.u_v[k], uw = in.u_w[k];
  float* dvk = in.dv + static_cast<std::size_t>(k) * in.padded + m0;
  float* dwk = in.dw + static_cast<std::size_t>(k) * in.padded + m0;
  const float nominal = 0.5f * (in.r_v * uv * uv + in.r_w * uw * uw);
#pragma GCC ivdep
  for (int i = 0; i < kLanes; ++i) {
    float v = uv + dvk[i], w = uw + dwk[i];
    v = v > lim_v ? set_v : (v < -lim_v ? -set_v : v);
    w = w > lim_w ? set_w : (w < -lim_w ? -set_w : w);
    const bool held = l.primitive[i] > 0;
    const float kf = static_cast<float>(k);
    const bool moving = kf >= l.prim_start[i] && kf < l.prim_stop[i];
    v = held ? (moving ? l.prim_v[i] : 0.0f) : v;
    w = held ? (k < in.primitive_turn_steps ? l.prim_w[i] : 0.0f) : w;
    const float ev = v - uv, ew = w - uw;  // the noise actually applied
    dvk[i] = ev;
    dwk[i] = ew;
    float s, c;
    sincos_f(l.th[i], s, c);
    const float go = kStops ? 1.0f - l.crashed[i] : 1.0f;  // a crashed rollout stays where it hit
    if constexpr (kStops) {
      l.x[i] += go * (v * c * dt);
      l.y[i] += go * (v * s * dt);
      l.th[i] += go * (w * dt);
    } else {
      l.x[i] += v * c * dt;
      l.y[i] += v * s * dt;
      l.th[i] += w * dt;
    }
    sincos_f(l.th[i], s, c);
    const float ex = l.x[i] - in.goal_x, ey = l.y[i] - in.goal_y;
    const float goal = goal_term(in, ex, ey, l.th[i]);
    const float distance = distance_term(in, ex, ey);
    const float hv = in.footprint_half + in.padding_per_speed * (v < 0 ? -v : v);
    const Footprint f = probe<kPoints>(in, l.x[i], l.y[i], c, s, hv);
    // kCollision and kInscribed: crash_cost per step on the body's or the band's touch.
    float body, band;
    if constexpr (kStops) {
      // Only a touch within the first crash_stop_steps, after a free step, stops the rollout:
      // one that starts in contact pays while in contact and may leave, and a touch later on
      // pays per step, as in the paper. The centre's band counts only once the rollout has been
      // clear: a robot standing in a gap that the 5 cm cells make look narrower than it is may
      // drive on through it. A stopped rollout pays for the touch that stopped it.
      const float band_armed = f.band * l.armed[i];
      const float hit = f.body > band_armed ? f.body : band_armed;
      const float touch = k < in.crash_stop_steps ? hit * l.armed[i] : 0.0f;
      const float was_crashed = l.crashed[i];
      l.crashed[i] = touch > l.crashed[i] ? touch : l.crashed[i];
      l.armed[i] = f.body + f.band > 0 ? l.armed[i] : 1.0f;
      l.crashed_body[i] = was_crashed > 0 ? l.crashed_body[i] : f.body;
      const float paid = l.crashed[i] > 0 ? 1.0f : hit;
      const float by_body =
          l.crashed[i] > 0 ? l.crashed_body[i] : f.body;  // not a bool: vectorises
      body = by_body > 0 ? paid : 0.0f;
      band = by_body > 0 ? 0.0f : paid;
    } else {
      body = f.body;
      band = f.body > 0 ? 0.0f : f.band;
    }
    l.hit_body[i] = body > l.hit_body[i] ? body : l.hit_body[i];
    l.hit_band[i] = band > l.hit_band[i] ? band : l.hit_band[i];
    const float crash = (body > band ? body : band) * in.crash_cost;
    const float proximity = proximity_term(in, f.near);
    const float control = control_term(in, uv, uw, ev, ew, nominal);
    // The order of the sum is part of the result (docs/design.md, "Determinism").
    l.cost[i] += ((((goal + distance) + crash) + proximity) + control) * step_scale;
    if constexpr (kRecord) {
      l.term[kGoal][i] += goal * step_scale;
      l.term[kDistance][i] += distance * step_scale;
      l.term[kCollision][i] += body * in.crash_cost * step_scale;
      l.term[kInscribed][i] += band * in.crash_cost * step_scale;
      l.term[kProximity][i] += proximity * step_scale;
      l.term[kControl][i] += control * step_scale;
    }
  }
}

// The block's whole horizon: the whole perimeter where a touch stops the rollout, the corners
// after, where touches only pay (kernels.hpp) and the perimeter would cost more lookups than the
// rest of a step.
template <bool kStops, bool kRecord>
[[gnu::always_inline]] inline void roll_block(const RolloutInputs& in, int m0, Lanes& l) {
  start_lanes<kRecord>(in, m0, l);
  const int perimeter_steps = kStops ? std::min(in.crash_stop_steps, in.horizon) : 0;
  for (int k = 0; k < perimeter_steps; ++k) {
    advance<kStops, kRecord, kFootprintPoints>(in, m0, k, l);
    if (in.mover_count > 0) pay_movers<kStops, kRecord>(in, k, l);
  }
  // Beyond crash_stop_steps a mover only pays: a guess seconds ahead is no reason to stop a
  // rollout.
  for (int k = perimeter_steps; k < in.horizon; ++k) {
    advance<kStops, kRecord, kCornerPoints>(in, m0, k, l);
    if (in.mover_count > 0) pay_movers<false, kRecord>(in, k, l);
  }
}

#undef GPMPPI_TERM

template <bool kStops>
void rollouts_impl(const RolloutInputs& in, int block_begin, int block_end, float* costs,
                   float* lethal) {
  for (int block = block_begin; block < block_end; ++block) {
    const int m0 = block * kLanes;
    Lanes l;
    roll_block<kStops, false>(in, m0, l);
    for (int i = 0; i < kLanes; ++i) {
      const bool live = m0 + i < in.samples;
      costs[m0 + i] = live ? l.cost[i] : 3.0e38f;  // padding: never weighted
    }
    if (lethal) {
      for (int i = 0; i < kLanes; ++i) {
        lethal[m0 + i] = m0 + i < in.samples ? l.hit_body[i] + 2 * l.hit_band[i] : 0.0f;
      }
    }
  }
}

}  // namespace

void rollouts(const RolloutInputs& in, int block_begin, int block_end, float* costs,
              float* lethal) {
  if (in.crash_stop_steps > 0) {
    rollouts_impl<true>(in, block_begin, block_end, costs, lethal);
  } else {
    rollouts_impl<false>(in, block_begin, block_end, costs, lethal);
  }
}

namespace {
struct FloorLanes {
  float x[kLanes], y[kLanes], th[kLanes], cost[kLanes];
};

template <int kPoints>
[[gnu::always_inline]] inline void floor_step(const RolloutInputs& in, int m0, int k,
                                              FloorLanes& l) {
  const float dt = in.dt, lim_v = in.max_v, lim_w = in.max_w, uv = in.u_v[k], uw = in.u_w[k];
  const float q_x = in.q_x, q_y = in.q_y, gx = in.goal_x, gy = in.goal_y, half = in.footprint_half;
  const float crash_cost = in.crash_cost, pad = in.padding_per_speed;
  float* dvk = in.dv + static_cast<std::size_t>(k) * in.padded + m0;
  float* dwk = in.dw + static_cast<std::size_t>(k) * in.padded + m0;
#pragma GCC ivdep
  for (int i = 0; i < kLanes; ++i) {
    float v = uv + dvk[i], w = uw + dwk[i];
    v = v > lim_v ? lim_v : (v < -lim_v ? -lim_v : v);
    w = w > lim_w ? lim_w : (w < -lim_w ? -lim_w : w);
    dvk[i] = v - uv;  // the noise applied, which the update weighs
    dwk[i] = w - uw;
    float s, c;
    sincos_f(l.th[i], s, c);
    l.x[i] += v * c * dt;
    l.y[i] += v * s * dt;
    l.th[i] += w * dt;
    const Footprint f = probe<kPoints>(in, l.x[i], l.y[i], c, s, half + pad * (v < 0 ? -v : v));
    const float ex = l.x[i] - gx, ey = l.y[i] - gy;
    l.cost[i] += q_x * ex * ex + q_y * ey * ey + (f.body + f.band) * crash_cost + f.near;
  }
}
}  // namespace

void floor_rollouts(const RolloutInputs& in, int block_begin, int block_end, float* costs) {
  const int stop_steps = std::min(in.crash_stop_steps, in.horizon);
  for (int block = block_begin; block < block_end; ++block) {
    const int m0 = block * kLanes;
    FloorLanes l;
    for (int i = 0; i < kLanes; ++i) {
      l.x[i] = in.x0;
      l.y[i] = in.y0;
      l.th[i] = in.yaw0;
      l.cost[i] = 0;
    }
    for (int k = 0; k < stop_steps; ++k) floor_step<kFootprintPoints>(in, m0, k, l);
    for (int k = stop_steps; k < in.horizon; ++k) floor_step<kCornerPoints>(in, m0, k, l);
    for (int i = 0; i < kLanes; ++i) costs[m0 + i] = l.cost[i];
  }
}

TermCosts nominal_terms(const RolloutInputs& in) {
  Lanes l;
  if (in.crash_stop_steps > 0) {
    roll_block<true, true>(in, 0, l);
  } else {
    roll_block<false, true>(in, 0, l);
  }
  TermCosts out{};
  for (int t = 0; t < kTerms; ++t) out[static_cast<std::size_t>(t)] = l.term[t][0];
  return out;
}

void gaussian_noise(std::uint64_t seed, std::uint64_t cycle, int samples, int padded, int k_begin,
                    int k_end, int m_begin, int m_end, float sigma_v, float sigma_w, float* dv,
                    float* dw) {
  const std::uint32_t a = key(seed, cycle, 1), b = key(seed, cycle, 2);
  for (int k = k_begin; k < k_end; ++k) {
    float* rv = dv + static_cast<std::size_t>(k) * padded;
    float* rw = dw + static_cast<std::size_t>(k) * padded;
    const std::uint32_t base = static_cast<std::uint32_t>(k) * static_cast<std::uint32_t>(padded);
#pragma GCC ivdep
    for (int m = m_begin; m < m_end; ++m) {
      float z0, z1;
      normal_pair(base + static_cast<std::uint32_t>(m), a, b, z0, z1);
      const bool live = m > 0 && m < samples;
      rv[m] = live ? sigma_v * z0 : 0.0f;
      rw[m] = live ? sigma_w * z1 : 0.0f;
    }
  }
}

void log_normal_noise(std::uint64_t seed, std::uint64_t cycle, int samples, int padded, int k_begin,
                      int k_end, int m_begin, int m_end, float sigma_v, float sigma_w, float mu_y,
                      float s_y, float* dv, float* dw) {
  const std::uint32_t a = key(seed, cycle, 3), b = key(seed, cycle, 4);
  const std::uint32_t c = key(seed, cycle, 5), d = key(seed, cycle, 6);
  for (int k = k_begin; k < k_end; ++k) {
    float* rv = dv + static_cast<std::size_t>(k) * padded;
    float* rw = dw + static_cast<std::size_t>(k) * padded;
    const std::uint32_t base = static_cast<std::uint32_t>(k) * static_cast<std::uint32_t>(padded);
#pragma GCC ivdep
    for (int m = m_begin; m < m_end; ++m) {
      float z0, z1, y0, y1;
      normal_pair(base + static_cast<std::uint32_t>(m), a, b, z0, z1);
      normal_pair(base + static_cast<std::uint32_t>(m), c, d, y0, y1);
      const bool live = m > 0 && m < samples;
      rv[m] = live ? sigma_v * z0 * exp_f(mu_y + s_y * y0) : 0.0f;
      rw[m] = live ? sigma_w * z1 * exp_f(mu_y + s_y * y1) : 0.0f;
    }
  }
}

void weighted_sum(const float* w, const float* noise, int padded, int k_begin, int k_end,
                  float* out) {
  for (int k = k_begin; k < k_end; ++k) {
    const float* row = noise + static_cast<std::size_t>(k) * padded;
    float acc[kLanes] = {};
    for (int m = 0; m < padded; m += kLanes) {
#pragma GCC ivdep
      for (int i = 0; i < kLanes; ++i) acc[i] += w[m + i] * row[m + i];
    }
    float total = 0;
    for (int i = 0; i < kLanes; ++i) total += acc[i];
    out[k] = total;
  }
}

}  // namespace gpmppi::mppi::kernels
