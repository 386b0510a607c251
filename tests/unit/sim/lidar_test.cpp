#include "sim/lidar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace gpmppi::sim {
namespace {

// A long wall whose face is the plane x = 4.9, 3 m tall, and nothing else but the ground.
World wall_world() {
  World w;
  w.boxes.push_back({"wall", 5, 0, 1.5, 0, 0.2, 40, 3});
  return w;
}

TEST(Lidar, ScanOfAWallMatchesTheAnalyticRangesWithinTheNoise) {
  const Scene scene(wall_world());
  LidarParams p;
  Lidar lidar(p, 1);
  std::vector<LidarPoint> cloud;
  lidar.scan(scene, 0, 0, 0, 0, cloud);
  int wall = 0, ground = 0;
  for (const LidarPoint& q : cloud) {
    const double r = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    const double elevation = std::asin(q.z / r), azimuth = std::atan2(q.y, q.x);
    const double horizontal = std::cos(elevation);
    const bool at_wall = std::abs(q.x - 4.9) < 0.05;
    const bool at_ground = std::abs(q.z + p.mount_height) < 0.05;
    if (at_wall && at_ground) continue;  // the foot of the wall: either
    if (at_wall) {
      // On the wall: r = 4.9 / (cos(azimuth) cos(elevation)).
      EXPECT_NEAR(r, 4.9 / (std::cos(azimuth) * horizontal), 6 * p.noise_std) << azimuth;
      ++wall;
    } else {
      // Elsewhere only the ground: r = h / sin(-elevation).
      ASSERT_TRUE(at_ground) << q.x << " " << q.y << " " << q.z;
      EXPECT_NEAR(r, p.mount_height / std::sin(-elevation), 6 * p.noise_std);
      ++ground;
    }
  }
  // 6 sigma: the largest of some 28,800 Gaussian samples is near 4.5 sigma.
  EXPECT_GT(wall, 4000);
  EXPECT_GT(ground, 8000);
  // Upward beams facing away from the wall return nothing: fewer points than rays.
  EXPECT_LT(cloud.size(), 16u * 1800u);
}

TEST(Lidar, NoiseHasTheConfiguredSpread) {
  const Scene scene(wall_world());
  LidarParams p;
  p.beams = 1;
  p.min_elevation_deg = p.max_elevation_deg = 0;
  p.columns = 3600;
  Lidar lidar(p, 5);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (std::uint64_t scan = 0; scan < 20; ++scan) {
    std::vector<LidarPoint> cloud;
    lidar.scan(scene, 0, 0, 0, scan, cloud);
    for (const LidarPoint& q : cloud) {
      const double r = std::hypot(q.x, q.y);
      const double err = r - 4.9 / std::cos(std::atan2(q.y, q.x));
      sum += err;
      sum2 += err * err;
      ++n;
    }
  }
  ASSERT_GT(n, 10000);
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0, 0.0005);
  EXPECT_NEAR(sd, p.noise_std, 0.0005);
}

TEST(Lidar, SameSeedAndScanGiveBitIdenticalClouds) {
  const Scene scene(wall_world());
  Lidar a(LidarParams{}, 9), b(LidarParams{}, 9), c(LidarParams{}, 10);
  std::vector<LidarPoint> ca, cb, cc, cd;
  a.scan(scene, 0.3, -0.2, 0.4, 7, ca);
  b.scan(scene, 0.3, -0.2, 0.4, 7, cb);
  c.scan(scene, 0.3, -0.2, 0.4, 7, cc);
  a.scan(scene, 0.3, -0.2, 0.4, 8, cd);
  ASSERT_EQ(ca.size(), cb.size());
  EXPECT_EQ(0, std::memcmp(ca.data(), cb.data(), ca.size() * sizeof(LidarPoint)));
  ASSERT_EQ(ca.size(), cc.size());
  EXPECT_NE(0, std::memcmp(ca.data(), cc.data(), ca.size() * sizeof(LidarPoint)));
  ASSERT_EQ(ca.size(), cd.size());
  EXPECT_NE(0, std::memcmp(ca.data(), cd.data(), ca.size() * sizeof(LidarPoint)));
}

TEST(Lidar, ParamsAreValidated) {
  LidarParams p;
  p.beams = 0;
  p.noise_std = -1;
  const auto v = p.validate();
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0], "lidar.beams (0) must be in 1..128");
  EXPECT_EQ(v[1], "lidar.noise_std (-1) must be >= 0");
}

}  // namespace
}  // namespace gpmppi::sim
