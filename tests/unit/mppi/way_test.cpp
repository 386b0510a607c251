#include "mppi/way.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cost_map.hpp"

namespace gpmppi::mppi {
namespace {

using testing::wall_with_an_end;

float cost_at(const CrashMap& m, const std::array<double, 2>& p) {
  const int i = static_cast<int>(std::floor((p[0] - m.origin_x) / m.resolution));
  const int j = static_cast<int>(std::floor((p[1] - m.origin_y) / m.resolution));
  return m.cells[j * m.width + i];
}

TEST(Way, GoesRoundTheWallAndKeepsOutOfItsBand) {
  const CrashMap map = wall_with_an_end();
  WayFinder finder(2.0);
  const Way way = finder.find(map, 0, 0, 0, {3, 0, 0});
  ASSERT_GT(way.size(), 2u);
  double top = -10;
  for (const auto& p : way) {
    EXPECT_LT(cost_at(map, p), 253.f);
    top = std::max(top, p[1]);
  }
  EXPECT_GT(top, 3.2);  // round the wall's end
  EXPECT_NEAR(way.back()[0], 3, 0.05);
  EXPECT_NEAR(way.back()[1], 0, 0.05);
}

TEST(Way, ATargetBeyondTheMapIsReachedThroughItsEdgeAndAClosedMapHasNone) {
  CrashMap map = wall_with_an_end();
  WayFinder finder(2.0);
  const Way way = finder.find(map, 0, 0, 0, {20, 0, 0});
  ASSERT_GT(way.size(), 2u);
  EXPECT_GT(way.back()[0], 4.9);  // on the far edge
  for (auto& c : map.cells) c = 254;
  EXPECT_TRUE(finder.find(map, 1, 0, 0, {3, 0, 0}).empty());  // a new map is read again
}

// Following the way round the wall's end from the origin, facing away from it: the controls turn
// in place first, stay within the limits, and take the robot to the way's end, where it stops.
TEST(Way, TheControlsFollowTheWayAndStopAtItsEnd) {
  const CrashMap map = wall_with_an_end();
  WayFinder finder(2.0);
  const Way way = finder.find(map, 0, 0, 0, {3, 0, 0});
  MppiParams p;
  p.horizon = 600;  // 20 s
  std::vector<float> v(p.horizon), w(p.horizon);
  follow_way(way, 0, 0, M_PI, 0.75, 0.3, p, v.data(), w.data());
  EXPECT_EQ(v[0], 0.f);  // the way starts behind: turn first
  EXPECT_GT(std::abs(w[0]), 1.0f);
  double x = 0, y = 0, yaw = M_PI, farthest = 0;
  for (int k = 0; k < p.horizon; ++k) {
    EXPECT_LE(v[k], 0.75f);
    EXPECT_LE(std::abs(w[k]), p.max_angular);
    x += v[k] * std::cos(yaw) * p.dt;
    y += v[k] * std::sin(yaw) * p.dt;
    yaw += w[k] * p.dt;
    double nearest = 1e9;
    for (const auto& q : way) nearest = std::min(nearest, std::hypot(q[0] - x, q[1] - y));
    farthest = std::max(farthest, nearest);
  }
  EXPECT_LT(farthest, 0.2);  // never far off the way
  EXPECT_NEAR(x, 3, 0.15);
  EXPECT_NEAR(y, 0, 0.15);
  EXPECT_LT(std::abs(v.back()), 0.01f);
}

}  // namespace
}  // namespace gpmppi::mppi
