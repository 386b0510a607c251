#include "sim/episode.hpp"

#include <gtest/gtest.h>

namespace gpmppi::sim {
namespace {

Scene box_scene() {
  World w;
  w.boxes.push_back({"box", 5, 0, 0.5, 0, 1, 1, 1});  // x in [4.5, 5.5]
  return Scene(w);
}

EpisodeParams goal_at(double x, double y, double yaw) {
  EpisodeParams p;
  p.goal_x = x;
  p.goal_y = y;
  p.goal_yaw = yaw;
  p.stuck_time = 5;
  p.time_limit = 60;
  return p;
}

TEST(Episode, ReachedWithinDistanceAndHeading) {
  const Scene scene = box_scene();
  Episode e(goal_at(0, 3, 1.0));
  EXPECT_EQ(e.update(1, {0, 2.8, 1.2, 0, 0}, scene), Outcome::kRunning);  // 0.2 rad off
  EXPECT_EQ(e.update(2, {0.1, 2.85, 1.1, 0, 0}, scene), Outcome::kReached);
  EXPECT_EQ(e.update(3, {9, 9, 0, 0, 0}, scene), Outcome::kReached);  // final
}

TEST(Episode, CollidesWhenAFootprintPointTouches) {
  const Scene scene = box_scene();
  Episode e(goal_at(10, 0, 0));
  EXPECT_EQ(e.update(0, {4.2, 0, 0, 0, 0}, scene), Outcome::kRunning);     // front point at 4.42
  EXPECT_EQ(e.update(0.1, {4.3, 0, 0, 0, 0}, scene), Outcome::kCollided);  // at 4.52
}

TEST(Episode, StuckWithoutProgress) {
  const Scene scene = box_scene();
  Episode e(goal_at(0, 10, 0));
  double t = 0;
  for (; t < 5.0; t += 0.5) EXPECT_EQ(e.update(t, {0, 0.1 * t, 0, 0, 0}, scene), Outcome::kRunning);
  EXPECT_EQ(e.update(5.5, {0, 0.4, 0, 0, 0}, scene), Outcome::kStuck);  // < 0.5 m in 5.5 s
}

TEST(Episode, TimesOut) {
  const Scene scene = box_scene();
  EpisodeParams p = goal_at(0, 1000, 0);
  Episode e(p);
  Outcome o = Outcome::kRunning;
  for (double t = 0; t <= 60 && o == Outcome::kRunning; t += 1) {
    o = e.update(t, {0, t, 0, 0, 0}, scene);
  }
  EXPECT_EQ(o, Outcome::kTimedOut);
}

}  // namespace
}  // namespace gpmppi::sim
