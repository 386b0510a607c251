// The ideal robot's earliest arrival: the bound a world with movers sets on every planner.
#include "sim/space_time.hpp"

#include <gtest/gtest.h>

namespace gpmppi::sim {
namespace {

// Two walls across x = 5 with a gap about y = 0; start at (0, 0), goal at (10, 0).
World gate(double gap) {
  World w;
  w.boxes.push_back({"north", 5, 2.5 + gap / 2, 0.5, 0, 0.2, 5, 1});
  w.boxes.push_back({"south", 5, -2.5 - gap / 2, 0.5, 0, 0.2, 5, 1});
  w.boxes.push_back({"wall_north", 5, 4.6, 0.5, 0, 12, 0.2, 1});
  w.boxes.push_back({"wall_south", 5, -4.6, 0.5, 0, 12, 0.2, 1});
  return w;
}

Mover cart(double y0, double y1, double speed) {
  Mover m;
  m.name = "cart";
  m.sx = 1.2;  // along its way (here across the gap, which it fills)
  m.sy = 0.3;
  m.motion.kind = Motion::Kind::kSegment;
  m.motion.points = {{5, y0}, {5, y1}};
  m.motion.speed = speed;
  return m;
}

const Bounds kArea{-1, -4.5, 11, 4.5};

TEST(SpaceTime, AnOpenGateIsCrossedAtTheTopSpeed) {
  const double t = earliest_arrival(gate(1), kArea, 0, 0, 10, 0);
  EXPECT_GE(t, (10 - 0.25) / 1.5 - 0.1);
  EXPECT_LE(t, 10 / 1.5 * 1.1);
}

TEST(SpaceTime, AClosedGateHasNoArrival) {
  EXPECT_LT(earliest_arrival(gate(0), kArea, 0, 0, 10, 0), 0);
}

TEST(SpaceTime, ACartPassingThroughTheGateIsWaitedFor) {
  const double open = earliest_arrival(gate(1), kArea, 0, 0, 10, 0);
  World w = gate(1);
  // From y = 3 to -3 at 1 m/s: in the gap from about 2 to 4 s, when the robot would be there.
  // The gap leaves 0.56 m for the disc's centre: no way round the cart.
  w.movers.push_back(cart(3, -3, 1));
  const double t = earliest_arrival(w, kArea, 0, 0, 10, 0);
  EXPECT_GT(t, open + 0.5);
  EXPECT_LT(t, open + 3);
}

TEST(SpaceTime, ACartStandingInTheGateLeavesNoArrival) {
  World w = gate(1);
  w.movers.push_back(cart(-0.05, 0.05, 0.05));
  EXPECT_LT(earliest_arrival(w, kArea, 0, 0, 10, 0), 0);
}

}  // namespace
}  // namespace gpmppi::sim
