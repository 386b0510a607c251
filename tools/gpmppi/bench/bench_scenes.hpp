#pragma once
// Scenes shared by `gpmppi bench` and the Google Benchmarks in tests/benchmark, so that both
// measure the same thing.

#include <cmath>
#include <vector>

#include "costmap/octo_mapper.hpp"
#include "mppi/optimizer.hpp"
#include "sim/lidar.hpp"

namespace gpmppi::tools {

/// A 200 x 200 costmap at 0.05 m around the origin with a wall and a post in it.
inline mppi::CrashMap bench_crash_map() {
  mppi::CrashMap map;
  map.width = map.height = 200;
  map.resolution = 0.05;
  map.origin_x = map.origin_y = -5;
  map.cells.assign(200 * 200, 0.f);
  for (int j = 0; j < 200; ++j) {
    for (int i = 0; i < 200; ++i) {
      const bool wall = i > 120 && i < 126 && j > 40 && j < 160;
      const bool post = (i - 60) * (i - 60) + (j - 150) * (j - 150) < 64;
      map.cells[static_cast<std::size_t>(j) * 200 + i] = wall || post ? 254.f : 0.f;
    }
  }
  return map;
}

/// A scan taken by a sensor mount_height up at (x, y, yaw), in the world frame.
inline void scan_to_world(const std::vector<sim::LidarPoint>& cloud, double x, double y, double yaw,
                          double mount_height, std::vector<costmap::Point3>& out) {
  out.clear();
  const double c = std::cos(yaw), s = std::sin(yaw);
  for (const auto& p : cloud) {
    out.push_back({x + c * p.x - s * p.y, y + s * p.x + c * p.y, mount_height + p.z});
  }
}

}  // namespace gpmppi::tools
