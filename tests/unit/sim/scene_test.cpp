#include "sim/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/random.hpp"
#include "sim/world_generators.hpp"

namespace gpmppi::sim {
namespace {

World mixed_world() {
  World w = generate_forest({-10, -10, 10, 10, 0.15, 0.1, 0.4, 3.0, 7});
  w.boxes.push_back({"wall", 3, 1, 1, 0.7, 6, 0.2, 2});
  w.boxes.push_back({"low", -4, 2, 0.2, 0.0, 1, 1, 0.4});
  w.spheres.push_back({"ball", -2, -3, 0.5, 0.5});
  return w;
}

// The grid walk of cast_column finds the same first surface as testing every primitive.
TEST(Scene, ColumnCastMatchesBruteForce) {
  const Scene scene(mixed_world());
  Scene::Scratch scratch;
  const double slopes[4] = {std::tan(-0.26), std::tan(-0.05), 0.0, std::tan(0.2)};
  const double max_range = 30;
  for (int k = 0; k < 400; ++k) {
    const Vec3 o{-9 + 18 * uniform(3, 0, k), -9 + 18 * uniform(3, 1, k), 0.385};
    if (scene.occupied(o.x, o.y, o.z, o.z)) continue;  // inside a solid: see below
    const double azimuth = 2 * M_PI * uniform(3, 2, k);
    double max_s[4], s[4];
    for (int b = 0; b < 4; ++b) max_s[b] = max_range * std::cos(std::atan(slopes[b]));
    scene.cast_column(o, azimuth, slopes, max_s, 4, s, scratch);
    for (int b = 0; b < 4; ++b) {
      const double c = std::cos(std::atan(slopes[b]));
      const Ray r{o, {c * std::cos(azimuth), c * std::sin(azimuth), c * slopes[b]}};
      const double t = scene.cast(r, max_range);
      if (std::isinf(t)) {
        EXPECT_TRUE(std::isinf(s[b])) << k << " " << b;
      } else {
        EXPECT_NEAR(s[b], t * c, 1e-9) << k << " " << b;
      }
    }
  }
}

TEST(Scene, ColumnFromInsideASolidIsBlockedAtOnce) {
  const Scene scene(mixed_world());
  Scene::Scratch scratch;
  const double slope = 0, max_s = 30;
  double s = -1;
  scene.cast_column({3, 1, 0.5}, 0.3, &slope, &max_s, 1, &s, scratch);  // inside the wall
  EXPECT_EQ(s, 0.0);
}

TEST(Scene, OccupiedInsideShapesWithinTheHeightBand) {
  const Scene scene(mixed_world());
  EXPECT_TRUE(scene.occupied(3, 1, 0.1, 0.5));         // the wall's centre
  EXPECT_FALSE(scene.occupied(3, 1.3, 0.1, 0.5));      // beside it
  EXPECT_TRUE(scene.occupied(-4, 2, 0.1, 0.5));        // the low box reaches 0.4
  EXPECT_FALSE(scene.occupied(-4, 2, 0.45, 0.5));      // above it
  EXPECT_TRUE(scene.occupied(-2, -3, 0.05, 0.5));      // the ball
  EXPECT_FALSE(scene.occupied(-2.45, -3, 0.05, 0.1));  // under the ball's side
  EXPECT_FALSE(scene.occupied(100, 100, 0, 1));        // outside the grid
}

}  // namespace
}  // namespace gpmppi::sim
