// The tracker: a person's visible arc that moves becomes a mover with its velocity; one that
// stands does not; a wall coming into view is not tracked; and a crossing person scanned by the
// sim's LiDAR is tracked from the mapper's fresh columns, its trail never mapped.
#include "costmap/mover_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "costmap/octo_mapper.hpp"
#include "sim/lidar.hpp"
#include "sim/scene.hpp"

namespace gpmppi::costmap {
namespace {

// The columns of the half of a disc of radius r at (x, y) that faces the origin.
std::vector<std::array<double, 2>> arc(double x, double y, double r) {
  std::vector<std::array<double, 2>> out;
  const double facing = std::atan2(-y, -x);
  for (double a = -M_PI / 2; a <= M_PI / 2; a += 0.2) {
    out.push_back({x + r * std::cos(facing + a), y + r * std::sin(facing + a)});
  }
  return out;
}

TEST(MoverTracker, AMovingArcIsAMoverWithItsVelocityAndAStandingOneIsNot) {
  MoverTracker tracker{TrackerParams{}};
  for (int k = 0; k < 12; ++k) {
    auto fresh = arc(3, -1 + 0.1 * k, 0.25);  // 1 m/s along y
    const auto still = arc(-2, 2, 0.25);
    fresh.insert(fresh.end(), still.begin(), still.end());
    tracker.update(0.1 * k, fresh);
  }
  const std::vector<Track> movers = tracker.movers();
  ASSERT_EQ(movers.size(), 1u);
  EXPECT_NEAR(movers[0].vx, 0, 0.1);
  EXPECT_NEAR(movers[0].vy, 1, 0.1);
  EXPECT_NEAR(movers[0].y, 0.1, 0.1);
  EXPECT_EQ(tracker.tracks().size(), 2u);
}

TEST(MoverTracker, AWallComingIntoViewIsNotTracked) {
  MoverTracker tracker{TrackerParams{}};
  for (int k = 0; k < 6; ++k) {
    std::vector<std::array<double, 2>> wall;
    for (double y = -0.5 - 0.3 * k; y <= 0.5 + 0.3 * k; y += 0.05) wall.push_back({2, y});
    tracker.update(0.1 * k, wall);
  }
  EXPECT_TRUE(tracker.movers().empty());
  EXPECT_TRUE(tracker.tracks().empty());
}

TEST(MoverTracker, APersonCrossingBeforeTheSensorIsTrackedAndNeverMapped) {
  sim::World world;
  sim::Mover person;
  person.name = "person";
  person.radius = 0.25;
  person.motion = {sim::Motion::Kind::kSegment, {{3, -2}, {3, 2}}, 0.8, 1};
  world.movers.push_back(person);
  sim::Scene scene(world);
  sim::Lidar lidar(sim::LidarParams{}, 1);
  MapperParams mapping;
  mapping.persist_scans = 10;  // the short memory for movers
  OctoMapper mapper{mapping};
  MoverTracker tracker{TrackerParams{}};
  std::vector<sim::LidarPoint> cloud;
  int tracked = 0;
  for (int k = 0; k < 40; ++k) {
    const double t = 0.1 * k;
    scene.place_movers(t);
    lidar.scan(scene, 0, 0, 0, static_cast<std::uint64_t>(k), cloud);
    std::vector<Point3> points;
    for (const auto& p : cloud) points.push_back({p.x, p.y, p.z + 0.385});
    mapper.insert(points, {0, 0, 0.385});
    tracker.update(t, mapper.fresh());
    const auto movers = tracker.movers();
    if (k >= 5 && movers.size() == 1) {
      ++tracked;
      const sim::MoverPose truth = scene.movers().poses()[0];
      EXPECT_NEAR(movers[0].y, truth.y, 0.3) << "scan " << k;
      EXPECT_NEAR(movers[0].vy, truth.vy, 0.4) << "scan " << k;
    }
  }
  EXPECT_GE(tracked, 30);  // of the 35 scans after the first 5
  // Where it was at the start is no obstacle now that it has gone: nothing of it was mapped
  // (nothing behind it returns a ray that would see the place free, so it reads unknown).
  EXPECT_NE(mapper.column(2.78, -2.0), ColumnState::kOccupied);
  EXPECT_NE(mapper.column(2.78, -1.0), ColumnState::kOccupied);
}

}  // namespace
}  // namespace gpmppi::costmap
