#pragma once
// The cost map the costmap would make of a world seen whole: lethal within 2.5 cm of a box, the
// inscribed band to 0.26 m, nav2's decay to 0.6 m (core/costmap/inflation.hpp's defaults).

#include <algorithm>
#include <cmath>

#include "mppi/optimizer.hpp"
#include "sim/world.hpp"

namespace gpmppi::testing {

inline mppi::CrashMap cost_map_of(const sim::World& world, double origin_x, double origin_y,
                                  int width, int height) {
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
          d <= 0.025
              ? 254.f
              : (d <= 0.26
                     ? 253.f
                     : (d <= 0.6 ? static_cast<float>(252 * std::exp(-3 * (d - 0.26))) : 0.f));
    }
  }
  return m;
}

}  // namespace gpmppi::testing
