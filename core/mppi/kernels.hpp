#pragma once
// The hot loops of an MPPI cycle, in one translation unit with its own flags so that they
// vectorise while every lane rounds exactly as the source says (docs/design.md, "Determinism").
// Nothing here validates input: callers pass finite values.
// Layouts are structure-of-arrays, step-major: element (k, m) of an N x Mp array is [k * Mp + m],
// with Mp = the rollout count rounded up to a multiple of kLanes.

#include <array>
#include <cstdint>

namespace gpmppi::mppi::kernels {

inline constexpr int kLanes = 16;           ///< rollouts advanced together
inline constexpr int kPrimitiveTurns = 17;  ///< turn rates per primitive speed, -max..max

/// How many rollouts (after rollout 0) are motion primitives (RolloutInputs::primitive_speeds).
inline constexpr int primitive_rollouts(int speeds, bool pivots) {
  return speeds > 0 ? (speeds + (pivots ? 1 : 0)) * kPrimitiveTurns : 0;
}

/// The footprint's test points, body frame, in units of the half side: the centre, the four
/// corners, then three more on each edge (a point every quarter side, so that an obstacle at
/// least 0.15 m across that meets an edge of the padded 0.52 m square covers one of them).
/// The paper's cost (crash_stop_steps 0) tests the first kCornerPoints; the stopping cost tests
/// all of them in the steps where a touch stops a rollout.
inline constexpr int kCornerPoints = 5, kFootprintPoints = 17;
inline constexpr float kFootprintX[kFootprintPoints] = {0, 1,     1,  -1, -1, 1,     1, 1,   0.5f,
                                                        0, -0.5f, -1, -1, -1, -0.5f, 0, 0.5f};
inline constexpr float kFootprintY[kFootprintPoints] = {0,  1,  -1,    -1, 1,    0.5f, 0, -0.5f, -1,
                                                        -1, -1, -0.5f, 0,  0.5f, 1,    1, 1};

/// The terms of a rollout's cost, each a function in kernels.cpp with its weight in RolloutInputs
/// (docs/design.md, "Adding a cost term"). Per step: goal Q (q_x, q_y, q_yaw) on the error to the
/// target; distance q_distance times the distance to it; collision crash_cost when a perimeter
/// point is on a cell >= crash_level; inscribed crash_cost when, instead, the centre is on a cell
/// >= centre_crash_level; proximity from the corners' cells below crash_level; control the
/// control cost R of the noise about the nominal; movers mover_cost near where a tracked mover
/// will be at the step's time, and crash_cost when it touches the footprint there (a crash).
enum Term { kGoal, kDistance, kCollision, kInscribed, kProximity, kControl, kMovers, kTerms };
inline constexpr const char* kTermNames[kTerms] = {
    "goal", "distance", "collision", "inscribed", "proximity", "control", "movers"};
using TermCosts = std::array<float, kTerms>;

/// A cost grid for crash checks: cell (i, j) at [j * width + i], its cost in costmap_2d's units
/// (254 lethal, 253 inscribed, 0 free or unknown).
struct CrashGrid {
  const float* cells = nullptr;
  int width = 0, height = 0;
  float origin_x = 0, origin_y = 0;  ///< world position of the corner of cell (0, 0) [m]
  float inv_resolution = 20;         ///< [cells/m]
};

struct RolloutInputs {
  int samples = 0, padded = 0, horizon = 0;
  float dt = 0;
  const float* u_v = nullptr;  ///< nominal controls [horizon]
  const float* u_w = nullptr;
  float* dv = nullptr;  ///< noise [horizon * padded]; replaced by the noise actually applied
  float* dw = nullptr;  ///< (after the limits), which the update uses
  float x0 = 0, y0 = 0, yaw0 = 0;
  float goal_x = 0, goal_y = 0, goal_yaw = 0;
  float q_x = 0, q_y = 0, q_yaw = 0;
  float q_distance = 0;  ///< times the distance to the goal, per step
  /// Crash model: the footprint is a square of side 2 footprint_half; a step pays crash_cost
  /// (Term: collision, inscribed). The centre's band is an obstacle within footprint_half.
  float crash_cost = 0, footprint_half = 0;
  float padding_per_speed = 0;  ///< the square's half side grows by this times the step's |v|
  float crash_level = 1;
  float centre_crash_level = 1;
  float proximity_cost = 0;  ///< per step and corner, times the cell's cost, below crash_level
  CrashGrid grid;
  float r_v = 0, r_w = 0, gamma_u = 0;  ///< R = lambda / sigma per channel, gamma_u
  bool dt_scaled = false;
  /// A touch within the first crash_stop_steps stops the rollout where it hit, and it pays the
  /// crash cost every step after (MppiParams::crash_stop_time); 0: the paper's cost.
  int crash_stop_steps = 0;
  /// Speed levels of the motion primitives (0: none). Rollout 1 + l * kPrimitiveTurns + t holds
  /// v = max_v * l / primitive_speeds over the whole horizon, and turns at
  /// omega = max_w * (t - 8) / 8 for its first primitive_turn_steps steps, then drives straight,
  /// until it has covered primitive_reach metres, where it stops. With primitive_pivots, the
  /// rollouts of level l = primitive_speeds turn in place for primitive_turn_steps, then drive at
  /// max_v / primitive_speeds until they have covered primitive_reach.
  int primitive_speeds = 0;
  bool primitive_pivots = false;
  int primitive_turn_steps = 0;
  float primitive_reach = 3.0e38f;  ///< [m]
  float max_v = 0, max_w = 0;
  float clamp_factor = 1;  ///< an over-limit sample becomes clamp_factor * limit
  /// Tracked movers (x, y, vx, vy, radius each) seen movers_age [s] before step 0, none when
  /// mover_count is 0: step k, at t = movers_age + (k + 1) dt, pays mover_cost when the robot's
  /// centre is within radius + mover_clearance of a mover's x + vx t, y + vy t, ramping to 0
  /// mover_spread farther. Within crash_stop_steps, a centre within radius + mover_touch, after a
  /// clear step, is also a crash, as a wall's touch is.
  const std::array<float, 5>* movers = nullptr;
  int mover_count = 0;
  float movers_age = 0;
  float mover_cost = 0, mover_clearance = 0, mover_spread = 1;
  float mover_touch = 0;  ///< a mover this much beyond its radius touches the footprint [m]
};

/// Rolls out the blocks [block_begin, block_end) of kLanes rollouts and writes their costs, and
/// in `lethal` (when given) which crash terms each paid: 1 collision, 2 inscribed, 3 both, 0
/// neither. Rollouts beyond `samples` (padding) get cost 3e38 and lethal 0.
void rollouts(const RolloutInputs& in, int block_begin, int block_end, float* costs,
              float* lethal = nullptr);

/// The floor of rollouts() for a speed bench: the least a step of this cost model needs, fused
/// in the same lanes — the limits, the unicycle step with its sincos, the footprint's cell reads
/// (all kFootprintPoints within crash_stop_steps, kCornerPoints after) and the goal's quadratic
/// cost — with none of the crash latch, the primitives, the band or the other terms. Writes a
/// cost per rollout that means nothing; only its time does.
void floor_rollouts(const RolloutInputs& in, int block_begin, int block_end, float* costs);

/// The cost of rollout 0 term by term, for inputs of one block (padded = kLanes) whose noise is
/// zero: the nominal sequence's costs. The terms' sum is the rollout's cost up to rounding.
TermCosts nominal_terms(const RolloutInputs& in);

/// Gaussian noise for rows [k_begin, k_end) and rollouts [m_begin, m_end): dv = sigma_v z,
/// dw = sigma_w z'. Rollout 0 and the padding get 0. Counter-based: the value at
/// (seed, cycle, k, m) depends on nothing else.
void gaussian_noise(std::uint64_t seed, std::uint64_t cycle, int samples, int padded, int k_begin,
                    int k_end, int m_begin, int m_end, float sigma_v, float sigma_w, float* dv,
                    float* dw);

/// Normal–log-normal noise: du = sigma_n z exp(y), y ~ N(mu_y, s_y), per channel.
void log_normal_noise(std::uint64_t seed, std::uint64_t cycle, int samples, int padded, int k_begin,
                      int k_end, int m_begin, int m_end, float sigma_v, float sigma_w, float mu_y,
                      float s_y, float* dv, float* dw);

/// out[k] = sum_m w[m] * noise[k * padded + m] for rows [k_begin, k_end).
void weighted_sum(const float* w, const float* noise, int padded, int k_begin, int k_end,
                  float* out);

/// Scalar helpers exposed for tests: the polynomial sine/cosine and logarithm the kernels use.
void sincos_poly(float x, float& s, float& c);
float log_poly(float x);
float exp_poly(float x);

}  // namespace gpmppi::mppi::kernels
