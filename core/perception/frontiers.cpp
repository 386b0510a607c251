#include "perception/frontiers.hpp"

#include <cmath>
#include <numeric>

#include "config/violations.hpp"

namespace gpmppi::perception {

std::vector<std::string> FrontierParams::validate() const {
  return config::range_violations(*this, "frontiers");
}

double find_frontiers(const Grid& g, const std::vector<double>& variance, const FrontierParams& p,
                      std::vector<Frontier>& out) {
  out.clear();
  const int n = g.size();
  const double mean = std::accumulate(variance.begin(), variance.begin() + n, 0.0) / n;
  const double threshold = p.k_m * mean;
  std::vector<int> label(static_cast<std::size_t>(n), -1);
  std::vector<std::pair<int, int>> stack;  // (unwrapped azimuth index, elevation)
  const bool full_circle = std::abs(g.azimuths * g.azimuth_step - 2 * M_PI) < g.azimuth_step;
  for (int a0 = 0; a0 < g.azimuths; ++a0) {
    for (int e0 = 0; e0 < g.elevations; ++e0) {
      const int i0 = a0 * g.elevations + e0;
      if (label[i0] >= 0 || variance[i0] <= threshold) continue;
      const int id = static_cast<int>(out.size());
      label[i0] = id;
      stack.assign(1, {a0, e0});
      double sum_a = 0, sum_e = 0, sum_v = 0;
      int cells = 0;
      while (!stack.empty()) {
        const auto [a, e] = stack.back();
        stack.pop_back();
        const int wrapped = ((a % g.azimuths) + g.azimuths) % g.azimuths;
        // Unwrapped azimuth index: a region across -pi/pi gets one continuous centroid.
        sum_a += a;
        sum_e += e;
        sum_v += variance[wrapped * g.elevations + e];
        ++cells;
        const std::pair<int, int> next[4] = {{a + 1, e}, {a - 1, e}, {a, e + 1}, {a, e - 1}};
        for (const auto& [na, ne] : next) {
          if (ne < 0 || ne >= g.elevations) continue;
          if (!full_circle && (na < 0 || na >= g.azimuths)) continue;
          const int w = ((na % g.azimuths) + g.azimuths) % g.azimuths;
          const int j = w * g.elevations + ne;
          if (label[j] >= 0 || variance[j] <= threshold) continue;
          label[j] = id;
          stack.push_back({na, ne});
        }
      }
      Frontier f;
      f.cells = cells;
      f.variance = sum_v / cells;
      f.azimuth = std::remainder(g.azimuth(0) + (sum_a / cells) * g.azimuth_step, 2 * M_PI);
      f.elevation = g.elevation(0) + (sum_e / cells) * g.elevation_step;
      out.push_back(f);
    }
  }
  // Drop the small regions (labels stay as they are: they are not used after this).
  std::vector<Frontier> kept;
  for (const Frontier& f : out) {
    if (f.cells >= p.min_cells) kept.push_back(f);
  }
  out.swap(kept);
  return threshold;
}

}  // namespace gpmppi::perception
