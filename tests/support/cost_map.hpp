#pragma once
// Cost maps for the planner's tests: the one the costmap would make of a world seen whole, and a
// wall with an end.

#include <algorithm>
#include <cmath>

#include "costmap/inflation.hpp"
#include "mppi/optimizer.hpp"
#include "sim/world.hpp"

namespace gpmppi::testing {

/// Lethal within 2.5 cm of a box, then the costmap's inflation with its default params.
inline mppi::CrashMap cost_map_of(const sim::World& world, double origin_x, double origin_y,
                                  int width, int height) {
  const costmap::InflationParams inflation;
  mppi::CrashMap m;
  m.width = width;
  m.height = height;
  m.origin_x = origin_x;
  m.origin_y = origin_y;
  m.resolution = 0.05;
  m.cells.assign(static_cast<std::size_t>(width) * height, 0.f);
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      const double x = origin_x + (i + 0.5) * 0.05, y = origin_y + (j + 0.5) * 0.05;
      double d = 1e9;
      for (const auto& b : world.boxes) {
        d = std::min(d, std::hypot(std::max(std::abs(x - b.x) - b.sx / 2, 0.0),
                                   std::max(std::abs(y - b.y) - b.sy / 2, 0.0)));
      }
      m.cells[static_cast<std::size_t>(j) * width + i] =
          d <= 0.025 ? 254.f : static_cast<float>(costmap::inflation_cost(d, inflation));
    }
  }
  return m;
}

/// 10 m x 10 m at 5 cm about the origin; a wall across x = 1 from y = -5 to 3, with its inscribed
/// band: the way to a target behind it goes round its end at y = 3.
inline mppi::CrashMap wall_with_an_end() {
  mppi::CrashMap m;
  m.width = m.height = 200;
  m.origin_x = m.origin_y = -5;
  m.resolution = 0.05;
  m.cells.assign(200 * 200, 0.f);
  for (int j = 0; j < 200; ++j) {
    for (int i = 0; i < 200; ++i) {
      const double x = -5 + (i + 0.5) * 0.05, y = -5 + (j + 0.5) * 0.05;
      const double d = std::hypot(std::max(std::abs(x - 1) - 0.05, 0.0), std::max(y - 3, 0.0));
      m.cells[j * 200 + i] = d == 0 ? 254.f : (d <= 0.22 ? 253.f : 0.f);
    }
  }
  return m;
}

}  // namespace gpmppi::testing
