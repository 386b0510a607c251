// The mapper and the projected window against scenes whose answers are known.
#include "costmap/octo_mapper.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "costmap/local_costmap.hpp"
#include "sim/lidar.hpp"

namespace gpmppi::costmap {
namespace {

// A scan of world from (x, y, yaw) in world coordinates, as the component would produce.
std::vector<Point3> scan(const sim::World& world, double x, double y, double yaw, std::uint64_t k) {
  const sim::Scene scene(world);
  sim::Lidar lidar(sim::LidarParams{}, 1);
  std::vector<sim::LidarPoint> cloud;
  lidar.scan(scene, x, y, yaw, k, cloud);
  std::vector<Point3> out;
  const double c = std::cos(yaw), s = std::sin(yaw);
  for (const auto& p : cloud)
    out.push_back({x + c * p.x - s * p.y, y + s * p.x + c * p.y, 0.385 + p.z});
  return out;
}

sim::World box_and_wall(bool with_box) {
  sim::World w;
  if (with_box) w.boxes.push_back({"box", 2.5, 0, 0.5, 0, 0.4, 0.4, 1.0});
  w.boxes.push_back({"wall", 4.5, 0, 0.5, 0, 0.2, 8, 1.0});  // behind it, within range
  return w;
}

std::uint8_t at(const LocalCostmap& m, double x, double y) {
  const int i = static_cast<int>(std::floor((x - m.origin_x) / m.resolution));
  const int j = static_cast<int>(std::floor((y - m.origin_y) / m.resolution));
  return m.cells[static_cast<std::size_t>(j) * m.width + i];
}

const InflationParams kNone{0.0, 0.0, 3.0};

TEST(OctoMapper, BoxSeenFromSeveralPosesIsLethalWhereItStandsAndFreeInFront) {
  OctoMapper mapper(MapperParams{});
  for (double y : {-0.8, 0.0, 0.8})
    mapper.insert(scan(box_and_wall(true), 0, y, 0, 0), {0, y, 0.385});
  LocalCostmap map;
  Inflator inflator;
  project(mapper, 0, 0, 200, kNone, inflator, map);
  EXPECT_EQ(at(map, 2.32, 0.0), kLethal);  // the box's near face (x = 2.3)
  EXPECT_EQ(at(map, 2.32, 0.15), kLethal);
  EXPECT_EQ(at(map, 4.42, 2.0), kLethal);  // the wall's face (x = 4.4)
  for (double x = 0.5; x < 2.2; x += 0.25) EXPECT_EQ(at(map, x, 0.0), kFree) << x;  // rays in front
  EXPECT_EQ(at(map, 3.0, -4.9), kUnknown);                                          // never seen
}

// A door 0.6 m wide between two boxes whose faces lie on voxel boundaries (y = -0.3 and 0.3),
// seen from in front over several scans: it maps 0.6 m wide, 12 free cells, not 11 or 10 as when
// hits on a face rounded into the voxel in front of it.
TEST(OctoMapper, AFaceOnAVoxelBoundaryMarksTheVoxelBehindItNotInFront) {
  sim::World w;
  w.boxes.push_back({"low", 2.0, -1.3, 0.5, 0, 0.3, 2.0, 1.0});  // y in [-2.3, -0.3]
  w.boxes.push_back({"high", 2.0, 1.3, 0.5, 0, 0.3, 2.0, 1.0});  // y in [0.3, 2.3]
  OctoMapper mapper(MapperParams{});
  for (int k = 0; k < 10; ++k) {
    const double y = 0.05 * (k % 3) - 0.05;
    mapper.insert(scan(w, 0, y, 0, k), {0, y, 0.385});
  }
  LocalCostmap map;
  Inflator inflator;
  project(mapper, 0, 0, 200, kNone, inflator, map);
  int free = 0;
  for (double y = -0.475; y < 0.5; y += 0.05) free += at(map, 1.875, y) != kLethal;
  EXPECT_EQ(free, 12);
  EXPECT_EQ(at(map, 1.875, -0.325), kLethal);
  EXPECT_EQ(at(map, 1.875, 0.325), kLethal);
}

TEST(OctoMapper, AnObstacleThatLeavesIsClearedAfterTheConfiguredMisses) {
  MapperParams p;
  OctoMapper mapper(p);
  for (int k = 0; k < 12; ++k) mapper.insert(scan(box_and_wall(true), 0, 0, 0, k), {0, 0, 0.385});
  ASSERT_EQ(mapper.column(2.32, 0.0), ColumnState::kOccupied);
  // Log-odds: saturated at the clamp, one miss per scan (the update is per voxel, discretised).
  const double l_max = std::log(p.clamp_max / (1 - p.clamp_max));
  const double l_miss = std::log(p.prob_miss / (1 - p.prob_miss));
  const double l_thres = std::log(p.occupancy_threshold / (1 - p.occupancy_threshold));
  int expected = 0;
  for (double l = l_max; l > l_thres; l += l_miss) ++expected;  // 9 with the defaults
  int scans = 0;
  while (mapper.column(2.32, 0.0) == ColumnState::kOccupied && scans < 50) {
    mapper.insert(scan(box_and_wall(false), 0, 0, 0, 100 + scans), {0, 0, 0.385});
    ++scans;
  }
  EXPECT_EQ(scans, expected);
  EXPECT_EQ(mapper.column(2.32, 0.0), ColumnState::kFree);
}

// With the short memory for movers (persist_scans above 1), what the last scan saw wins over the
// map: a mapped obstacle that leaves reads free from the first scan that sees through where it
// stood (the map itself forgets it only after its misses).
TEST(OctoMapper, AnObstacleThatLeavesReadsFreeFromTheFirstScanThatSeesThroughIt) {
  MapperParams p;
  p.persist_scans = 10;
  OctoMapper mapper(p);
  for (int k = 0; k < 12; ++k) mapper.insert(scan(box_and_wall(true), 0, 0, 0, k), {0, 0, 0.385});
  ASSERT_EQ(mapper.column(2.32, 0.0), ColumnState::kOccupied);
  mapper.insert(scan(box_and_wall(false), 0, 0, 0, 100), {0, 0, 0.385});
  EXPECT_EQ(mapper.column(2.32, 0.0), ColumnState::kFree);
}

// A hit reaches the map once its column was hit persist_scans scans in a row: before, the column
// is occupied only in a scan that hits it; after, it stays while no scan sees it.
TEST(OctoMapper, AnObstacleIsMappedOnceItHasPersisted) {
  MapperParams p;
  p.persist_scans = 10;
  const auto seen_then_hidden = [&](int scans) {
    OctoMapper mapper(p);
    for (int k = 0; k < scans; ++k) {
      mapper.insert(scan(box_and_wall(true), 0, 0, 0, k), {0, 0, 0.385});
    }
    EXPECT_EQ(mapper.column(2.32, 0.0), ColumnState::kOccupied);
    mapper.insert({}, {0, 0, 0.385});  // a scan that sees nothing of it
    return mapper.column(2.32, 0.0);
  };
  EXPECT_NE(seen_then_hidden(p.persist_scans - 1), ColumnState::kOccupied);
  EXPECT_EQ(seen_then_hidden(p.persist_scans), ColumnState::kOccupied);
}

TEST(OctoMapper, TheRollingWindowKeepsCellsWhenTheRobotMoves) {
  OctoMapper mapper(MapperParams{});
  mapper.insert(scan(box_and_wall(true), 0, 0, 0, 0), {0, 0, 0.385});
  LocalCostmap a, b;
  Inflator inflator;
  project(mapper, 0, 0, 200, kNone, inflator, a);
  project(mapper, 0.52, 0.31, 200, kNone, inflator, b);  // moved: the window follows
  EXPECT_NE(a.origin_x, b.origin_x);
  EXPECT_EQ(at(a, 2.32, 0.05), kLethal);
  EXPECT_EQ(at(b, 2.32, 0.05), kLethal);
  EXPECT_EQ(at(a, 1.0, 0.0), at(b, 1.0, 0.0));
}

TEST(OctoMapper, NonFiniteAndFarPointsAndTrimming) {
  MapperParams p;
  OctoMapper mapper(p);
  auto points = scan(box_and_wall(true), 0, 0, 0, 0);
  OctoMapper other(p);
  const std::size_t far = other.insert(points, {0, 0, 0.385}).beyond_range;
  points.push_back({NAN, 0, 0.5});
  points.push_back({1, INFINITY, 0.5});
  points.push_back({30, 0, 0.5});  // beyond max_range: free space only
  const InsertStats s = mapper.insert(points, {0, 0, 0.385});
  EXPECT_EQ(s.non_finite, 2u);
  EXPECT_EQ(s.beyond_range, far + 1);
  EXPECT_EQ(mapper.column(29.9, 0), ColumnState::kUnknown);
  // Far from here, the tree is trimmed: the box column is forgotten.
  const std::size_t before = mapper.tree().getNumLeafNodes();
  EXPECT_GT(mapper.trim(30, 0), 0u);
  EXPECT_LT(mapper.tree().getNumLeafNodes(), before);
  EXPECT_EQ(mapper.column(2.32, 0.0), ColumnState::kUnknown);
}

TEST(OctoMapper, ParamsAreValidated) {
  MapperParams p;
  p.prob_hit = 0.4;
  p.keep_radius = 1;
  const auto v = p.validate();
  ASSERT_EQ(v.size(), 2u);
  // The declared ranges first (in visit()'s order), then the rules between fields.
  EXPECT_EQ(v[0], "costmap.prob_hit (0.4) must be in (0.5, 1)");
  EXPECT_EQ(v[1], "costmap.keep_radius (1) must be > max_range");
}

}  // namespace
}  // namespace gpmppi::costmap
