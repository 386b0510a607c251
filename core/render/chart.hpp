#pragma once
// Line charts as PNG (cairo): series against time, horizontal reference lines, shaded spans. For
// the velocity profiles of the paper's Figs. 4-5 (v and mu_u against u_th, RM spans shaded).

#include <array>
#include <string>
#include <vector>

#include "render/map_image.hpp"

namespace gpmppi::render {

struct Series {
  std::string label;
  Color color;
  std::vector<std::array<double, 2>> xy;
};

struct Chart {
  std::string title, x_label, y_label;
  double min_x = 0, max_x = 1, min_y = 0, max_y = 1;
  std::vector<Series> series;
  std::vector<std::pair<double, Series>> hlines;  ///< y and its style (xy unused)
  std::vector<std::array<double, 2>> shaded;      ///< x spans
  Color shade{0.95, 0.50, 0.05, 0.18};
  std::string shade_label;

  /// Throws std::runtime_error when the file cannot be written.
  void save_png(const std::string& path, int width = 900, int height = 320) const;
};

}  // namespace gpmppi::render
