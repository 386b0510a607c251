#pragma once
// A spinning multi-beam LiDAR (VLP-16 by default, docs/design.md, Robot and sensor).

#include <cstdint>
#include <string>
#include <vector>

#include "config/field.hpp"
#include "sim/scene.hpp"

namespace gpmppi::sim {

struct LidarParams {
  int beams = 16;                  ///< rows, evenly spaced from min to max elevation
  double min_elevation_deg = -15;  ///< [deg]
  double max_elevation_deg = 15;   ///< [deg]
  int columns = 1800;              ///< azimuth steps over 360 deg
  double min_range = 0.3;          ///< [m]
  double max_range = 100;          ///< [m]
  double mount_height = 0.385;     ///< sensor height above the ground [m]
  double noise_std = 0.008;        ///< Gaussian range noise [m], >= 0

  template <class V>
  void visit(V& v) {
    using namespace config;
    v("beams", beams, in(1, 128));
    v("min_elevation_deg", min_elevation_deg, ge(-89, "deg"));
    v("max_elevation_deg", max_elevation_deg, rule(kMaxElevationRule, "deg"));
    v("columns", columns, in(1, 8192).because("beams * columns <= 65536"));
    v("min_range", min_range, ge(0, "m"));
    v("max_range", max_range, rule("> min_range", "m"));
    v("mount_height", mount_height, gt(0, "m"));
    v("noise_std", noise_std, ge(0, "m"));
  }
  static constexpr const char* kMaxElevationRule = "in [min_elevation_deg, 89]";

  std::vector<std::string> validate() const;
};

struct LidarPoint {
  float x, y, z, intensity;  ///< sensor frame [m]; intensity 1 for every return
};

class Lidar {
 public:
  Lidar(const LidarParams& params, std::uint64_t seed);

  /// Scans from a robot at (x, y, yaw) on the ground. Writes the returns in the sensor frame (x
  /// forward, z up), column by column from azimuth -pi, beams bottom to top; a ray with no return
  /// within range gives no point. scan_index selects the noise, so equal inputs give equal clouds.
  void scan(const Scene& scene, double x, double y, double yaw, std::uint64_t scan_index,
            std::vector<LidarPoint>& out);

  const LidarParams& params() const { return params_; }

 private:
  LidarParams params_;
  std::uint64_t seed_;
  std::vector<double> elevations_, slopes_, cosines_, max_s_, s_;
  std::vector<double> col_cos_, col_sin_;
  Scene::Scratch scratch_;
};

}  // namespace gpmppi::sim
