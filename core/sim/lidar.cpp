#include "sim/lidar.hpp"

#include <cmath>

#include "config/violations.hpp"
#include "sim/random.hpp"

namespace gpmppi::sim {

std::vector<std::string> LidarParams::validate() const {
  config::Violations check("lidar");
  config::check_ranges(*this, check);
  check.require(std::isfinite(max_elevation_deg) && max_elevation_deg <= 89 &&
                    max_elevation_deg >= min_elevation_deg,
                "max_elevation_deg", max_elevation_deg, kMaxElevationRule);
  check.require(beams * columns <= 65536, "columns", columns, "such that beams * columns <= 65536");
  check.require(std::isfinite(max_range) && max_range > min_range, "max_range", max_range,
                "> min_range");
  return check.take();
}

Lidar::Lidar(const LidarParams& params, std::uint64_t seed) : params_(params), seed_(seed) {
  const int n = params_.beams;
  for (int b = 0; b < n; ++b) {
    const double deg =
        n == 1 ? params_.min_elevation_deg
               : params_.min_elevation_deg +
                     (params_.max_elevation_deg - params_.min_elevation_deg) * b / (n - 1);
    const double e = deg * M_PI / 180.0;
    elevations_.push_back(e);
    slopes_.push_back(std::tan(e));
    cosines_.push_back(std::cos(e));
    max_s_.push_back(params_.max_range * std::cos(e));
  }
  s_.resize(static_cast<std::size_t>(n));
  for (int c = 0; c < params_.columns; ++c) {
    const double a = -M_PI + 2 * M_PI * c / params_.columns;
    col_cos_.push_back(std::cos(a));
    col_sin_.push_back(std::sin(a));
  }
}

void Lidar::scan(const Scene& scene, double x, double y, double yaw, std::uint64_t scan_index,
                 std::vector<LidarPoint>& out) {
  out.clear();
  const Vec3 origin{x, y, params_.mount_height};
  const int beams = params_.beams;
  for (int c = 0; c < params_.columns; ++c) {
    const double azimuth = -M_PI + 2 * M_PI * c / params_.columns;
    scene.cast_column(origin, yaw + azimuth, slopes_.data(), max_s_.data(), beams, s_.data(),
                      scratch_);
    for (int b = 0; b < beams; ++b) {
      if (std::isinf(s_[b])) continue;
      const auto ray = static_cast<std::uint64_t>(c) * beams + b;
      double r = s_[b] / cosines_[b];
      if (params_.noise_std > 0) r += params_.noise_std * normal(seed_, scan_index, ray);
      if (r < params_.min_range || r > params_.max_range) continue;
      const double h = r * cosines_[b];
      out.push_back({static_cast<float>(h * col_cos_[c]), static_cast<float>(h * col_sin_[c]),
                     static_cast<float>(r * std::sin(elevations_[b])), 1.0f});
    }
  }
}

}  // namespace gpmppi::sim
