#include "mppi/savitzky_golay.hpp"

#include <gtest/gtest.h>

#include <numeric>

namespace gpmppi::mppi {
namespace {

TEST(SavitzkyGolay, Window5Order2KnownCoefficients) {
  const SavitzkyGolay f(5, 2);
  const double want[5] = {-3 / 35.0, 12 / 35.0, 17 / 35.0, 12 / 35.0, -3 / 35.0};
  for (int j = 0; j < 5; ++j) EXPECT_NEAR(f.coefficients()[j], want[j], 1e-12);
}

TEST(SavitzkyGolay, Window51Order2ClosedForm) {
  // c_j = (3 (3 m^2 + 3 m - 1) - 15 j^2) / ((2m + 3)(2m + 1)(2m - 1)), m = 25.
  const SavitzkyGolay f(51, 2);
  for (int j = -25; j <= 25; ++j) {
    EXPECT_NEAR(f.coefficients()[j + 25], (5847.0 - 15.0 * j * j) / (53.0 * 51 * 49), 1e-12) << j;
  }
  EXPECT_NEAR(std::accumulate(f.coefficients().begin(), f.coefficients().end(), 0.0), 1.0, 1e-12);
}

TEST(SavitzkyGolay, KeepsQuadraticsAndMirrorsTheEdges) {
  const SavitzkyGolay f(5, 2);
  std::vector<float> x(10), out(10);
  for (int i = 0; i < 10; ++i) x[i] = static_cast<float>(0.5 * i * i - i + 2);
  f.apply(x.data(), 10, out.data());
  for (int i = 2; i < 8; ++i) EXPECT_NEAR(out[i], x[i], 1e-5) << i;
  // At the edge the window reads x[2], x[1], x[0], x[1], x[2].
  std::vector<float> ramp{1, 2, 3, 4, 5, 6}, r(6);
  f.apply(ramp.data(), 6, r.data());
  EXPECT_NEAR(r[0], (-3 * 3 + 12 * 2 + 17 * 1 + 12 * 2 - 3 * 3) / 35.0, 1e-6);
  EXPECT_NEAR(r[5], (-3 * 4 + 12 * 5 + 17 * 6 + 12 * 5 - 3 * 4) / 35.0, 1e-6);
}

}  // namespace
}  // namespace gpmppi::mppi
