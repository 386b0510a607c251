#pragma once
// Whether a world with movers can be crossed at all: the earliest time an idealised robot, one
// that knows where every mover will be, can reach the goal without touching anything. Its
// failure bounds what any planner can reach on the world.

#include "sim/world.hpp"

namespace gpmppi::sim {

struct SpaceTimeParams {
  /// The robot is a disc of this radius: the footprint's inscribed circle (0.22 m for the
  /// square of half side 0.22), which meets less than the square does.
  double radius = 0.22;
  double speed = 1.5;        ///< top speed, in any direction, from a standstill at once [m/s]
  double cell = 0.05;        ///< of the search grid [m]
  double reach = 0.25;       ///< within this of the goal it has arrived [m]
  double time_limit = 120;   ///< [s]
  double body_height = 0.5;  ///< static obstacles count in [0.05, body_height] [m]
};

/// The earliest arrival [s] from (x0, y0) at (x1, y1) inside area, or a negative number when there
/// is none within the time limit. Searched as the set of cells the disc can be in at each step of
/// 3 cell / speed seconds: that set grown by a disc of 3 cells, less the cells where the disc
/// meets a static obstacle or a mover at the step's time. Optimistic (no turning, no braking),
/// so a world without an arrival has no way through.
double earliest_arrival(const World& world, const Bounds& area, double x0, double y0, double x1,
                        double y1, const SpaceTimeParams& params = {});

}  // namespace gpmppi::sim
