// Movers: where each motion puts a mover at a time, what rays and the episode make of it, and the
// world file's movers.
#include "sim/movers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "sim/dynamic_generator.hpp"
#include "sim/episode.hpp"
#include "sim/scene.hpp"
#include "sim/world_file.hpp"

namespace gpmppi::sim {
namespace {

Mover person(Motion::Kind kind, std::vector<std::array<double, 2>> points, double speed) {
  Mover m;
  m.name = "p";
  m.radius = 0.25;
  m.motion.kind = kind;
  m.motion.points = std::move(points);
  m.motion.speed = speed;
  return m;
}

TEST(MoverPath, ASegmentGoesBackAndForthAtItsSpeed) {
  const MoverPath path(person(Motion::Kind::kSegment, {{0, 0}, {4, 0}}, 2).motion);
  EXPECT_DOUBLE_EQ(path.at(1).x, 2);
  EXPECT_DOUBLE_EQ(path.at(1).vx, 2);
  EXPECT_DOUBLE_EQ(path.at(3).x, 2);  // on the way back
  EXPECT_DOUBLE_EQ(path.at(3).vx, -2);
  EXPECT_NEAR(std::abs(path.at(3).yaw), M_PI, 1e-12);
  EXPECT_DOUBLE_EQ(path.at(4).x, 0);
}

TEST(MoverPath, ALoopGoesRoundAndAWalkStaysInItsRegion) {
  const MoverPath loop(person(Motion::Kind::kLoop, {{0, 0}, {2, 0}, {2, 2}, {0, 2}}, 1).motion);
  EXPECT_NEAR(loop.at(3).x, 2, 1e-12);
  EXPECT_NEAR(loop.at(3).y, 1, 1e-12);
  EXPECT_NEAR(loop.at(5).x, 1, 1e-12);
  EXPECT_NEAR(loop.at(5).y, 2, 1e-12);
  EXPECT_NEAR(loop.at(8).x, 0, 1e-12);  // round once
  Mover w = person(Motion::Kind::kWalk, {{-1, -2}, {3, 1}}, 1.2);
  const MoverPath walk(w.motion);
  double moved = 0;
  for (double t = 0; t < 300; t += 0.1) {
    const MoverPose p = walk.at(t);
    EXPECT_GE(p.x, -1);
    EXPECT_LE(p.x, 3);
    EXPECT_GE(p.y, -2);
    EXPECT_LE(p.y, 1);
    EXPECT_NEAR(std::hypot(p.vx, p.vy), 1.2, 1e-9);
    moved = std::max(moved, std::hypot(p.x - walk.at(0).x, p.y - walk.at(0).y));
  }
  EXPECT_GT(moved, 1.0);
  w.motion.seed = 2;
  EXPECT_NE(MoverPath(w.motion).at(10).x, walk.at(10).x);
}

TEST(Scene, RaysSeeAMoverWhereItIsAtTheTimePlaced) {
  World world;
  world.movers.push_back(person(Motion::Kind::kSegment, {{5, -3}, {5, 3}}, 1));
  Scene scene(world);
  const Ray ahead{{0, 0, 0.5}, {1, 0, 0}};
  scene.place_movers(0);  // at (5, -3): off the ray
  EXPECT_TRUE(std::isinf(scene.cast(ahead, 20)));
  scene.place_movers(3);  // at (5, 0): across it
  EXPECT_NEAR(scene.cast(ahead, 20), 4.75, 1e-9);
  const double slope = 0, max_s = 20;
  double s = 0;
  Scene::Scratch scratch;
  scene.cast_column({0, 0, 0.5}, 0, &slope, &max_s, 1, &s, scratch);
  EXPECT_NEAR(s, 4.75, 1e-9);
}

TEST(Episode, DrivingIntoAMoverIsTheRobotsFaultAndBeingRunIntoIsNot) {
  World world;
  world.movers.push_back(person(Motion::Kind::kSegment, {{0, -3}, {0, 3}}, 1));
  Scene scene(world);
  scene.place_movers(3);  // at the origin
  const EpisodeParams params;
  Episode standing(params, {10, 0, 0});
  EXPECT_EQ(standing.update(3, {0.3, 0, 0, 0, 0}, scene), Outcome::kStruck);
  Episode driving(params, {10, 0, 0});
  EXPECT_EQ(driving.update(3, {-0.3, 0, 0, 0.5, 0}, scene), Outcome::kCollided);
  Episode fleeing(params, {10, 0, 0});
  EXPECT_EQ(fleeing.update(3, {0.3, 0, 0, 0.5, 0}, scene), Outcome::kStruck);
}

TEST(WorldFile, MoversAreWrittenAndReadBack) {
  const auto dir = std::filesystem::temp_directory_path() / "gpmppi_movers_test";
  std::filesystem::create_directories(dir);
  const DynamicWorld d = generate_dynamic({});
  ASSERT_GE(d.world.movers.size(), 3u);
  save_world_yaml(d.world, (dir / "w.yaml").string());
  const World back = load_world((dir / "w.yaml").string());
  ASSERT_EQ(back.movers.size(), d.world.movers.size());
  for (std::size_t i = 0; i < back.movers.size(); ++i) {
    const MoverPose a = MoverPath(d.world.movers[i].motion).at(17.3);
    const MoverPose b = MoverPath(back.movers[i].motion).at(17.3);
    EXPECT_NEAR(a.x, b.x, 1e-6) << back.movers[i].name;
    EXPECT_NEAR(a.y, b.y, 1e-6) << back.movers[i].name;
  }
  std::filesystem::remove_all(dir);
}

TEST(DynamicWorlds, EveryMoverCrossesTheWayAndNoneWalksThroughAnObstacle) {
  for (std::uint64_t seed = 1; seed <= 9; ++seed) {
    DynamicParams p;
    p.seed = seed;
    const DynamicWorld d = generate_dynamic(p);
    SCOPED_TRACE(d.world.name);
    EXPECT_GE(d.world.movers.size(), 3u);
    EXPECT_LE(d.world.movers.size(), 10u);
    World fixed = d.world;
    fixed.movers.clear();
    const Scene scene(fixed);
    for (const Mover& m : d.world.movers) {
      EXPECT_GE(m.motion.speed, 0.3);
      EXPECT_LE(m.motion.speed, 1.5);
      const MoverPath path(m.motion);
      const double r = m.radius > 0 ? m.radius : 0.5 * std::hypot(m.sx, m.sy);
      for (double t = 0; t < 120; t += 0.25) {
        const MoverPose q = path.at(t);
        EXPECT_FALSE(scene.overlaps_rect(q.x, q.y, 0, r, r, 0.05, 2)) << m.name << " t " << t;
      }
    }
  }
}

}  // namespace
}  // namespace gpmppi::sim
