#pragma once
// World files: the project's own YAML format, Gazebo SDF (.world, .sdf) and tree tables (.csv).
//
//   name: maze1
//   boxes:     [{name: wall, x: 1, y: 2, z: 1.4, yaw: 1.57, size: [15, 0.2, 2.8]}]
//   cylinders: [{name: post, x: 0, y: 0, z: 0.5, radius: 0.25, length: 1}]
//   spheres:   [{name: ball, x: 3, y: 0, z: 0.5, radius: 0.5}]

#include <string>

#include "sim/world.hpp"

namespace gpmppi::sim {

/// Loads a world by its extension. Throws WorldError naming the file and the element.
World load_world(const std::string& path);
World load_world_yaml(const std::string& path);
void save_world_yaml(const World& world, const std::string& path);

}  // namespace gpmppi::sim
