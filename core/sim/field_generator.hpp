#pragma once
// Constrained fields, as the benchmarks for navigation in highly constrained spaces make them: a
// walled strip filled with clusters of square cells grown by a cellular automaton, kept only when
// the robot's whole footprint can drive and turn through it.

#include <cstdint>

#include "sim/world.hpp"
#include "sim/world_generators.hpp"

namespace gpmppi::sim {

struct FieldParams {
  int cells = 30;      ///< the field is cells x cells
  double cell = 0.15;  ///< side of a cell [m]
  double fill = 0.25;  ///< probability that a cell starts as an obstacle, in [0, 1]
  int smooth = 2;      ///< rounds of the automaton: obstacle at >= 5 of 8 neighbours, free at <= 3
  double start_gap = 2.0;        ///< from the start to the field [m]
  double goal_distance = 10;     ///< from the start to the goal [m]
  double footprint_half = 0.22;  ///< the robot's square footprint [m]
  double spare = 0.05;           ///< clearance the way keeps around the footprint [m]
  double height = 1.0;           ///< of cells and walls [m]
  std::uint64_t seed = 1;
};

struct Field {
  World world;
  Endpoints ends;
  double way_length = 0;  ///< the shortest way from start to goal for the footprint [m]
  /// The side [m] of the widest square that still has a way through, in 1 cm steps from the
  /// footprint with its spare up to 10 cm more: the field's narrowest passage, as a robot sees it.
  double passage = 0;
  int attempts = 0;  ///< fields drawn until one had a way through
};

/// The field occupies x in [0, cells * cell], y in [-width / 2, width / 2], walls along both long
/// sides and behind the start; the start is (-start_gap, 0) facing +x, the goal (goal_distance -
/// start_gap, 0) with the same heading. Draws again (another stream of the seed) until the field
/// has a way through; throws WorldError after 1000 draws or for bad params. Beyond the
/// field counts as filled in the automaton (clusters grow from its edges too).
Field generate_field(const FieldParams& params);

/// The length of the shortest way [m] along which a square of half side `half` drives, straight
/// along its heading (forward or back) or turning in place, from (x0, y0) at heading yaw0 to
/// within `reach` of (x1, y1), without meeting an obstacle of the world inside the area. Searched
/// on a lattice of `step` metres with headings every 45 degrees, a turn checked every 11.25
/// degrees; straight runs count their length, turns nothing. Negative when there is none.
double footprint_way_length(const World& world, const Bounds& area, double x0, double y0,
                            double yaw0, double x1, double y1, double reach, double half,
                            double step = 0.05);

}  // namespace gpmppi::sim
