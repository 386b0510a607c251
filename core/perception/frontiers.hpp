#pragma once
// GP frontiers (Section III-B): connected regions of the variance surface above
// V_th = K_m * mean variance, wrapping around in azimuth, and their centroids.

#include <cmath>
#include <string>
#include <vector>

#include "config/field.hpp"

namespace gpmppi::perception {

/// The (azimuth, elevation) test grid, azimuth-major: cell (a, e) at [a * elevations + e].
struct Grid {
  int azimuths = 127, elevations = 11;
  double azimuth_min = -M_PI, azimuth_step = 0.05;      ///< [rad]
  double elevation_min = -0.25, elevation_step = 0.05;  ///< [rad]
  double azimuth(int a) const { return azimuth_min + a * azimuth_step; }
  double elevation(int e) const { return elevation_min + e * elevation_step; }
  int size() const { return azimuths * elevations; }
};

struct Frontier {
  double azimuth = 0, elevation = 0;  ///< centroid, sensor frame [rad]
  double variance = 0;                ///< mean variance of the region
  int cells = 0;
};

struct FrontierParams {
  /// V_th = k_m * mean variance. The paper gives 0.4; on our surfaces that threshold lies below
  /// nearly every cell, so the whole grid is one region (measured in a closed room: 1,148 of
  /// 1,397 cells). At 1.0 the regions are the openings. docs/measurements.md, Perception, has the
  /// figures.
  double k_m = 1.0;
  int min_cells = 25;  ///< smaller regions are noise

  template <class V>
  void visit(V& v) {
    using namespace config;
    v("k_m", k_m, gt(0));
    v("min_cells", min_cells, ge(1, "cells"));
  }

  std::vector<std::string> validate() const;
};

/// Regions of the grid with variance > V_th (4-connected, azimuth wraps); returns V_th.
double find_frontiers(const Grid& grid, const std::vector<double>& variance,
                      const FrontierParams& params, std::vector<Frontier>& out);

}  // namespace gpmppi::perception
