#include "sim/episode.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gpmppi::sim {
namespace {

Scene box_scene() {
  World w;
  w.boxes.push_back({"box", 5, 0, 0.5, 0, 1, 1, 1});  // x in [4.5, 5.5]
  return Scene(w);
}

Episode goal_at(double x, double y, double yaw) {
  EpisodeParams p;
  p.stuck_time = 5;
  p.time_limit = 60;
  return Episode(p, {x, y, yaw});
}

TEST(Episode, ReachedWithinDistanceAndHeading) {
  const Scene scene = box_scene();
  Episode e = goal_at(0, 3, 1.0);
  EXPECT_EQ(e.update(1, {0, 2.8, 1.2, 0, 0}, scene), Outcome::kRunning);  // 0.2 rad off
  EXPECT_EQ(e.update(2, {0.1, 2.85, 1.1, 0, 0}, scene), Outcome::kReached);
  EXPECT_EQ(e.update(3, {9, 9, 0, 0, 0}, scene), Outcome::kReached);  // final
}

TEST(Episode, CollidesWhenTheFootprintsFrontTouches) {
  const Scene scene = box_scene();
  Episode e = goal_at(10, 0, 0);
  EXPECT_EQ(e.update(0, {4.2, 0, 0, 0, 0}, scene), Outcome::kRunning);     // front point at 4.42
  EXPECT_EQ(e.update(0.1, {4.3, 0, 0, 0, 0}, scene), Outcome::kCollided);  // at 4.52
}

// A 0.15 m post that meets the square's edge between its corners and its edge's middle, and one
// that meets only a corner (0.31 m from the centre): points on the body axes saw neither.
TEST(Episode, CollidesWhereAPostMeetsAnEdgeOrACorner) {
  for (const bool corner : {false, true}) {
    World w;
    // Edge: the post's near face 1 cm inside the left edge (y = 0.22), x from 0.03 to 0.18.
    // Corner: the post beyond the front-left corner, 1 cm into the square diagonally.
    const double x = corner ? 0.22 + 0.075 - 0.01 : 0.105,
                 y = corner ? 0.22 + 0.075 - 0.01 : 0.22 + 0.075 - 0.01;
    w.boxes.push_back({"post", x, y, 0.5, 0, 0.15, 0.15, 1});
    const Scene scene(w);
    Episode e = goal_at(10, 0, 0);
    EXPECT_EQ(e.update(0, {0, -0.02, 0, 0, 0}, scene), Outcome::kRunning) << corner;  // 1 cm clear
    EXPECT_EQ(e.update(0.1, {0, 0, 0, 0, 0}, scene), Outcome::kCollided) << corner;
  }
}

// Turned by 45 degrees the square's corner reaches 0.31 m along the axes: a wall 0.3 m ahead is
// met.
TEST(Episode, ATurnedFootprintReachesFartherAlongTheAxes) {
  World w;
  w.boxes.push_back({"wall", 0.3 + 0.05, 0, 0.5, 0, 0.1, 2, 1});  // x in [0.3, 0.4]
  const Scene scene(w);
  Episode e = goal_at(10, 0, 0);
  EXPECT_EQ(e.update(0, {0, 0, 0, 0, 0}, scene), Outcome::kRunning);
  EXPECT_EQ(e.update(0.1, {0, 0, M_PI / 4, 0, 0}, scene), Outcome::kCollided);
}

TEST(Episode, StuckWithoutProgress) {
  const Scene scene = box_scene();
  Episode e = goal_at(0, 10, 0);
  double t = 0;
  for (; t < 5.0; t += 0.5) EXPECT_EQ(e.update(t, {0, 0.1 * t, 0, 0, 0}, scene), Outcome::kRunning);
  EXPECT_EQ(e.update(5.5, {0, 0.4, 0, 0, 0}, scene), Outcome::kStuck);  // < 0.5 m in 5.5 s
}

TEST(Episode, TimesOut) {
  const Scene scene = box_scene();
  Episode e = goal_at(0, 1000, 0);
  Outcome o = Outcome::kRunning;
  for (double t = 0; t <= 60 && o == Outcome::kRunning; t += 1) {
    o = e.update(t, {0, t, 0, 0, 0}, scene);
  }
  EXPECT_EQ(o, Outcome::kTimedOut);
}

}  // namespace
}  // namespace gpmppi::sim
