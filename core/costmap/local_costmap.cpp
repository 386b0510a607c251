#include "costmap/local_costmap.hpp"

#include <cmath>

namespace gpmppi::costmap {

void project(const OctoMapper& mapper, double x, double y, int size,
             const InflationParams& inflation, Inflator& inflator, LocalCostmap& out) {
  const double res = mapper.params().resolution;
  out.resolution = res;
  out.width = out.height = size;
  // Cells on the voxel grid, so that each cell is exactly one column.
  out.origin_x = (std::floor(x / res) - size / 2) * res;
  out.origin_y = (std::floor(y / res) - size / 2) * res;
  out.cells.resize(static_cast<std::size_t>(size) * size);
  for (int j = 0; j < size; ++j) {
    const double cy = out.origin_y + (j + 0.5) * res;
    for (int i = 0; i < size; ++i) {
      const double cx = out.origin_x + (i + 0.5) * res;
      std::uint8_t v = kUnknown;
      switch (mapper.column(cx, cy)) {
        case ColumnState::kOccupied:
          v = kLethal;
          break;
        case ColumnState::kFree:
          v = kFree;
          break;
        case ColumnState::kUnknown:
          break;
      }
      out.cells[static_cast<std::size_t>(j) * size + i] = v;
    }
  }
  inflator.inflate(out.cells.data(), size, size, res, inflation);
}

}  // namespace gpmppi::costmap
