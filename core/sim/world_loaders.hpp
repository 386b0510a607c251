#pragma once
// Worlds from other formats: Gazebo SDF files built from primitives, and tree tables.

#include <cstdint>
#include <string>

#include "sim/world.hpp"

namespace gpmppi::sim {

/// Reads the box, cylinder and sphere collisions of a Gazebo SDF world. Where the file has a
/// <state> block (a world saved from a running Gazebo), its link poses win over the models'
/// authored poses. Throws WorldError naming the file and the model.
World load_sdf(const std::string& path);

/// Reads a tree table (CSV with columns name, trunk_cx_at_0.5m, trunk_cy_at_0.5m,
/// trunk_radius_at_0.5m) as vertical trunk cylinders of the given height standing on the ground.
World load_tree_table(const std::string& path, double trunk_height = 3.0);

/// A procedural forest: trunks with uniformly random centres in the area and radii in
/// [min_radius, max_radius], no two closer than 5 cm. Deterministic for a seed.
struct ForestParams {
  double min_x = -25, min_y = -25, max_x = 25, max_y = 25;  ///< area [m]
  double density = 0.2;                                     ///< trees per m^2, > 0
  double min_radius = 0.1, max_radius = 0.3;                ///< [m]
  double trunk_height = 3.0;                                ///< [m]
  std::uint64_t seed = 1;
};
World generate_forest(const ForestParams& params);

}  // namespace gpmppi::sim
