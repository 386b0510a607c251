#include "mppi/kernels.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace gpmppi::mppi::kernels {
namespace {

TEST(Kernels, PolynomialSinCosLogExpAreAccurate) {
  for (double x = -40; x <= 40; x += 0.0137) {
    float s, c;
    sincos_poly(static_cast<float>(x), s, c);
    EXPECT_NEAR(s, std::sin(static_cast<float>(x)), 2e-6) << x;
    EXPECT_NEAR(c, std::cos(static_cast<float>(x)), 2e-6) << x;
  }
  for (double x = 1e-7; x <= 1; x *= 1.37)
    EXPECT_NEAR(log_poly(static_cast<float>(x)), std::log(x),
                2e-6 * std::max(1.0, std::abs(std::log(x))));
  for (double x = -5; x <= 5; x += 0.013)
    EXPECT_NEAR(exp_poly(static_cast<float>(x)) / std::exp(x), 1.0, 1e-6);
}

// Two steps of dt 0.5 from the origin toward (1, 0), R = 1 per channel, nu = 1200.
struct OneBlock {
  std::vector<float> u_v{1, 1}, u_w{0, 0}, dv, dw, costs;
  std::vector<float> grid;
  RolloutInputs in;
  OneBlock() : dv(2 * kLanes, 0.f), dw(2 * kLanes, 0.f), costs(kLanes, 0.f), grid(100, 0.f) {
    in.samples = kLanes;
    in.padded = kLanes;
    in.horizon = 2;
    in.dt = 0.5f;
    in.u_v = u_v.data();
    in.u_w = u_w.data();
    in.dv = dv.data();
    in.dw = dw.data();
    in.goal_x = 1;
    in.q_x = in.q_y = 2.5f;
    in.q_yaw = 5;
    in.crash_cost = 1000;
    in.footprint_half = 0.22f;
    in.grid = {grid.data(), 10, 10, 0, -5, 1};  // 1 m cells covering x in [0, 10), y in [-5, 5)
    in.r_v = in.r_w = 1;
    in.gamma_u = static_cast<float>((1200.0 - 1) / 2400.0);
    in.max_v = 1.5f;
    in.max_w = 2;
  }
  // `steps` steps straight at v, without noise.
  void straight(int steps, float v) {
    u_v.assign(steps, v);
    u_w.assign(steps, 0.f);
    dv.assign(steps * kLanes, 0.f);
    dw.assign(steps * kLanes, 0.f);
    in.u_v = u_v.data();
    in.u_w = u_w.data();
    in.dv = dv.data();
    in.dw = dw.data();
    in.horizon = steps;
  }
};

TEST(Kernels, OneRolloutsCostByHand) {
  OneBlock b;
  b.dv[1] = 0.5f;  // rollout 1: v = 1.5 at step 0, then 1
  rollouts(b.in, 0, 1, b.costs.data());
  const double gamma = 1199.0 / 2400.0;
  // Rollout 0 (no noise): x = 0.5, then 1.0; q = 2.5 * 0.25 + 0; control = 0.5 u^2 each step.
  EXPECT_NEAR(b.costs[0], 2.5 * 0.25 + 0.5 + 0 + 0.5, 1e-5);
  // Rollout 1: x = 0.75, then 1.25. Step 0: q 2.5 * 0.0625; control gamma * 0.25 + 1 * 0.5 + 0.5.
  EXPECT_NEAR(b.costs[1], 2.5 * 0.0625 + gamma * 0.25 + 0.5 + 0.5 + 2.5 * 0.0625 + 0.5, 1e-5);
}

TEST(Kernels, CrashCostPerStepOnAnOccupiedCell) {
  OneBlock b;
  b.grid[5 * 10 + 1] = 1;  // the cell x in [1, 2), y in [0, 1): the centre at step 1
  std::vector<float> lethal(kLanes, 0.f);
  rollouts(b.in, 0, 1, b.costs.data(), lethal.data());
  EXPECT_NEAR(b.costs[0], 2.5 * 0.25 + 0.5 + 0.5 + 1000, 1e-3);
  EXPECT_EQ(lethal[0], 1.f);  // the collision term: the body's front edge is on the cell too
}

TEST(Kernels, TheNominalsTermsAddUpToItsCost) {
  OneBlock b;
  b.grid[5 * 10 + 1] = 1;
  b.in.samples = 1;
  rollouts(b.in, 0, 1, b.costs.data());
  const TermCosts t = nominal_terms(b.in);
  EXPECT_NEAR(t[kGoal], 2.5 * 0.25, 1e-5);
  EXPECT_NEAR(t[kControl], 0.5 + 0.5, 1e-5);
  EXPECT_NEAR(t[kCollision], 1000, 1e-3);
  EXPECT_EQ(t[kInscribed], 0.f);
  EXPECT_EQ(t[kDistance], 0.f);
  EXPECT_EQ(t[kProximity], 0.f);
  float sum = 0;
  for (float term : t) sum += term;
  EXPECT_NEAR(sum, b.costs[0], 1e-3);
}

// The nominal is at x = 0.5 after step 0 (t = 0.5 s) and at x = 1 after step 1 (t = 1 s). A mover
// of radius 0.2 coming down x = 1 at 1 m/s from y = 1 is at (1, 0.5), then (1, 0): step 0 pays in
// the ramp (0.71 m off, within 0.61 + 0.5), step 1 in full. Seen 0.5 s earlier (movers_age), it
// is 0.5 m off at both steps: in full twice.
TEST(Kernels, AStepPaysWhereAMoverWillBeAtItsTime) {
  OneBlock b;
  const std::array<float, 5> mover{1, 1, 0, -1, 0.2f};
  b.in.movers = &mover;
  b.in.mover_count = 1;
  b.in.mover_cost = 1000;
  b.in.mover_clearance = 0.41f;
  b.in.mover_spread = 0.5f;
  const double ramp = (0.2 + 0.41 + 0.5 - std::sqrt(0.5)) / 0.5;
  EXPECT_NEAR(nominal_terms(b.in)[kMovers], 1000 * ramp + 1000, 0.05);
  b.in.movers_age = 0.5f;
  EXPECT_NEAR(nominal_terms(b.in)[kMovers], 2000, 1e-3);
  b.in.mover_count = 0;
  EXPECT_EQ(nominal_terms(b.in)[kMovers], 0.f);
}

// Four steps of 0.5 s at 1 m/s: x = 0.5, 1, 1.5, 2. A standing mover of radius 0.2 at (1.5, 0)
// touches the footprint's circle (0.31 m) from step 1 on, after the clear step 0; the ramp pays
// 0.4 of mover_cost at 0.5 m off, all of it at 0.2 m or nearer.
TEST(Kernels, AMoverTouchedWithinTheStopTimeIsACrashAndLaterOnlyPays) {
  OneBlock b;
  b.straight(4, 1.f);
  const std::array<float, 5> mover{1.5f, 0, 0, 0, 0.2f};
  b.in.movers = &mover;
  b.in.mover_count = 1;
  b.in.mover_cost = 100;
  b.in.mover_spread = 0.5f;
  b.in.mover_touch = 0.31f;
  b.in.crash_stop_steps = 2;
  TermCosts t = nominal_terms(b.in);
  // The touch at step 1 crashes: the rollout stays at x = 1, 0.5 m off, for steps 2 and 3.
  EXPECT_NEAR(t[kMovers], 40 + 1000 + 40 + 40, 1e-3);
  EXPECT_NEAR(t[kCollision], 2000, 1e-3);
  b.in.crash_stop_steps = 1;  // the touch comes after the stop time: it only pays, and drives on
  t = nominal_terms(b.in);
  EXPECT_NEAR(t[kMovers], 40 + 100 + 40, 1e-3);
  EXPECT_EQ(t[kCollision], 0.f);
}

// Three steps of 1.5 m/s (0.75 m each) through a wall one cell thick at x in [1, 2): only the
// second step's front point is on it.
struct ThroughAWall : OneBlock {
  explicit ThroughAWall(int wall_column) {
    straight(3, 1.5f);
    for (int j = 0; j < 10; ++j) grid[static_cast<std::size_t>(j) * 10 + wall_column] = 1;
  }
};

// One rollout of `steps` steps at speed v from (x0, 0) over a 40 x 40 grid of 5 cm cells on
// [-1, 1)^2, whose cell at (x, y) costs cost(x, y); the footprint's half side h. Its cost.
template <class Cost>
float one_rollout(double x0, float v, int steps, float h, int crash_stop_steps, Cost&& cost) {
  constexpr int kSide = 40;
  std::vector<float> grid(kSide * kSide, 0.f);
  for (int j = 0; j < kSide; ++j) {
    for (int i = 0; i < kSide; ++i) {
      grid[j * kSide + i] = cost(-1.0 + (i + 0.5) * 0.05, -1.0 + (j + 0.5) * 0.05);
    }
  }
  std::vector<float> u_v(steps, v), u_w(steps, 0.f), dv(steps * kLanes, 0.f),
      dw(steps * kLanes, 0.f), costs(kLanes);
  RolloutInputs in;
  in.samples = 1;
  in.padded = kLanes;
  in.horizon = steps;
  in.dt = 0.1f;
  in.u_v = u_v.data();
  in.u_w = u_w.data();
  in.dv = dv.data();
  in.dw = dw.data();
  in.x0 = static_cast<float>(x0);
  in.goal_x = v == 0 ? static_cast<float>(x0) : 0.f;
  in.crash_cost = 1000;
  in.footprint_half = h;
  in.crash_level = 254;
  in.centre_crash_level = 253;
  in.crash_stop_steps = crash_stop_steps;
  in.grid = {grid.data(), kSide, kSide, -1, -1, 20};
  in.max_v = 1.5f;
  in.max_w = 2;
  rollouts(in, 0, 1, costs.data());
  return costs[0];
}

// A 0.15 m post meets the front edge between the left corner and the edge's middle: no corner is
// on it, but it lies within the inscribed radius of the centre, which the inflation marks 253.
TEST(Kernels, APostBetweenTheCornersIsACrashThroughTheCentresInscribedBand) {
  auto post = [](double x, double y) {
    const double dx = std::max({0.20 - x, 0.0, x - 0.35}), dy = std::max({0.05 - y, 0.0, y - 0.20});
    const double d = std::hypot(dx, dy);
    return d == 0 ? 254.f : (d <= 0.22 ? 253.f : 0.f);
  };
  for (const double x0 : {0.0, -0.12}) {  // the square meets the post, then stands 10 cm short
    EXPECT_EQ(one_rollout(x0, 0, 1, 0.22f, 0, post), x0 == 0 ? 1000.f : 0.f) << x0;
  }
}

// In a door the centre may stand in the inscribed band all along (the rollout never arms it): a
// post that meets the front edge between a corner and the edge's middle is still a crash, through
// the points along the edge.
TEST(Kernels, APostOnAnEdgeIsACrashWhileTheCentreStandsInTheBand) {
  auto door = [](bool post) {
    return [post](double x, double y) {
      const bool on_post = post && x > 0.25 && x < 0.40 && y > 0.05 && y < 0.20;
      return on_post ? 254.f : (std::abs(y) < 0.05 ? 253.f : 0.f);
    };
  };
  // The front edge at 0.21 m, then 0.26 m: on the post at the second step.
  EXPECT_NEAR(one_rollout(-0.1, 0.5f, 2, 0.26f, 2, door(true)) -
                  one_rollout(-0.1, 0.5f, 2, 0.26f, 2, door(false)),
              1000.f, 1e-2);
}

TEST(Kernels, AStoppingCrashHoldsTheRolloutAtTheWallAndPaysEveryStepAfter) {
  const double control = 3 * 0.5 * 1.5 * 1.5;
  ThroughAWall paper(1);
  rollouts(paper.in, 0, 1, paper.costs.data());
  // x = 0.75, 1.5, 2.25 toward x = 1: the rollout goes on through the wall.
  EXPECT_NEAR(paper.costs[0], 2.5 * (0.0625 + 0.25 + 1.5625) + control + 1000, 1e-2);
  ThroughAWall stops(1);
  stops.in.crash_stop_steps = 3;
  rollouts(stops.in, 0, 1, stops.costs.data());
  // x = 0.75, 1.5 (the hit), then held at 1.5, paying the crash cost for both last steps.
  EXPECT_NEAR(stops.costs[0], 2.5 * (0.0625 + 0.25 + 0.25) + control + 2000, 1e-2);
}

TEST(Kernels, ARolloutThatStartsInContactIsFreeToLeave) {
  // The wall is the robot's own cell, x in [0, 1): step one's front point (0.97) is still on it.
  ThroughAWall paper(0), stops(0);
  stops.in.crash_stop_steps = 3;
  rollouts(paper.in, 0, 1, paper.costs.data());
  rollouts(stops.in, 0, 1, stops.costs.data());
  EXPECT_NEAR(paper.costs[0], 2.5 * (0.0625 + 0.25 + 1.5625) + 3 * 0.5 * 2.25 + 1000, 1e-2);
  EXPECT_EQ(stops.costs[0], paper.costs[0]);  // paid while in contact, then drove on
}

TEST(Kernels, MotionPrimitivesHoldTheirSpeedAndTurnRate) {
  OneBlock b;
  b.in.primitive_speeds = 1;      // rollouts 1..17: v = 0, omega = 2 * (t - 8) / 8 for t = 0..16
  b.in.primitive_turn_steps = 1;  // for the first step, then 0
  b.in.samples = b.in.padded = 2 * kLanes;
  b.dv.assign(2 * 2 * kLanes, 0.25f);
  b.dw.assign(2 * 2 * kLanes, 0.5f);
  b.in.dv = b.dv.data();
  b.in.dw = b.dw.data();
  b.costs.assign(2 * kLanes, 0.f);
  rollouts(b.in, 0, 2, b.costs.data());
  const int padded = 2 * kLanes;
  EXPECT_EQ(b.dv[0], 0.25f);          // rollout 0 is sampled here as any other
  EXPECT_EQ(b.dv[1], -1.f);           // primitive 0: v = 0 against u = 1
  EXPECT_EQ(b.dw[1], -2.f);           // and omega = -2
  EXPECT_EQ(b.dw[9], 0.f);            // primitive 8: omega = 0
  EXPECT_EQ(b.dw[17], 2.f);           // primitive 16: omega = 2
  EXPECT_EQ(b.dw[padded + 17], 0.f);  // … and 0 after the turn
  EXPECT_EQ(b.dv[18], 0.25f);         // rollout 18 is sampled as usual
  // Primitive 8 stands still: 2.5 * 1 per step; control gamma R ev^2 - R u^2 + R u^2 / 2.
  const double gamma = 1199.0 / 2400.0;
  EXPECT_NEAR(b.costs[9], 2 * (2.5 + gamma - 1 + 0.5), 1e-5);
}

TEST(Kernels, AMotionPrimitiveStopsOnceItHasCoveredItsReach) {
  OneBlock b;
  b.in.primitive_speeds = 2;  // rollouts 18..34: v = 0.75, 0.375 m per step of 0.5 s
  b.in.samples = b.in.padded = 3 * kLanes;
  b.dv.assign(2 * 3 * kLanes, 0.f);
  b.dw.assign(2 * 3 * kLanes, 0.f);
  b.in.dv = b.dv.data();
  b.in.dw = b.dw.data();
  b.costs.assign(3 * kLanes, 0.f);
  RolloutInputs far = b.in;
  b.in.primitive_reach = 0.3f;  // reached after the first step
  rollouts(b.in, 0, 3, b.costs.data());
  const int padded = 3 * kLanes, straight = 1 + kPrimitiveTurns + kPrimitiveTurns / 2;
  EXPECT_EQ(b.dv[straight], -0.25f);         // step 0: v = 0.75 against u = 1
  EXPECT_EQ(b.dv[padded + straight], -1.f);  // step 1: v = 0, the reach covered
  std::vector<float> dv(2 * 3 * kLanes, 0.f), dw(2 * 3 * kLanes, 0.f);
  far.dv = dv.data();
  far.dw = dw.data();
  rollouts(far, 0, 3, b.costs.data());
  EXPECT_EQ(dv[padded + straight], -0.25f);  // without a reach it holds its speed
}

TEST(Kernels, PivotPrimitivesTurnInPlaceThenDrive) {
  OneBlock b;
  b.in.primitive_speeds = 1;  // rollouts 1..17 stand and turn; 18..34 pivot, then drive at 1.5
  b.in.primitive_pivots = true;
  b.in.primitive_turn_steps = 1;
  b.in.samples = b.in.padded = 3 * kLanes;
  b.dv.assign(2 * 3 * kLanes, 0.f);
  b.dw.assign(2 * 3 * kLanes, 0.f);
  b.in.dv = b.dv.data();
  b.in.dw = b.dw.data();
  b.costs.assign(3 * kLanes, 0.f);
  rollouts(b.in, 0, 3, b.costs.data());
  const int padded = 3 * kLanes, pivot = 1 + kPrimitiveTurns;
  EXPECT_EQ(b.dv[pivot + 16], -1.f);           // step 0: v = 0 against u = 1, turning
  EXPECT_EQ(b.dw[pivot + 16], 2.f);            // at omega = 2
  EXPECT_EQ(b.dv[padded + pivot + 16], 0.5f);  // step 1: v = 1.5, straight
  EXPECT_EQ(b.dw[padded + pivot + 16], 0.f);
  EXPECT_EQ(b.dv[pivot + kPrimitiveTurns], 0.f);  // rollout 35 is sampled as usual
}

TEST(Kernels, ControlLimitsAndTheAuthorsClamp) {
  OneBlock b;
  b.u_v = {1.4f, 1.4f};
  b.dv[1] = 0.5f;   // 1.9: over the limit
  b.dw[2] = -2.5f;  // -2.5: over the limit
  rollouts(b.in, 0, 1, b.costs.data());
  EXPECT_NEAR(b.dv[1], 0.1f, 1e-6);  // the applied noise: 1.5 - 1.4
  EXPECT_NEAR(b.dw[2], -2.0f, 1e-6);
  OneBlock c;
  c.in.clamp_factor = 0.6f;
  c.u_v = {1.4f, 1.4f};
  c.dv[1] = 0.5f;
  rollouts(c.in, 0, 1, c.costs.data());
  EXPECT_NEAR(c.dv[1], 0.9f - 1.4f, 1e-6);  // 0.6 x 1.5
}

TEST(Kernels, UpdateOnTwoSamples) {
  std::vector<float> w(kLanes, 0.f), noise(2 * kLanes, 0.f), out(2, 0.f);
  w[0] = 2.0f / 3;
  w[1] = 1.0f / 3;
  noise[0] = 0.3f;  // k = 0
  noise[1] = -0.6f;
  noise[kLanes + 0] = 1.0f;  // k = 1
  noise[kLanes + 1] = 0.5f;
  weighted_sum(w.data(), noise.data(), kLanes, 0, 2, out.data());
  EXPECT_NEAR(out[0], 2.0 / 3 * 0.3 - 1.0 / 3 * 0.6, 1e-7);
  EXPECT_NEAR(out[1], 2.0 / 3 * 1.0 + 1.0 / 3 * 0.5, 1e-7);
}

struct Moments {
  double mean = 0, sd = 0;
};
Moments moments(const std::vector<float>& x, int padded, int samples, int rows) {
  double s = 0, s2 = 0;
  long n = 0;
  for (int k = 0; k < rows; ++k) {
    for (int m = 1; m < samples; ++m) {
      const double v = x[static_cast<std::size_t>(k) * padded + m];
      s += v;
      s2 += v * v;
      ++n;
    }
  }
  const double mean = s / n;
  return {mean, std::sqrt(s2 / n - mean * mean)};
}

TEST(Kernels, GaussianNoiseHasTheConfiguredStd) {
  const int padded = 2528, rows = 180;
  std::vector<float> dv(padded * rows), dw(padded * rows);
  gaussian_noise(7, 0, 2528, padded, 0, rows, 0, padded, 0.152f, 0.166f, dv.data(), dw.data());
  const Moments v = moments(dv, padded, 2528, rows), w = moments(dw, padded, 2528, rows);
  // 455k samples: the standard error of the std is about sigma / 950.
  EXPECT_NEAR(v.mean, 0, 0.001);
  EXPECT_NEAR(v.sd, 0.152, 0.0008);
  EXPECT_NEAR(w.sd, 0.166, 0.0008);
  EXPECT_EQ(dv[0], 0.f);  // rollout 0 is the nominal sequence
}

TEST(Kernels, NormalLogNormalMixtureMeanAndVariance) {
  const int padded = 2528, rows = 180;
  std::vector<float> dv(padded * rows), dw(padded * rows);
  const float mu = 1.0233f, s = 0.2220f;
  log_normal_noise(7, 0, 2528, padded, 0, rows, 0, padded, 0.045f, 0.047f, mu, s, dv.data(),
                   dw.data());
  const Moments v = moments(dv, padded, 2528, rows), w = moments(dw, padded, 2528, rows);
  // E[du] = 0; Var[du] = sigma^2 E[exp(2y)] = sigma^2 exp(2 mu + 2 s^2).
  const double factor = std::exp(mu + s * s);
  EXPECT_NEAR(v.mean, 0, 0.0005);
  EXPECT_NEAR(v.sd, 0.045 * factor, 0.001);  // 0.1315
  EXPECT_NEAR(w.sd, 0.047 * factor, 0.001);  // 0.1373
}

TEST(Kernels, NoiseIsCounterBasedWhateverTheSplit) {
  const int padded = 32, rows = 10;
  std::vector<float> a(padded * rows), b(padded * rows), aw(padded * rows), bw(padded * rows);
  gaussian_noise(3, 5, 30, padded, 0, rows, 0, padded, 1, 1, a.data(), aw.data());
  gaussian_noise(3, 5, 30, padded, 0, 4, 0, padded, 1, 1, b.data(), bw.data());
  gaussian_noise(3, 5, 30, padded, 4, rows, 0, padded, 1, 1, b.data(), bw.data());
  EXPECT_EQ(a, b);
  EXPECT_EQ(aw, bw);
  std::vector<float> c(padded * rows), cw(padded * rows);  // split by rollouts instead
  gaussian_noise(3, 5, 30, padded, 0, rows, 0, 16, 1, 1, c.data(), cw.data());
  gaussian_noise(3, 5, 30, padded, 0, rows, 16, padded, 1, 1, c.data(), cw.data());
  EXPECT_EQ(a, c);
  EXPECT_EQ(aw, cw);
  EXPECT_EQ(a[31], 0.f);  // padding
}

}  // namespace
}  // namespace gpmppi::mppi::kernels
