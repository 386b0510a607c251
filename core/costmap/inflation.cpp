#include "costmap/inflation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "config/violations.hpp"

namespace gpmppi::costmap {

std::vector<std::string> InflationParams::validate() const {
  config::Violations check("costmap");
  config::check_ranges(*this, check);
  check.require(inflation_radius >= inscribed_radius, "inflation_radius", inflation_radius,
                ">= inscribed_radius");
  return check.take();
}

std::uint8_t inflation_cost(double distance, const InflationParams& p) {
  if (distance <= 0) return kLethal;
  if (distance <= p.inscribed_radius) return kInscribed;
  if (distance > p.inflation_radius) return kFree;
  const double factor = std::exp(-p.cost_scaling_factor * (distance - p.inscribed_radius));
  return static_cast<std::uint8_t>((kInscribed - 1) * factor);
}

namespace {

// Far enough for "no lethal cell", small enough that kFar + q^2 stays exact in a double.
constexpr double kFar = 1e12;

// Felzenszwalb & Huttenlocher's 1D squared distance transform of f into d (n values).
void transform_1d(const double* f, int n, double* d, int* v, double* z) {
  auto meet = [&](int q, int p) {
    return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p));
  };
  int k = 0;
  v[0] = 0;
  z[0] = -1e300;
  z[1] = 1e300;
  for (int q = 1; q < n; ++q) {
    double s = meet(q, v[k]);
    while (s <= z[k]) {
      --k;
      s = meet(q, v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = 1e300;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = dq * dq + f[v[k]];
  }
}

}  // namespace

void Inflator::inflate(std::uint8_t* cells, int w, int h, double res, const InflationParams& p) {
  const std::size_t n = static_cast<std::size_t>(w) * h;
  dist_.resize(n);
  const int m = std::max(w, h);
  f_.resize(static_cast<std::size_t>(m));
  d_.resize(static_cast<std::size_t>(m));
  z_.resize(static_cast<std::size_t>(m) + 1);
  v_.resize(static_cast<std::size_t>(m));
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) {
    const bool lethal = cells[i] == kLethal;
    dist_[i] = lethal ? 0.0 : kFar;
    any |= lethal;
  }
  if (!any) return;
  for (int y = 0; y < h; ++y) {  // rows
    double* row = dist_.data() + static_cast<std::size_t>(y) * w;
    transform_1d(row, w, d_.data(), v_.data(), z_.data());
    std::copy(d_.begin(), d_.begin() + w, row);
  }
  for (int x = 0; x < w; ++x) {  // columns
    for (int y = 0; y < h; ++y) f_[y] = dist_[static_cast<std::size_t>(y) * w + x];
    transform_1d(f_.data(), h, d_.data(), v_.data(), z_.data());
    for (int y = 0; y < h; ++y) dist_[static_cast<std::size_t>(y) * w + x] = d_[y];
  }
  // Costs by squared distance in cells, from a table up to the inflation radius.
  const int reach = static_cast<int>(std::ceil(p.inflation_radius / res));
  const int max_sq = reach * reach;
  table_.resize(static_cast<std::size_t>(max_sq) + 1);
  for (int sq = 0; sq <= max_sq; ++sq) table_[sq] = inflation_cost(std::sqrt(double(sq)) * res, p);
  for (std::size_t i = 0; i < n; ++i) {
    if (cells[i] == kUnknown || cells[i] == kLethal) continue;
    const double sq = dist_[i];
    if (sq > max_sq) continue;
    cells[i] = std::max(cells[i], table_[static_cast<std::size_t>(sq + 0.5)]);
  }
}

}  // namespace gpmppi::costmap
