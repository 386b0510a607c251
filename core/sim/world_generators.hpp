#pragma once
// Procedural worlds for benchmarks: forests of trunks, and walled mazes with U-shaped dead ends,
// each with a start and a goal a robot of a given clearance can drive between.

#include <cstdint>
#include <optional>

#include "sim/world.hpp"

namespace gpmppi::sim {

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

/// Where a mission starts and ends: positions [m] and headings [rad].
struct Endpoints {
  double start_x = 0, start_y = 0, start_yaw = 0;
  double goal_x = 0, goal_y = 0, goal_yaw = 0;
};

/// What a start and goal must satisfy.
struct EndpointRules {
  double min_distance = 15, max_distance = 30;  ///< between start and goal [m]
  double clearance = 1.0;                       ///< of start and goal from every obstacle [m]
  double drive_clearance = 0.35;  ///< of the path between them from every obstacle [m]
  double margin = 2.0;            ///< of start and goal from the area's edge [m]
};

/// True when a disc of radius clearance can move from (x0, y0) to (x1, y1) inside the area
/// without touching an obstacle (searched on a 0.1 m grid).
bool drivable(const World& world, const Bounds& area, double x0, double y0, double x1, double y1,
              double clearance);

/// A random start and goal in the area that keep the rules (up to 200 draws, deterministic for a
/// seed); the start faces the goal, the goal keeps that heading. Nothing when none was found.
std::optional<Endpoints> pick_endpoints(const World& world, const Bounds& area,
                                        const EndpointRules& rules, std::uint64_t seed);

/// A square walled arena with U-shaped dead ends: one stands across the straight way from the
/// start to the goal with its open side toward the start (the trap MPPI alone drives into, as
/// the paper's MU1), the others and some straight walls elsewhere. Deterministic for a seed.
struct MazeParams {
  double size = 30;                                ///< side of the arena, centred on the origin [m]
  int traps = 3;                                   ///< U-shaped dead ends, >= 1
  int walls = 5;                                   ///< straight walls beside them
  double wall_thickness = 0.2, wall_height = 2.8;  ///< [m]
  EndpointRules rules;
  std::uint64_t seed = 1;
};
struct Maze {
  World world;
  Endpoints ends;
};
/// Throws WorldError when no maze keeping the rules came of 100 attempts.
Maze generate_maze(const MazeParams& params);

}  // namespace gpmppi::sim
