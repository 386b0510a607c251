// The optimiser as a whole, and in closed loop with the simulator's base: it reaches a goal on an
// empty map, does not crash into a wall, stalls in a U-shaped trap, and leaves the trap in
// recovery mode when a subgoal points around it.
#include "mppi/optimizer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "cost_map.hpp"
#include "mppi/guidance.hpp"
#include "sim/diff_drive.hpp"
#include "sim/episode.hpp"
#include "sim/field_generator.hpp"

namespace gpmppi::mppi {
namespace {

CrashMap empty_map() {
  CrashMap m;
  m.width = m.height = 400;
  m.origin_x = m.origin_y = -10;
  m.resolution = 0.05;
  m.cells.assign(400 * 400, 0.f);
  return m;
}

// Marks the cells of an axis-aligned box grown by `inflate` [m].
void add_box(CrashMap& m, double x0, double y0, double x1, double y1, double inflate = 0.05) {
  for (int j = 0; j < m.height; ++j) {
    for (int i = 0; i < m.width; ++i) {
      const double x = m.origin_x + (i + 0.5) * m.resolution,
                   y = m.origin_y + (j + 0.5) * m.resolution;
      if (x > x0 - inflate && x < x1 + inflate && y > y0 - inflate && y < y1 + inflate) {
        m.cells[j * m.width + i] = 254;
      }
    }
  }
}

sim::World as_world(const std::vector<std::array<double, 4>>& boxes) {
  sim::World w;
  for (const auto& b : boxes) {
    w.boxes.push_back(
        {"b", (b[0] + b[2]) / 2, (b[1] + b[3]) / 2, 0.5, 0, b[2] - b[0], b[3] - b[1], 1});
  }
  return w;
}

struct Outcome {
  sim::BaseState end;
  bool collided = false;
  double closest = 1e9;  // to the goal
  double max_x = -1e9;   // furthest along x
  int recovery_steps = 0;
};

Outcome drive(Optimizer& opt, Guidance& guidance, const CrashMap& map, const sim::World& world,
              const Target& goal, const std::vector<Candidate>& subgoal, int steps,
              sim::BaseState start = {}) {
  sim::DiffDrive base(sim::DiffDriveParams{}, start);
  const sim::Scene scene(world);
  sim::Episode episode(sim::EpisodeParams{}, {});  // for its crash test
  Outcome o;
  StepResult last;
  for (int k = 0; k < steps; ++k) {
    const auto& s = base.state();
    const Target target =
        guidance.choose(s.x, s.y, goal, subgoal, last.mean_speed, last.plan_blocked);
    o.recovery_steps += guidance.mode() == Mode::kRecovery;
    const StepResult r = opt.step(s.x, s.y, s.yaw, target, map);
    last = r;
    const double t = k / 30.0;
    base.command(r.v, r.omega, t);
    base.step(t, 1.0 / 30);
    o.collided |= episode.collides(base.state(), scene);
    o.closest = std::min(o.closest, std::hypot(goal.x - base.state().x, goal.y - base.state().y));
    o.max_x = std::max(o.max_x, base.state().x);
  }
  o.end = base.state();
  return o;
}

TEST(Optimizer, WeightsFollowTheCostsShiftedBySMin) {
  MppiParams p;
  p.samples = 80;  // room for the 68 primitives and some sampled rollouts
  p.horizon = 30;
  Optimizer opt(p);
  const CrashMap map = empty_map();
  opt.step(0, 0, 0, {3, 0, 0}, map);
  const auto& c = opt.costs();
  const auto& w = opt.weights();
  const float s_min = *std::min_element(c.begin(), c.begin() + p.samples);
  double eta = 0, total = 0;
  for (int m = 0; m < p.samples; ++m) eta += std::exp(-(c[m] - s_min) / p.lambda);
  for (int m = 0; m < p.samples; ++m) {
    EXPECT_NEAR(w[m], std::exp(-(c[m] - s_min) / p.lambda) / eta, 1e-6);
    total += w[m];
  }
  EXPECT_NEAR(total, 1.0, 1e-5);
}

TEST(Optimizer, DeterministicWhateverTheThreadCount) {
  MppiParams p;
  p.samples = 500;
  p.threads = 1;
  Optimizer one(p);
  p.threads = 3;
  Optimizer three(p);
  CrashMap map = empty_map();
  add_box(map, 2, -1, 2.2, 1);
  for (int k = 0; k < 5; ++k) {
    const StepResult a = one.step(0, 0, 0.1 * k, {4, 0.5, 0}, map);
    const StepResult b = three.step(0, 0, 0.1 * k, {4, 0.5, 0}, map);
    EXPECT_EQ(a.v, b.v);
    EXPECT_EQ(a.omega, b.omega);
    EXPECT_EQ(one.optimal_v(), three.optimal_v());
  }
}

TEST(Optimizer, RefusesBadParams) {
  MppiParams p;
  p.samples = 1;
  p.sg_window = 50;
  try {
    Optimizer opt(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(
        std::string(e.what()),
        "mppi.samples (1) must be in 2..65536; mppi.sg_window (50) must be 0 or odd, >= 3 and "
        "< 2 * horizon; mppi.primitive_speeds (3) must be >= 0 and leave room: 1 + 17 * "
        "(primitive_speeds + primitive_pivots) + way_rollouts < samples");
  }
}

TEST(Optimizer, ReachesAGoalFiveMetresAwayOnAnEmptyMap) {
  for (Sampler sampler : {Sampler::kGaussian, Sampler::kNormalLogNormal}) {
    MppiParams p;
    Optimizer opt(p, sampler);
    Guidance g(Controller::kMppi, {});
    const Outcome o = drive(opt, g, empty_map(), {}, {5, 0, 0}, {}, 300);
    EXPECT_LT(o.closest, 0.25) << static_cast<int>(sampler);
    EXPECT_FALSE(o.collided);
  }
}

TEST(Optimizer, DoesNotCrashIntoAWallAhead) {
  CrashMap map = empty_map();
  add_box(map, 2.0, -3, 2.3, 3, 0.1);
  const sim::World world = as_world({{2.0, -3, 2.3, 3}});
  MppiParams p;
  Optimizer opt(p);
  Guidance g(Controller::kMppi, {});
  const Outcome o = drive(opt, g, map, world, {5, 0, 0}, {}, 300);
  EXPECT_FALSE(o.collided);
  EXPECT_LT(o.max_x, 2.0);
}

TEST(Optimizer, AnUpdateThatIsNotFiniteResetsAndCommandsZero) {
  MppiParams p;
  p.samples = 256;
  p.horizon = 30;
  p.sg_window = 0;
  Optimizer opt(p);
  const CrashMap map = empty_map();
  // Finite in double, but its squared error overflows float: every rollout's cost is infinite.
  const StepResult bad = opt.step(3e38, 0, 0, {0, 0, 0}, map);
  EXPECT_TRUE(bad.reset);
  EXPECT_EQ(bad.v, 0);
  EXPECT_EQ(bad.omega, 0);
  const StepResult next = opt.step(0, 0, 0, {2, 0, 0}, map);
  EXPECT_FALSE(next.reset);
  EXPECT_TRUE(std::isfinite(next.v) && std::isfinite(next.omega));
  EXPECT_GT(next.v, 0);
}

TEST(Optimizer, StopsAtAGoalJustShortOfAWall) {
  // The goal 0.8 m ahead, a wall 0.5 m behind it: a plan that overshoots pays for the wall.
  CrashMap map = empty_map();
  add_box(map, 1.5, -3, 1.7, 3, 0.1);
  const sim::World world = as_world({{1.5, -3, 1.7, 3}});
  MppiParams p;
  Optimizer opt(p);
  Guidance g(Controller::kMppi, {});
  const Outcome o = drive(opt, g, map, world, {0.8, 0, 0}, {}, 150);
  EXPECT_FALSE(o.collided);
  EXPECT_LT(o.closest, 0.1);
  EXPECT_LT(std::hypot(o.end.x - 0.8, o.end.y), 0.1);
}

// A U open toward the robot (-x), the goal behind its bottom.
struct Trap {
  CrashMap map = empty_map();
  sim::World world;
  Trap() {
    const std::vector<std::array<double, 4>> walls = {
        {3.0, -2.0, 3.3, 2.0}, {0.5, 1.7, 3.3, 2.0}, {0.5, -2.0, 3.3, -1.7}};
    for (const auto& w : walls) add_box(map, w[0], w[1], w[2], w[3], 0.1);
    world = as_world(walls);
  }
};

TEST(Optimizer, SaysWhenTheBestPlanGoesThroughAWall) {
  // A wide wall 0.3 m thick 1.5 m ahead, the target 6 m behind it: the paper's cost prices the
  // wall per step, so the optimal plan crosses it; on an open map it does not touch anything.
  CrashMap wall = empty_map();
  add_box(wall, 1.5, -9, 1.7, 9);
  MppiParams p;
  p.crash_stop_time = 0;  // the paper's cost and footprint
  p.footprint_padding = p.padding_per_speed = 0;
  Optimizer through(p), open(p);
  StepResult last;
  bool blocked_open = false;
  for (int k = 0; k < 60; ++k) {
    last = through.step(0, 0, 0, {8, 0, 0}, wall);
    blocked_open |= open.step(0, 0, 0, {8, 0, 0}, empty_map()).plan_blocked;
  }
  EXPECT_TRUE(last.plan_blocked);
  EXPECT_GE(last.terms[kernels::kCollision], p.crash_cost);  // and it pays for the wall
  EXPECT_FALSE(blocked_open);
}

TEST(Optimizer, SaysWhichTermsThePlanPaysAndWhichCrashTermsBlockedTheRollouts) {
  // A wall 0.35 m ahead of the front edge, the target behind it.
  CrashMap wall = empty_map();
  add_box(wall, 0.6, -9, 0.9, 9, 0);
  MppiParams p;
  Optimizer blocked(p), open(p);
  StepResult b, o;
  for (int k = 0; k < 30; ++k) {
    b = blocked.step(0, 0, 0, {8, 0, 0}, wall);
    o = open.step(0, 0, 0, {8, 0, 0}, empty_map());
  }
  using kernels::kCollision, kernels::kInscribed, kernels::kGoal;
  // Most rollouts drive on into the wall; the plan stands short of it and pays no crash.
  EXPECT_GT(b.lethal_share[kCollision], 0.5f);
  EXPECT_LE(b.lethal_share[kCollision], 1.f);
  EXPECT_EQ(b.terms[kCollision], 0.f);
  EXPECT_GT(b.terms[kGoal], 0.f);
  EXPECT_EQ(o.lethal_share[kCollision], 0.f);
  EXPECT_EQ(o.lethal_share[kInscribed], 0.f);
  EXPECT_LT(o.terms[kGoal], b.terms[kGoal]);  // on the open map the plan gets closer
}

TEST(Optimizer, PlainMppiStallsInAUShapedTrap) {
  Trap trap;
  MppiParams p;
  Optimizer opt(p);
  Guidance g(Controller::kMppi, {});
  const Outcome o = drive(opt, g, trap.map, trap.world, {6, 0, 0}, {}, 600);
  EXPECT_FALSE(o.collided);
  EXPECT_GT(o.closest, 2.5);  // never past the bottom of the U
  EXPECT_GT(o.end.x, 0.5);    // still inside it after 20 s
  EXPECT_LT(o.end.x, 3.0);
  EXPECT_LT(std::abs(o.end.y), 1.7);
}

TEST(Optimizer, RecoveryModeLeavesTheTrapTowardASubgoalAroundIt) {
  Trap trap;
  MppiParams p;
  Optimizer opt(p);
  Guidance g(Controller::kGpMppiRm, {});
  const Candidate subgoal{0.0, 4.0, 0.0};  // beside the trap's mouth, as a GP frontier would be
  const Outcome o = drive(opt, g, trap.map, trap.world, {6, 0, 0}, {subgoal}, 600);
  EXPECT_FALSE(o.collided);
  EXPECT_GT(o.recovery_steps, 0);
  EXPECT_TRUE(std::abs(o.end.y) > 2.0 || o.end.x > 3.3 || o.end.x < 0.5)
      << o.end.x << " " << o.end.y;
}

// The plan MPPI returns is a smoothed average, not a rollout that was costed. Through a constrained
// field it never touches a crash cell within crash_stop_time from the robot's pose (without the
// check after smoothing, 23 plans did and the robot stood 7 m short), and the robot reaches.
TEST(Optimizer, ThePlanNeverCrashesWithinCrashStopTime) {
  sim::FieldParams fp;
  fp.fill = 0.25;
  fp.smooth = 1;
  fp.seed = 4;
  const sim::Field field = sim::generate_field(fp);
  const CrashMap map = testing::cost_map_of(field.world, -3, -3, 240, 120);
  MppiParams p;
  p.seed = 4;
  Optimizer opt(p);
  const double h = p.footprint_half + p.footprint_padding;
  auto touches = [&](double x, double y, double yaw) {
    const double c = std::cos(yaw) * h, s = std::sin(yaw) * h;
    const double fx[5] = {x, x + c - s, x + c + s, x - c + s, x - c - s};
    const double fy[5] = {y, y + s + c, y + s - c, y - s - c, y - s + c};
    for (int q = 0; q < 5; ++q) {
      const int i = static_cast<int>(std::floor((fx[q] - map.origin_x) / map.resolution));
      const int j = static_cast<int>(std::floor((fy[q] - map.origin_y) / map.resolution));
      if (i < 0 || j < 0 || i >= map.width || j >= map.height) continue;
      if (map.cells[j * map.width + i] >= (q == 0 ? 253.f : 254.f)) return true;
    }
    return false;
  };
  sim::DiffDrive base(sim::DiffDriveParams{}, {field.ends.start_x, field.ends.start_y, 0, 0, 0});
  const int stop_steps = static_cast<int>(std::lround(p.crash_stop_time / p.dt));
  int crashing_plans = 0;
  for (int k = 0; k < 600; ++k) {
    const auto s = base.state();
    const StepResult r = opt.step(s.x, s.y, s.yaw, {field.ends.goal_x, 0, 0}, map);
    double x = s.x, y = s.y, yaw = s.yaw;
    bool was_free = !touches(x, y, yaw), crashes = false;
    for (int i = 0; i < stop_steps; ++i) {
      x += opt.optimal_v()[i] * std::cos(yaw) * p.dt;
      y += opt.optimal_v()[i] * std::sin(yaw) * p.dt;
      yaw += opt.optimal_w()[i] * p.dt;
      const bool hit = touches(x, y, yaw);
      crashes = crashes || (hit && was_free);
      was_free = was_free || !hit;
    }
    crashing_plans += crashes;
    base.command(r.v, r.omega, k * p.dt);
    base.step(k * p.dt, p.dt);
  }
  EXPECT_EQ(crashing_plans, 0);
  EXPECT_NEAR(base.state().x, field.ends.goal_x, 0.3);
}

}  // namespace
}  // namespace gpmppi::mppi
