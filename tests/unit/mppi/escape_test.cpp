#include "mppi/escape.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cost_map.hpp"
#include "mppi/guidance.hpp"
#include "mppi/way.hpp"
#include "sim/diff_drive.hpp"
#include "sim/episode.hpp"
#include "sim/scene.hpp"

namespace gpmppi::mppi {
namespace {

using testing::wall_with_an_end;

// The escape's view of the way, as the planner gives it: found on map toward target.
std::optional<Target> escape_at(Escape& e, double t, double x, double y, double yaw,
                                const Target& target, const CrashMap& map) {
  if (!e.update(t, x, y, yaw)) return std::nullopt;
  WayFinder finder(MppiParams{}.way_clearance);
  Way way = finder.find(map, 0, x, y, target);
  return e.point(target, way);
}

TEST(Escape, AfterStandingStillForTheStallTimeItSteersAlongTheWay) {
  const CrashMap map = wall_with_an_end();
  EscapeParams p;
  Escape r(p);
  const Target target{3, 0, 0};
  std::optional<Target> point;
  double t = 0;
  for (; t < p.stall_time - 1e-9; t += 1.0 / 30) {
    EXPECT_FALSE(escape_at(r, t, 0, 0, 0, target, map)) << t;  // not yet stalled
  }
  point = escape_at(r, t + 1.0 / 30, 0, 0, 0, target, map);
  ASSERT_TRUE(point);
  EXPECT_TRUE(r.active());
  EXPECT_NEAR(std::hypot(point->x, point->y), p.lookahead, 0.15);
  EXPECT_GT(point->y, 0.5);  // toward the wall's end, not into the wall
  // Moving on releases it once the robot is release_distance from where it stood.
  EXPECT_TRUE(escape_at(r, t + 0.5, 0, 0.5, 1.0, target, map));
  EXPECT_FALSE(escape_at(r, t + 1.0, 0, 1.1, 1.2, target, map));
  EXPECT_FALSE(r.active());
}

TEST(Escape, AMovingRobotNeverEscapesAndNoWayMeansNone) {
  const CrashMap map = wall_with_an_end();
  Escape r(EscapeParams{});
  for (double t = 0; t < 5; t += 1.0 / 30) {
    EXPECT_FALSE(escape_at(r, t, 0.1 * t, 0, 0, {3, 0, 0}, map)) << t;
  }
  // Walled in all round: the robot stands still, and there is nothing to steer to.
  CrashMap boxed = map;
  for (int j = 0; j < 200; ++j) {
    for (int i = 0; i < 200; ++i) {
      const double x = -5 + (i + 0.5) * 0.05, y = -5 + (j + 0.5) * 0.05;
      if (std::max(std::abs(x), std::abs(y)) > 0.8) boxed.cells[j * 200 + i] = 254;
    }
  }
  Escape stuck(EscapeParams{});
  for (double t = 0; t < 5; t += 1.0 / 30) {
    EXPECT_FALSE(escape_at(stuck, t, 0, 0, 0, {3, 0, 0}, boxed)) << t;
  }
}

// A wall across the way 2 m ahead, 0.15 m thick, with a 0.7 m gap from y = 1.5 to 2.2.
struct WallWithAGap {
  sim::World world;
  CrashMap map;
  WallWithAGap() {
    world.boxes.push_back({"below", 2, -1.25, 0.5, 0, 0.15, 5.5, 1});  // y in [-4, 1.5]
    world.boxes.push_back({"above", 2, 3.1, 0.5, 0, 0.15, 1.8, 1});    // y in [2.2, 4]
    map = testing::cost_map_of(world, -5, -7.5, 300, 300);
  }
};

// Plain MPPI toward (5, 0) for 16 s from the origin, with or without the escape and the way
// rollouts: how close it came and whether the footprint touched.
std::pair<double, bool> drive_to_the_wall(bool escape, int way_rollouts) {
  const WallWithAGap scene;
  MppiParams p;
  p.way_rollouts = way_rollouts;
  Optimizer opt(p);
  Escape e(EscapeParams{});
  WayFinder finder(p.way_clearance);
  sim::DiffDrive base(sim::DiffDriveParams{}, {});
  const sim::Scene world(scene.world);
  sim::Episode episode(sim::EpisodeParams{}, {});  // for its crash test
  const Target goal{5, 0, 0};
  double closest = 1e9;
  bool collided = false;
  for (int k = 0; k < 480; ++k) {
    const auto& s = base.state();
    Target target = goal;
    Way way = finder.find(scene.map, 0, s.x, s.y, goal);
    if (escape && e.update(k / 30.0, s.x, s.y, s.yaw)) {
      if (auto point = e.point(goal, way)) target = *point;
    }
    const StepResult r = opt.step(s.x, s.y, s.yaw, target, scene.map, way);
    base.command(r.v, r.omega, k / 30.0);
    base.step(k / 30.0, 1.0 / 30);
    collided |= episode.collides(base.state(), world);
    closest = std::min(closest, std::hypot(goal.x - base.state().x, goal.y - base.state().y));
  }
  return {closest, collided};
}

// Plain MPPI stands 1 m before the wall for good: every motion toward the gap 1.25 m to the side
// costs more over the horizon than standing still (the way rollouts' too: the gap is a detour).
// The escape takes it through the gap to the goal, with the way rollouts and without.
TEST(Escape, PlainMppiFrozenBeforeAWallTakesTheGapBesideIt) {
  const auto [frozen, touched_frozen] = drive_to_the_wall(false, 0);
  EXPECT_GT(frozen, 3.5);
  EXPECT_FALSE(touched_frozen);
  const auto [escaped, touched] = drive_to_the_wall(true, 0);
  EXPECT_LT(escaped, 0.3);
  EXPECT_FALSE(touched);
  const auto [followed, touched_following] = drive_to_the_wall(true, 2);
  EXPECT_LT(followed, 0.3);
  EXPECT_FALSE(touched_following);
}

}  // namespace
}  // namespace gpmppi::mppi
