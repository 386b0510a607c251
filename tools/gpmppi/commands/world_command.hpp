#pragma once
// `gpmppi world info|convert|forest|maze|field|dynamic` and `gpmppi render`.

#include <array>
#include <optional>
#include <string>

#include "sim/dynamic_generator.hpp"
#include "sim/field_generator.hpp"
#include "sim/world_generators.hpp"

namespace gpmppi::tools {

int world_info(const std::string& path);
int world_convert(const std::string& in, const std::string& out);
int world_forest(const sim::ForestParams& params, const std::string& out);
/// Writes the maze and prints its start and goal.
int world_maze(const sim::MazeParams& params, const std::string& out);
/// Writes the field and prints its start, goal and shortest way.
int world_field(const sim::FieldParams& params, const std::string& out);
/// Writes the world with movers and prints its base, start and goal.
int world_dynamic(const sim::DynamicParams& params, const std::string& out);

struct RenderOptions {
  std::string world;
  std::string output = "world.png";
  std::string trajectory;  ///< CSV with columns x, y (and optionally mode, t and yaw)
  std::optional<std::array<double, 3>> start, goal;
  /// Draw the costmap built from one simulated VLP-16 scan taken at this pose.
  std::optional<std::array<double, 3>> costmap_at;
  double pixels_per_meter = 20;
  std::string title;
  /// The movers where they are at this time [s], and the robot then (the trajectory's t column).
  double time = 0;
};
int render(const RenderOptions& options);

}  // namespace gpmppi::tools
