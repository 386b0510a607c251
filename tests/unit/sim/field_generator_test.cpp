#include "sim/field_generator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/scene.hpp"

namespace gpmppi::sim {
namespace {

// Walls along y = +-width / 2 from x = 0 to x = 6 (0.1 m thick, outside the corridor).
World corridor(double width) {
  World w;
  for (double side : {-1.0, 1.0}) {
    w.boxes.push_back({"wall", 3, side * (width / 2 + 0.05), 0.5, 0, 6, 0.1, 1});
  }
  return w;
}

TEST(FootprintWay, AStraightCorridorPassesWhenItIsWiderThanTheSquare) {
  const Bounds area{0, -1, 6, 1};
  // A square of half side 0.27 needs 0.54 m.
  EXPECT_NEAR(footprint_way_length(corridor(0.60), area, 0.5, 0, 0, 5.5, 0, 0.1, 0.27), 4.9, 1e-6);
  EXPECT_LT(footprint_way_length(corridor(0.50), area, 0.5, 0, 0, 5.5, 0, 0.1, 0.27), 0);
}

// An L of 0.6 m wide legs, along x from x = 0, then up along y from the corner at (3, 0), with a
// square room of side `room` about the corner; everything else solid, in 0.1 m blocks.
World l_way(double room) {
  auto free = [&](double x, double y) {
    const bool leg1 = y > -0.3 && y < 0.3 && x < 3.3;
    const bool leg2 = x > 2.7 && x < 3.3 && y > -0.3;
    const bool corner = std::abs(x - 3) < room / 2 && std::abs(y) < room / 2;
    return leg1 || leg2 || corner;
  };
  World w;
  for (double y = -1.05; y < 3.0; y += 0.1) {
    for (double x = -0.05; x < 4.0; x += 0.1) {
      if (!free(x, y)) w.boxes.push_back({"block", x, y, 0.5, 0, 0.1, 0.1, 1});
    }
  }
  return w;
}

TEST(FootprintWay, TheWayMustLetTheSquareTurnWhereItTurns) {
  const Bounds area{0, -1, 4, 2.9};
  EXPECT_LT(footprint_way_length(l_way(0.6), area, 0.5, 0, 0, 3, 2.5, 0.1, 0.27), 0);
  // A room of 0.8 m holds the square's diagonal (0.76 m) as it turns.
  EXPECT_GT(footprint_way_length(l_way(0.8), area, 0.5, 0, 0, 3, 2.5, 0.1, 0.27), 0);
}

TEST(Field, TheSameSeedMakesTheSameFieldAndEveryFieldHasAWay) {
  FieldParams p;
  p.fill = 0.3;
  p.smooth = 1;
  p.seed = 7;
  const Field a = generate_field(p), b = generate_field(p);
  ASSERT_EQ(a.world.boxes.size(), b.world.boxes.size());
  for (std::size_t i = 0; i < a.world.boxes.size(); ++i) {
    EXPECT_EQ(a.world.boxes[i].x, b.world.boxes[i].x);
    EXPECT_EQ(a.world.boxes[i].sx, b.world.boxes[i].sx);
  }
  EXPECT_DOUBLE_EQ(a.way_length, b.way_length);
  EXPECT_GE(a.way_length, 10.0 - 0.1 - 0.05);  // no shorter than the straight line
  EXPECT_DOUBLE_EQ(a.ends.goal_x - a.ends.start_x, 10.0);
  // The robot's square stands clear at the start and the goal.
  const Scene scene(a.world);
  EXPECT_FALSE(scene.overlaps_rect(a.ends.start_x, 0, 0, 0.27, 0.27, 0.05, 1));
  EXPECT_FALSE(scene.overlaps_rect(a.ends.goal_x, 0, 0, 0.27, 0.27, 0.05, 1));
}

// The passage is the widest square with a way: it has one, and a square 1 cm wider has none.
TEST(Field, ThePassageIsTheWidestSquareThatStillDrivesThrough) {
  FieldParams p;
  p.fill = 0.3;
  p.smooth = 1;
  p.seed = 5;
  const Field f = generate_field(p);
  const double half = f.passage / 2;
  EXPECT_GE(half, p.footprint_half + p.spare - 1e-9);
  const double width = p.cells * p.cell;
  const Bounds area{-p.start_gap - 0.6 + p.cell / 2, -width / 2, p.goal_distance - p.start_gap + 1,
                    width / 2};
  const double x0 = f.ends.start_x, x1 = f.ends.goal_x;
  EXPECT_GE(footprint_way_length(f.world, area, x0, 0, 0, x1, 0, 0.1, half), 0);
  EXPECT_LT(footprint_way_length(f.world, area, x0, 0, 0, x1, 0, 0.1, half + 0.01), 0);
}

TEST(Field, SmoothingGrowsClustersAndAFullFieldIsRefused) {
  FieldParams p;
  p.fill = 0.3;
  p.smooth = 1;
  const std::size_t rough = generate_field(p).world.boxes.size();
  p.smooth = 4;
  EXPECT_LT(generate_field(p).world.boxes.size(), rough);  // fewer, larger runs
  p.fill = 1.0;
  EXPECT_THROW(generate_field(p), WorldError);
}

}  // namespace
}  // namespace gpmppi::sim
