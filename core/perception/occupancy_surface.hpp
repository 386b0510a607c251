#pragma once
// The occupancy surface of Section III-A: LiDAR returns within r_oc, as inputs (azimuth,
// elevation) in the sensor frame and targets r_oc - r. Directions with nothing within r_oc give no
// training point, so the GP's variance is high there: that is where free space is.

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "config/field.hpp"

namespace gpmppi::perception {

struct SurfaceParams {
  double r_oc = 5.0;             ///< occupancy radius [m]
  int columns = 1800;            ///< LiDAR columns over 360 deg
  int azimuth_step = 3;          ///< keep every k-th column
  double min_elevation = -0.27;  ///< training band [rad]: the authors' code, the full +-15 deg;
  double max_elevation = 0.27;   ///< the paper uses 0..15 deg
  double min_range = 0.3;        ///< [m]
  /// Points within this of azimuth +-pi are repeated 2 pi away, so that the surface is continuous
  /// across the seam behind the robot (the RQ kernel itself is not periodic) [rad].
  double seam = 0.3;

  template <class V>
  void visit(V& v) {
    using namespace config;
    v("r_oc", r_oc, gt(0, "m"));
    v("lidar_columns", columns, ge(1));
    v("azimuth_step", azimuth_step, ge(1, "columns"));
    v("min_elevation", min_elevation, unit("rad"));
    v("max_elevation", max_elevation, rule("> min_elevation", "rad"));
    v("min_range", min_range, rule("in [0, r_oc)", "m"));
    v("seam", seam, in_below(0, M_PI, "rad"));
  }

  std::vector<std::string> validate() const;
};

struct SensorPoint {
  float x, y, z;  ///< sensor frame [m]
};

/// Fills X (n x 2: azimuth, elevation) and y (r_oc - r), the seam copies last. Returns n, the
/// points before the copies.
int occupancy_surface(const std::vector<SensorPoint>& points, const SurfaceParams& params,
                      Eigen::MatrixXd& X, Eigen::VectorXd& y);

}  // namespace gpmppi::perception
