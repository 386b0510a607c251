#include "sim/diff_drive.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gpmppi::sim {
namespace {

DiffDriveParams instant() {
  DiffDriveParams p;
  p.max_linear_accel = 1e9;
  p.max_angular_accel = 1e9;
  return p;
}

TEST(DiffDrive, StraightLine) {
  DiffDrive d(instant(), {0, 0, 0, 0, 0});
  const double dt = 1.0 / 30;
  for (int k = 0; k < 30; ++k) {
    d.command(1.0, 0, k * dt);
    d.step(k * dt, dt);
  }
  EXPECT_NEAR(d.state().x, 1.0, 1e-12);
  EXPECT_NEAR(d.state().y, 0.0, 1e-12);
}

TEST(DiffDrive, ArcIsExact) {
  // v = 1, omega = 1 for pi seconds: a half circle of radius 1 from (0, 0) heading +x.
  DiffDrive d(instant(), {0, 0, 0, 0, 0});
  const int n = 300;
  const double dt = M_PI / n;
  for (int k = 0; k < n; ++k) {
    d.command(1.0, 1.0, k * dt);
    d.step(k * dt, dt);
  }
  EXPECT_NEAR(d.state().x, 0.0, 1e-9);
  EXPECT_NEAR(d.state().y, 2.0, 1e-9);
  EXPECT_NEAR(std::abs(d.state().yaw), M_PI, 1e-9);
}

TEST(DiffDrive, AccelerationLimit) {
  DiffDriveParams p;
  p.max_linear_accel = 2.0;
  DiffDrive d(p, {});
  d.command(1.5, 0, 0);
  d.step(0, 0.1);
  EXPECT_NEAR(d.state().v, 0.2, 1e-12);
  EXPECT_NEAR(d.state().x, 0.02, 1e-12);
}

TEST(DiffDrive, CommandsSaturateAtTheLimits) {
  DiffDrive d(instant(), {});
  d.command(5, -9, 0);
  d.step(0, 0.01);
  EXPECT_DOUBLE_EQ(d.state().v, 1.5);
  EXPECT_DOUBLE_EQ(d.state().omega, -2.0);
}

TEST(DiffDrive, StopsWhenCommandsStop) {
  DiffDrive d(instant(), {});
  d.command(1, 0, 0);
  d.step(0.2, 0.01);
  EXPECT_DOUBLE_EQ(d.state().v, 1);  // 0.2 s old: still in force
  d.step(0.26, 0.01);
  EXPECT_DOUBLE_EQ(d.state().v, 0);  // older than 0.25 s
}

TEST(DiffDrive, NonFiniteCommandIsRefusedAndStops) {
  DiffDrive d(instant(), {});
  d.command(1, 0.5, 0);
  d.step(0, 0.01);
  EXPECT_FALSE(d.command(NAN, 0, 0.02));
  EXPECT_FALSE(d.command(1, INFINITY, 0.03));
  d.step(0.03, 0.01);
  EXPECT_DOUBLE_EQ(d.state().v, 0);
  EXPECT_DOUBLE_EQ(d.state().omega, 0);
}

}  // namespace
}  // namespace gpmppi::sim
