#pragma once
// Top-view PNG pictures of a world and what happened in it (cairo): obstacles, start and goal,
// trajectories coloured by mode, a costmap, subgoals. x to the right, y up, 1 grid line per metre.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/world.hpp"

namespace gpmppi::render {

struct Color {
  double r = 0, g = 0, b = 0, a = 1;
};

namespace colors {
inline constexpr Color kObstacle{0.25, 0.27, 0.30, 1};
inline constexpr Color kStart{0.10, 0.55, 0.20, 1};
inline constexpr Color kGoal{0.80, 0.10, 0.10, 1};
inline constexpr Color kPath{0.10, 0.35, 0.85, 1};         // steering to the goal
inline constexpr Color kSubgoalPath{0.95, 0.50, 0.05, 1};  // steering to a GP subgoal
inline constexpr Color kSubgoal{0.60, 0.10, 0.70, 1};
inline constexpr Color kMover{0.00, 0.60, 0.65, 1};
}  // namespace colors

/// The world-frame area a picture shows [m].
struct View {
  double min_x = -10, min_y = -10, max_x = 10, max_y = 10;
  double pixels_per_meter = 20;
};
/// Height of the caption band draw_title paints across the top of the picture [px].
inline constexpr int kTitleBandPixels = 26;
/// The world's bounds and the points `also` with a margin [m], and room above for the caption
/// band.
View view_of(const sim::World& world, double margin = 1.0, double pixels_per_meter = 20,
             const std::vector<std::array<double, 2>>& also = {});

class MapImage {
 public:
  explicit MapImage(const View& view);
  ~MapImage();
  MapImage(const MapImage&) = delete;
  MapImage& operator=(const MapImage&) = delete;

  void draw_world(const sim::World& world);
  /// The world's movers: each one's path, dashed, and the mover where it is at time t [s].
  void draw_movers(const sim::World& world, double t);
  /// A nav2-valued grid (0 free … 254 lethal, 255 unknown), row-major from its origin corner.
  void draw_costmap(double origin_x, double origin_y, double resolution, int width, int height,
                    const std::uint8_t* cells);
  /// A trajectory; mode[i] (when given) picks the colour of the segment from point i.
  void draw_path(const std::vector<std::array<double, 2>>& xy, const std::vector<int>& mode = {},
                 double width_m = 0.06);
  /// A trajectory in one colour.
  void draw_path_colored(const std::vector<std::array<double, 2>>& xy, const Color& color,
                         double width_m = 0.06);
  /// A pose marker: a disc with a heading tick, and a label.
  void draw_pose(double x, double y, double yaw, const Color& color, const std::string& label);
  void draw_points(const std::vector<std::array<double, 2>>& xy, const Color& color,
                   double radius_m = 0.12);
  void draw_title(const std::string& text);
  /// Coloured entries, top right.
  void draw_legend(const std::vector<std::pair<std::string, Color>>& entries);
  /// Lines of text on a pale box, bottom left.
  void draw_notes(const std::vector<std::string>& lines);
  /// Throws std::runtime_error when the file cannot be written.
  void save_png(const std::string& path) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One picture of several: the PNGs scaled to tile_width pixels wide, columns per row, in order.
/// Throws std::runtime_error when one cannot be read or the result cannot be written.
void contact_sheet(const std::vector<std::string>& pngs, int columns, int tile_width,
                   const std::string& out);

}  // namespace gpmppi::render
