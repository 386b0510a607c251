#pragma once
// A spinning multi-beam LiDAR (VLP-16 by default, docs/design.md, Robot and sensor).

#include <cstdint>
#include <string>
#include <vector>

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
  double rate_hz = 10;             ///< scans per second [Hz] (the simulator's: not a key)

  template <class V>
  void visit(V& v) {
    v("beams", beams);
    v("min_elevation_deg", min_elevation_deg);
    v("max_elevation_deg", max_elevation_deg);
    v("columns", columns);
    v("min_range", min_range);
    v("max_range", max_range);
    v("mount_height", mount_height);
    v("noise_std", noise_std);
  }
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
