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

}  // namespace gpmppi::sim
