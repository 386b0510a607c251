#pragma once
// What the benchmarks report of a sample of timings.

#include <algorithm>
#include <cmath>
#include <vector>

namespace gpmppi::tools {

/// The p-quantile of v by the index floor(p n) (NaN for an empty v).
inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(v.size() - 1, std::floor(p * v.size())))];
}

}  // namespace gpmppi::tools
