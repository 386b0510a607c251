#include "sim/ray.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gpmppi::sim {
namespace {

Ray ray(double ox, double oy, double oz, double dx, double dy, double dz) {
  const double n = std::sqrt(dx * dx + dy * dy + dz * dz);
  return {{ox, oy, oz}, {dx / n, dy / n, dz / n}};
}

const Box kCube{"cube", 0, 0, 0, 0, 2, 2, 2};     // [-1, 1]^3
const Cylinder kPost{"post", 0, 0, 0, 1.0, 2.0};  // r 1, z in [-1, 1]
const Sphere kBall{"ball", 0, 0, 0, 1.0};

TEST(Ray, BoxHeadOnFromOutsideAndInside) {
  EXPECT_DOUBLE_EQ(*intersect(ray(-5, 0, 0, 1, 0, 0), kCube), 4.0);
  EXPECT_DOUBLE_EQ(*intersect(ray(0, 0, 0, 1, 0, 0), kCube), 1.0);  // from inside: the exit
  EXPECT_DOUBLE_EQ(*intersect(ray(0.5, 0, 0, 0, 1, 0), kCube), 1.0);
  EXPECT_FALSE(intersect(ray(-5, 0, 0, -1, 0, 0), kCube));   // pointing away
  EXPECT_FALSE(intersect(ray(-5, 1.5, 0, 1, 0, 0), kCube));  // passes beside
}

TEST(Ray, BoxGrazingAlongAFaceAndThroughAnEdge) {
  EXPECT_DOUBLE_EQ(*intersect(ray(-5, 1, 0, 1, 0, 0), kCube), 4.0);  // in the plane of a face
  // Diagonal through the edge (1, 1): touches at exactly one point.
  const auto t = intersect(ray(0, 2, 0, 1, -1, 0), kCube);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, std::sqrt(2.0), 1e-12);
  EXPECT_FALSE(intersect(ray(0, 2.001, 0, 1, -1, 0), kCube));
}

TEST(Ray, YawedBoxMeetsItsCorner) {
  const Box diamond{"d", 0, 0, 0, M_PI / 4, 2, 2, 2};
  EXPECT_NEAR(*intersect(ray(-5, 0, 0, 1, 0, 0), diamond), 5 - std::sqrt(2.0), 1e-12);
}

TEST(Ray, BoxTopFromAbove) { EXPECT_DOUBLE_EQ(*intersect(ray(0.3, 0.2, 5, 0, 0, -1), kCube), 4.0); }

TEST(Ray, CylinderSideCapsTangentAndInside) {
  EXPECT_DOUBLE_EQ(*intersect(ray(-5, 0, 0, 1, 0, 0), kPost), 4.0);
  EXPECT_DOUBLE_EQ(*intersect(ray(-5, 1, 0, 1, 0, 0), kPost), 5.0);  // tangent
  EXPECT_FALSE(intersect(ray(-5, 1.0001, 0, 1, 0, 0), kPost));
  EXPECT_DOUBLE_EQ(*intersect(ray(0, 0, 5, 0, 0, -1), kPost), 4.0);  // down onto the top cap
  EXPECT_DOUBLE_EQ(*intersect(ray(0, 0, 0, 0, 1, 0), kPost), 1.0);   // from inside
  EXPECT_FALSE(intersect(ray(-5, 0, 1.5, 1, 0, 0), kPost));          // over the top
  // Slanted: enters the side at x = -1 when z = 0.5, i.e. from (-5, 0, -1.5) rising 1 in 2.
  EXPECT_NEAR(*intersect(ray(-5, 0, -1.5, 2, 0, 1), kPost), 4 * std::sqrt(1.25), 1e-12);
}

TEST(Ray, SphereHeadOnTangentAndInside) {
  EXPECT_DOUBLE_EQ(*intersect(ray(-5, 0, 0, 1, 0, 0), kBall), 4.0);
  EXPECT_NEAR(*intersect(ray(-5, 1, 0, 1, 0, 0), kBall), 5.0, 1e-12);
  EXPECT_FALSE(intersect(ray(-5, 1.0001, 0, 1, 0, 0), kBall));
  EXPECT_DOUBLE_EQ(*intersect(ray(0, 0, 0, 0, 0, 1), kBall), 1.0);
}

TEST(Ray, Ground) {
  EXPECT_NEAR(*intersect_ground(ray(0, 0, 1, 1, 0, -1)), std::sqrt(2.0), 1e-12);
  EXPECT_FALSE(intersect_ground(ray(0, 0, 1, 1, 0, 0)));
  EXPECT_FALSE(intersect_ground(ray(0, 0, 1, 1, 0, 0.1)));
}

TEST(Ray, FirstInsideSideTopAndBottom) {
  const Span span{4, 6};
  EXPECT_DOUBLE_EQ(*first_inside(span, 0.5, 0.0, 0, 1), 4);   // level: through the side
  EXPECT_DOUBLE_EQ(*first_inside(span, 3.0, -0.5, 0, 1), 4);  // z = 1 at s = 4 exactly
  EXPECT_DOUBLE_EQ(*first_inside(span, 3.5, -0.5, 0, 1), 5);  // through the top at s = 5
  EXPECT_FALSE(first_inside(span, 5.0, -0.5, 0, 1));          // z = 2 at the far side: over
  EXPECT_DOUBLE_EQ(*first_inside(span, -2.5, 0.5, 0, 1), 5);  // from below, through the bottom
}

}  // namespace
}  // namespace gpmppi::sim
