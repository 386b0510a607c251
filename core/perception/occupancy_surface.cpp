#include "perception/occupancy_surface.hpp"

#include <cmath>

#include "config/violations.hpp"

namespace gpmppi::perception {

std::vector<std::string> SurfaceParams::validate() const {
  config::Violations check("surface");
  config::check_ranges(*this, check);
  check.require(max_elevation > min_elevation, "max_elevation", max_elevation, "> min_elevation");
  check.require(min_range >= 0 && min_range < r_oc, "min_range", min_range, "in [0, r_oc)");
  return check.take();
}

int occupancy_surface(const std::vector<SensorPoint>& points, const SurfaceParams& p,
                      Eigen::MatrixXd& X, Eigen::VectorXd& y) {
  X.resize(static_cast<Eigen::Index>(points.size()), 2);
  y.resize(static_cast<Eigen::Index>(points.size()));
  const double column_width = 2 * M_PI / p.columns;
  int n = 0;
  for (const SensorPoint& q : points) {
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) continue;
    const double h = std::hypot(q.x, q.y);
    const double r = std::hypot(h, double(q.z));
    if (r > p.r_oc || r < p.min_range) continue;
    const double azimuth = std::atan2(q.y, q.x);
    const double elevation = std::atan2(q.z, h);
    if (elevation < p.min_elevation || elevation > p.max_elevation) continue;
    const long column = std::lround((azimuth + M_PI) / column_width);
    if (column % p.azimuth_step != 0) continue;
    X(n, 0) = azimuth;
    X(n, 1) = elevation;
    y[n] = p.r_oc - r;
    ++n;
  }
  int copies = 0;
  for (int i = 0; i < n; ++i) copies += std::abs(X(i, 0)) > M_PI - p.seam;
  X.conservativeResize(n + copies, 2);
  y.conservativeResize(n + copies);
  int k = n;
  for (int i = 0; i < n; ++i) {
    if (std::abs(X(i, 0)) > M_PI - p.seam) {
      X(k, 0) = X(i, 0) > 0 ? X(i, 0) - 2 * M_PI : X(i, 0) + 2 * M_PI;
      X(k, 1) = X(i, 1);
      y[k] = y[i];
      ++k;
    }
  }
  return n;
}

}  // namespace gpmppi::perception
