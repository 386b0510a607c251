#pragma once
// Savitzky–Golay smoothing (least-squares polynomial fit over a sliding window), with the
// window mirrored at the edges (x[-i] = x[i], x[n-1+i] = x[n-1-i]), as scipy's mode="mirror".

#include <vector>

namespace gpmppi::mppi {

class SavitzkyGolay {
 public:
  /// window odd and >= 3, order < window.
  SavitzkyGolay(int window, int order);
  const std::vector<double>& coefficients() const { return coefficients_; }
  /// Smooths x[0..n) into out[0..n); x and out must not overlap. n >= 2.
  void apply(const float* x, int n, float* out) const;

 private:
  int half_ = 0;
  std::vector<double> coefficients_;
};

}  // namespace gpmppi::mppi
