#pragma once
// Worlds with movers: a forest, maze or constrained field the project already makes, with people
// and carts that cross the way from the start to the goal.

#include <cstdint>
#include <string>

#include "sim/world.hpp"
#include "sim/world_generators.hpp"

namespace gpmppi::sim {

struct DynamicParams {
  int min_movers = 3, max_movers = 10;      ///< drawn in between
  double min_speed = 0.3, max_speed = 1.5;  ///< [m/s]
  double keep_off = 1.5;  ///< of every mover's path from the start and the goal [m]
  std::uint64_t seed = 1;
};

struct DynamicWorld {
  World world;
  Endpoints ends;
  std::string base;  ///< forest, maze or field: the world under the movers, by seed mod 3
};

/// Each mover crosses the straight line from start to goal at a random point of it: back and
/// forth along a segment across it, round a loop of four corners across it, or on a walk inside
/// a square about it. A cylinder (a person) or a box (a cart); no path passes through a static
/// obstacle, or comes within keep_off of the start or the goal. Deterministic for a seed.
DynamicWorld generate_dynamic(const DynamicParams& params);

}  // namespace gpmppi::sim
