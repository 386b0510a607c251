#include "mppi/way.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>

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

constexpr int kDi[8] = {1, -1, 0, 0, 1, 1, -1, -1}, kDj[8] = {0, 0, 1, -1, 1, -1, 1, -1};

// Dijkstra with a binary heap, the way the wavefront was first computed: its distances, exactly.
std::vector<double> reference_distances(const CrashMap& map, int target_cell, double weight) {
  const int w = map.width, h = map.height;
  std::vector<double> dist(map.cells.size(), std::numeric_limits<double>::infinity());
  std::vector<std::pair<double, int>> heap{{0.0, target_cell}};
  dist[static_cast<std::size_t>(target_cell)] = 0;
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), std::greater<>());
    const auto [d, k] = heap.back();
    heap.pop_back();
    if (d > dist[k]) continue;
    for (int n = 0; n < 8; ++n) {
      const int a = k % w + kDi[n], b = k / w + kDj[n];
      if (a < 0 || b < 0 || a >= w || b >= h) continue;
      const int q = b * w + a;
      if (map.cells[q] >= CrashMap::kInscribed) continue;
      const double step =
          (n < 4 ? 1.0 : std::sqrt(2.0)) * map.resolution *
          (1 + weight * map.cells[static_cast<std::size_t>(q)] / CrashMap::kInscribed);
      if (d + step < dist[q]) {
        dist[q] = d + step;
        heap.push_back({d + step, q});
        std::push_heap(heap.begin(), heap.end(), std::greater<>());
      }
    }
  }
  return dist;
}

// Each cell of the way is a neighbour of the one before with the least distance to the target:
// the way down the reference's distances is the finder's, cell for cell.
TEST(Way, TheWavefrontsDistancesAreDijkstrasExactly) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    CrashMap map;
    map.width = map.height = 60;
    map.resolution = 0.05;
    map.cells.assign(3600, 0.f);
    std::uniform_real_distribution<float> cost(0, 300);
    for (float& c : map.cells) c = cost(rng) > 220 ? 254.f : cost(rng) * 0.8f;
    const int target = 30 * 60 + 45, start = 30 * 60 + 5;
    map.cells[target] = map.cells[start] = 0;
    const std::vector<double> dist = reference_distances(map, target, 2.0);
    WayFinder finder(2.0);
    const auto centre = [&](int k) {
      return std::array<double, 2>{(k % 60 + 0.5) * 0.05, (k / 60 + 0.5) * 0.05};
    };
    const Way way = finder.find(map, 0, centre(start)[0], centre(start)[1],
                                {centre(target)[0], centre(target)[1], 0});
    if (!std::isfinite(dist[start])) continue;  // walled off
    std::vector<std::array<double, 2>> expected{centre(start)};
    for (int k = start; dist[k] > 0;) {
      int next = -1;
      for (int n = 0; n < 8; ++n) {
        const int a = k % 60 + kDi[n], b = k / 60 + kDj[n];
        if (a < 0 || b < 0 || a >= 60 || b >= 60) continue;
        if (dist[b * 60 + a] < (next < 0 ? dist[k] : dist[next])) next = b * 60 + a;
      }
      expected.push_back(centre(next));
      k = next;
    }
    EXPECT_EQ(way, expected) << "map " << trial;
  }
}

}  // namespace
}  // namespace gpmppi::mppi
