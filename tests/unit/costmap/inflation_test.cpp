#include "costmap/inflation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace gpmppi::costmap {
namespace {

const InflationParams kNav2{0.22, 0.55, 3.0};

TEST(Inflation, Nav2FormulaAtHandComputedDistances) {
  EXPECT_EQ(inflation_cost(0.0, kNav2), 254);
  EXPECT_EQ(inflation_cost(0.10, kNav2), 253);
  EXPECT_EQ(inflation_cost(0.22, kNav2), 253);
  EXPECT_EQ(inflation_cost(0.30, kNav2), 198);  // 252 exp(-3 * 0.08) = 198.2
  EXPECT_EQ(inflation_cost(0.40, kNav2), 146);  // 252 exp(-3 * 0.18) = 146.9
  EXPECT_EQ(inflation_cost(0.55, kNav2), 93);   // 252 exp(-3 * 0.33) = 93.6
  EXPECT_EQ(inflation_cost(0.56, kNav2), 0);
}

TEST(Inflation, GridFromOneLethalCellMatchesTheFormula) {
  const int w = 41, h = 41;
  const double res = 0.05;
  std::vector<std::uint8_t> cells(w * h, kFree);
  cells[20 * w + 20] = kLethal;
  cells[0] = kUnknown;
  Inflator inflator;
  inflator.inflate(cells.data(), w, h, res, kNav2);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      if (i == 0 && j == 0) continue;
      const double d = std::hypot(i - 20, j - 20) * res;
      EXPECT_EQ(cells[j * w + i], inflation_cost(d, kNav2)) << i << " " << j;
    }
  }
  EXPECT_EQ(cells[0], kUnknown);  // unknown stays unknown
}

TEST(Inflation, NearestOfSeveralLethalCells) {
  const int w = 30, h = 10;
  std::vector<std::uint8_t> cells(w * h, kFree);
  cells[5 * w + 3] = kLethal;
  cells[5 * w + 20] = kLethal;
  Inflator inflator;
  inflator.inflate(cells.data(), w, h, 0.05, kNav2);
  EXPECT_EQ(cells[5 * w + 9], inflation_cost(6 * 0.05, kNav2));   // 6 cells from the first
  EXPECT_EQ(cells[5 * w + 17], inflation_cost(3 * 0.05, kNav2));  // 3 cells from the second
}

}  // namespace
}  // namespace gpmppi::costmap
