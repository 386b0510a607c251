#pragma once
// The robot-centred rolling window: OctoMap columns projected to nav2 costs, then inflated.

#include <cstdint>
#include <vector>

#include "costmap/inflation.hpp"
#include "costmap/octo_mapper.hpp"

namespace gpmppi::costmap {

struct LocalCostmap {
  double origin_x = 0, origin_y = 0;  ///< world position of the corner of cell (0, 0) [m]
  double resolution = 0.05;
  int width = 0, height = 0;
  std::vector<std::uint8_t> cells;  ///< [j * width + i], nav2 values
};

/// Fills out with the size x size window centred (to the voxel grid) on (x, y): lethal where a
/// band voxel is occupied, free where the band was seen free, unknown elsewhere; then inflates.
void project(const OctoMapper& mapper, double x, double y, int size,
             const InflationParams& inflation, Inflator& inflator, LocalCostmap& out);

}  // namespace gpmppi::costmap
