#include "sim/world_generators.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/scene.hpp"

namespace gpmppi::sim {
namespace {

TEST(WorldGenerators, ForestIsSeededAndKeepsTreesApart) {
  ForestParams p{-10, -10, 10, 10, 0.2, 0.1, 0.3, 3.0, 42};
  const World a = generate_forest(p), b = generate_forest(p);
  ASSERT_EQ(a.cylinders.size(), 80u);  // 0.2 trees/m^2 over 400 m^2
  EXPECT_EQ(a.cylinders[17].x, b.cylinders[17].x);
  p.seed = 43;
  EXPECT_NE(generate_forest(p).cylinders[17].x, a.cylinders[17].x);
  for (std::size_t i = 0; i < a.cylinders.size(); ++i) {
    const Cylinder& c = a.cylinders[i];
    EXPECT_GE(c.radius, 0.1);
    EXPECT_LE(c.radius, 0.3);
    for (std::size_t j = 0; j < i; ++j) {
      const Cylinder& o = a.cylinders[j];
      EXPECT_GT(std::hypot(c.x - o.x, c.y - o.y), c.radius + o.radius);
    }
  }
}

bool clear(const Scene& scene, double x, double y, double r) {
  for (double a = 0; a < 2 * M_PI; a += 0.1) {
    if (scene.occupied(x + r * std::cos(a), y + r * std::sin(a), 0, 1)) return false;
  }
  return !scene.occupied(x, y, 0, 1);
}

TEST(WorldGenerators, DrivableFindsTheWayAroundAWallAndNotThroughAClosedOne) {
  World w;
  w.boxes.push_back({"wall", 0, 0, 1, 0, 0.2, 6, 2});  // across x = 0, y in [-3, 3]
  const Bounds area{-5, -5, 5, 5};
  EXPECT_TRUE(drivable(w, area, -3, 0, 3, 0, 0.3));
  w.boxes.push_back({"top", 0, 4, 1, 0, 0.2, 2, 2});      // y in [3, 5]: the north way closed
  w.boxes.push_back({"bottom", 0, -4, 1, 0, 0.2, 2, 2});  // and the south
  EXPECT_FALSE(drivable(w, area, -3, 0, 3, 0, 0.3));
  EXPECT_TRUE(drivable(w, area, -3, 0, -3, 3, 0.3));
}

TEST(WorldGenerators, EndpointsKeepTheirRules) {
  const World forest = generate_forest({-20, -20, 20, 20, 0.3, 0.1, 0.3, 3.0, 5});
  const Scene scene(forest);
  const Bounds area{-20, -20, 20, 20};
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const EndpointRules rules;
    const auto e = pick_endpoints(forest, area, rules, seed);
    ASSERT_TRUE(e) << "seed " << seed;
    const double d = std::hypot(e->goal_x - e->start_x, e->goal_y - e->start_y);
    EXPECT_GE(d, rules.min_distance);
    EXPECT_LE(d, rules.max_distance);
    EXPECT_TRUE(clear(scene, e->start_x, e->start_y, rules.clearance));
    EXPECT_TRUE(clear(scene, e->goal_x, e->goal_y, rules.clearance));
    EXPECT_TRUE(drivable(forest, area, e->start_x, e->start_y, e->goal_x, e->goal_y,
                         rules.drive_clearance));
    EXPECT_NEAR(e->start_yaw, std::atan2(e->goal_y - e->start_y, e->goal_x - e->start_x), 1e-12);
  }
}

TEST(WorldGenerators, AMazeHasAUTrapAcrossTheStraightWay) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    MazeParams p;
    p.seed = seed;
    const Maze m = generate_maze(p);
    const Maze again = generate_maze(p);
    ASSERT_EQ(m.world.boxes.size(), again.world.boxes.size());
    EXPECT_EQ(m.ends.goal_x, again.ends.goal_x);
    // 4 arena walls, 3 walls per trap, the straight walls.
    EXPECT_EQ(m.world.boxes.size(), 4u + 3u * p.traps + p.walls);
    const Scene scene(m.world);
    // The straight line from start to goal is blocked (by the first trap)...
    bool blocked = false;
    for (double t = 0; t <= 1; t += 0.005) {
      blocked |= scene.occupied(m.ends.start_x + t * (m.ends.goal_x - m.ends.start_x),
                                m.ends.start_y + t * (m.ends.goal_y - m.ends.start_y), 0, 1);
    }
    EXPECT_TRUE(blocked) << "seed " << seed;
    // ...and a way around it is free.
    const double h = p.size / 2;
    EXPECT_TRUE(drivable(m.world, {-h, -h, h, h}, m.ends.start_x, m.ends.start_y, m.ends.goal_x,
                         m.ends.goal_y, p.rules.drive_clearance));
  }
}

}  // namespace
}  // namespace gpmppi::sim
