#include "mppi/savitzky_golay.hpp"

#include <Eigen/Dense>
#include <stdexcept>

namespace gpmppi::mppi {

SavitzkyGolay::SavitzkyGolay(int window, int order) : half_(window / 2) {
  if (window < 3 || window % 2 == 0 || order < 0 || order >= window) {
    throw std::invalid_argument("Savitzky–Golay: window must be odd and >= 3, order < window");
  }
  // The smoothed value is row 0 of the pseudo-inverse of the Vandermonde matrix A(j, p) = j^p.
  Eigen::MatrixXd a(window, order + 1);
  for (int j = -half_; j <= half_; ++j) {
    for (int p = 0; p <= order; ++p) a(j + half_, p) = std::pow(static_cast<double>(j), p);
  }
  const Eigen::MatrixXd pinv = (a.transpose() * a).ldlt().solve(a.transpose());
  coefficients_.resize(static_cast<std::size_t>(window));
  for (int j = 0; j < window; ++j) coefficients_[static_cast<std::size_t>(j)] = pinv(0, j);
}

void SavitzkyGolay::apply(const float* x, int n, float* out) const {
  auto at = [&](int i) {
    // Mirror about the end samples until inside (windows wider than n fold more than once).
    while (i < 0 || i >= n) i = i < 0 ? -i : 2 * (n - 1) - i;
    return static_cast<double>(x[i]);
  };
  for (int i = 0; i < n; ++i) {
    double s = 0;
    for (int j = -half_; j <= half_; ++j)
      s += coefficients_[static_cast<std::size_t>(j + half_)] * at(i + j);
    out[i] = static_cast<float>(s);
  }
}

}  // namespace gpmppi::mppi
