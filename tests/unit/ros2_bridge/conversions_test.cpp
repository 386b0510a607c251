// The ROS 2 edge's conversions: PointCloud2 layouts a driver may send, costmap_2d's cost
// translation, poses at a cloud's stamp.
#include "ros2_bridge/conversions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "geometry_msgs/msg/TransformStamped.h"
#include "gpmppi_msgs/msg/Costmap.h"
#include "gpmppi_msgs/msg/Odometry.h"
#include "gpmppi_msgs/msg/Plan.h"
#include "gpmppi_msgs/msg/PointCloud.h"
#include "gpmppi_msgs/msg/Subgoal.h"
#include "nav_msgs/msg/OccupancyGrid.h"
#include "nav_msgs/msg/Odometry.h"
#include "nav_msgs/msg/Path.h"
#include "sensor_msgs/msg/PointCloud2.h"
#include "visualization_msgs/msg/MarkerArray.h"

namespace gpmppi::ros2_bridge {
namespace {

sensor_msgs::msg::PointField field(const std::string& name, std::uint32_t offset,
                                   std::uint8_t type = 7) {
  sensor_msgs::msg::PointField f;
  f.name(name);
  f.offset(offset);
  f.datatype(type);
  f.count(1);
  return f;
}

void put(std::vector<std::uint8_t>& data, std::size_t at, float v, bool big_endian = false) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, 4);
  if (big_endian) bits = __builtin_bswap32(bits);
  std::memcpy(data.data() + at, &bits, 4);
}

// An organised 2 x 3 cloud with the fields in a driver's own order (intensity, ring, z, y, x),
// 4 bytes of padding per point and 8 per row; point (r, c) = (r + 10c, -r, 0.5 + c), and one NaN.
sensor_msgs::msg::PointCloud2 organised_cloud(bool big_endian) {
  sensor_msgs::msg::PointCloud2 m;
  m.height(2);
  m.width(3);
  m.fields(
      {field("intensity", 0), field("ring", 4, 4), field("z", 8), field("y", 12), field("x", 16)});
  m.is_bigendian(big_endian);
  m.point_step(24);
  m.row_step(3 * 24 + 8);
  m.data().assign(2 * m.row_step(), 0);
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 3; ++c) {
      const std::size_t at = r * m.row_step() + c * m.point_step();
      put(m.data(), at + 0, 7.0f + r, big_endian);
      put(m.data(), at + 8, 0.5f + c, big_endian);
      put(m.data(), at + 12, -1.0f * r, big_endian);
      put(m.data(), at + 16, r == 1 && c == 1 ? NAN : r + 10.0f * c, big_endian);
    }
  }
  m.is_dense(false);
  return m;
}

TEST(Ros2Conversions, ReadsAnyFieldOrderAndStepsAndDropsNonFinitePoints) {
  for (bool big_endian : {false, true}) {
    std::vector<Point> out;
    CloudRead read;
    ASSERT_FALSE(read_points(organised_cloud(big_endian), 65536, out, read)) << big_endian;
    EXPECT_EQ(read.total, 6u);
    EXPECT_EQ(read.finite, 5u);
    ASSERT_EQ(out.size(), 5u);
    // Row 1, column 2 comes after the dropped NaN at row 1, column 1.
    EXPECT_FLOAT_EQ(out[4].x, 21.0f);
    EXPECT_FLOAT_EQ(out[4].y, -1.0f);
    EXPECT_FLOAT_EQ(out[4].z, 2.5f);
    EXPECT_FLOAT_EQ(out[4].intensity, 8.0f);
    EXPECT_FLOAT_EQ(out[1].x, 10.0f);
  }
}

TEST(Ros2Conversions, ACloudWithoutIntensityReadsAsZeroIntensity) {
  sensor_msgs::msg::PointCloud2 m;
  m.height(1);
  m.width(2);
  m.fields({field("x", 0), field("y", 4), field("z", 8)});
  m.point_step(12);
  m.row_step(24);
  m.data().assign(24, 0);
  put(m.data(), 12, 3.0f);
  std::vector<Point> out;
  CloudRead read;
  ASSERT_FALSE(read_points(m, 10, out, read));
  ASSERT_EQ(out.size(), 2u);
  EXPECT_FLOAT_EQ(out[1].x, 3.0f);
  EXPECT_FLOAT_EQ(out[1].intensity, 0.0f);
}

TEST(Ros2Conversions, CloudsThatCannotBeReadAreNamed) {
  std::vector<Point> out;
  CloudRead read;
  sensor_msgs::msg::PointCloud2 m = organised_cloud(false);
  m.fields({field("x", 16), field("y", 12), field("z", 8, 8)});  // z as float64
  auto error = read_points(m, 100, out, read);
  ASSERT_TRUE(error);
  EXPECT_EQ(*error, "no float32 field z");

  m = organised_cloud(false);
  m.data().resize(m.data().size() - 20);
  error = read_points(m, 100, out, read);
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("data (140 bytes) is shorter"), std::string::npos) << *error;

  m = organised_cloud(false);
  m.point_step(16);  // x at 16 does not fit
  error = read_points(m, 100, out, read);
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("point_step"), std::string::npos) << *error;
}

TEST(Ros2Conversions, A128BeamScanIsThinnedToTheStacksCapacity) {
  sensor_msgs::msg::PointCloud2 m;
  m.height(128);
  m.width(2048);
  m.fields({field("x", 0), field("y", 4), field("z", 8)});
  m.point_step(12);
  m.row_step(12 * 2048);
  m.data().assign(std::size_t{128} * m.row_step(), 0);
  for (std::size_t i = 0; i < 128u * 2048u; ++i) put(m.data(), i * 12, static_cast<float>(i));
  std::vector<Point> out;
  CloudRead read;
  ASSERT_FALSE(read_points(m, 65536, out, read));
  EXPECT_EQ(read.total, 262144u);
  EXPECT_EQ(read.stride, 4u);
  ASSERT_EQ(out.size(), 65536u);
  EXPECT_FLOAT_EQ(out[1].x, 4.0f);
  EXPECT_FLOAT_EQ(out.back().x, 262140.0f);
}

TEST(Ros2Conversions, CostsTranslateAsCostmap2dDoes) {
  EXPECT_EQ(occupancy_value(0), 0);
  EXPECT_EQ(occupancy_value(1), 1);
  EXPECT_EQ(occupancy_value(128), 50);  // 1 + 97 * 127 / 251
  EXPECT_EQ(occupancy_value(252), 98);
  EXPECT_EQ(occupancy_value(253), 99);
  EXPECT_EQ(occupancy_value(254), 100);
  EXPECT_EQ(occupancy_value(255), -1);
}

// A recorded grid (docs/ros2.md, Recordings) gives back a cost that translates to the same value,
// and exactly the costs that have their own: free, inscribed, lethal, unknown.
TEST(Ros2Conversions, AnOccupancyValueGivesBackACostOfItsOwn) {
  for (int v = -1; v <= 100; ++v) {
    EXPECT_EQ(occupancy_value(cost_of_occupancy(static_cast<std::int8_t>(v))), v) << v;
  }
  for (const int cost : {0, 253, 254, 255}) {
    EXPECT_EQ(cost_of_occupancy(occupancy_value(static_cast<std::uint8_t>(cost))), cost);
  }
}

TEST(Ros2Conversions, TheGridKeepsTheCostmapsGeometryAndOrder) {
  gpmppi_msgs::msg::Costmap c;
  c.stamp().sec(12);
  c.origin_x(-4.0f);
  c.origin_y(2.5f);
  c.resolution(0.1f);
  c.width(3);
  c.height(2);
  const std::uint8_t cells[6] = {0, 254, 255, 253, 1, 0};
  for (int i = 0; i < 6; ++i) c.cells()[i] = cells[i];
  nav_msgs::msg::OccupancyGrid g;
  to_occupancy_grid(c, "odom", g);
  EXPECT_EQ(g.header().frame_id(), "odom");
  EXPECT_EQ(g.header().stamp().sec(), 12);
  EXPECT_EQ(g.info().width(), 3u);
  EXPECT_EQ(g.info().height(), 2u);
  EXPECT_FLOAT_EQ(g.info().resolution(), 0.1f);
  EXPECT_DOUBLE_EQ(g.info().origin().position().x(), -4.0);
  EXPECT_DOUBLE_EQ(g.info().origin().position().y(), 2.5);
  EXPECT_DOUBLE_EQ(g.info().origin().orientation().w(), 1.0);
  EXPECT_EQ(g.data(), (std::vector<std::int8_t>{0, 100, -1, 99, 1, 0}));
}

TEST(Ros2Conversions, ThePathHoldsThePlansPosesWithTheirHeadings) {
  gpmppi_msgs::msg::Plan p;
  p.count(2);
  p.poses()[0].x(1);
  p.poses()[1].x(2);
  p.poses()[1].yaw(static_cast<float>(M_PI / 2));
  nav_msgs::msg::Path path;
  to_path(p, "odom", path);
  ASSERT_EQ(path.poses().size(), 2u);
  EXPECT_DOUBLE_EQ(path.poses()[1].pose().position().x(), 2.0);
  EXPECT_NEAR(yaw_of(path.poses()[1].pose().orientation()), M_PI / 2, 1e-6);
  EXPECT_EQ(path.poses()[1].header().frame_id(), "odom");
}

TEST(Ros2Conversions, APoseIsInterpolatedAtAStampAndRefusedAcrossAGap) {
  PoseHistory h;
  h.add({1'000'000'000, 0, 0, M_PI - 0.1});
  h.add({1'100'000'000, 1, 2, -M_PI + 0.1});  // across the ±pi seam
  auto p = h.at(1'050'000'000, 50'000'000);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x, 0.5, 1e-12);
  EXPECT_NEAR(p->y, 1.0, 1e-12);
  EXPECT_NEAR(std::remainder(p->yaw - M_PI, 2 * M_PI), 0.0, 1e-9);
  EXPECT_TRUE(h.at(1'140'000'000, 50'000'000));   // 40 ms after the last: the last
  EXPECT_FALSE(h.at(1'200'000'000, 50'000'000));  // 100 ms after: none
  h.add({2'000'000'000, 5, 5, 0});                // 0.9 s without odometry
  EXPECT_FALSE(h.at(1'500'000'000, 50'000'000));
  h.add({500'000'000, 9, 9, 0});  // older than the last: a restart
  p = h.at(500'000'000, 1);
  ASSERT_TRUE(p);
  EXPECT_DOUBLE_EQ(p->x, 9);
}

TEST(Ros2Conversions, TheSensorPoseIsTheBasePoseWithTheMount) {
  const std::vector<Point> points{{1, 2, 3, 4}};
  builtin_interfaces::msg::Time stamp;
  stamp.sec(3);
  auto cloud = std::make_unique<gpmppi_msgs::msg::PointCloud>();
  to_internal(points, {0, 1, 2, M_PI / 2}, {0.5, 0, 0.4, 0}, stamp, 7, *cloud);
  EXPECT_EQ(cloud->count(), 1u);
  EXPECT_EQ(cloud->seq(), 7u);
  EXPECT_NEAR(cloud->sensor_pose().x(), 1.0, 1e-6);  // 0.5 m ahead of a base facing +y
  EXPECT_NEAR(cloud->sensor_pose().y(), 2.5, 1e-6);
  EXPECT_NEAR(cloud->sensor_pose().z(), 0.4, 1e-6);
  EXPECT_NEAR(cloud->sensor_pose().qz(), std::sin(M_PI / 4), 1e-6);
  EXPECT_FLOAT_EQ(cloud->points()[0].intensity(), 4.0f);
}

TEST(Ros2Conversions, StaticTransformsChainToTheBaseAndATiltIsTakenOutOfTheHeading) {
  StaticTransforms tf;
  Rigid mast;  // base_link <- mast: 0.2 m ahead, turned 90 degrees left
  mast.t[0] = 0.2;
  mast.q[2] = std::sin(M_PI / 4);
  mast.q[3] = std::cos(M_PI / 4);
  Rigid lidar;       // mast <- lidar: 0.1 m ahead of the mast (so to the base's left), 0.5 m up,
  lidar.t[0] = 0.1;  // pitched down by 0.2 rad about its y axis
  lidar.t[2] = 0.5;
  lidar.q[1] = std::sin(0.1);
  lidar.q[3] = std::cos(0.1);
  tf.add("base_link", "mast", mast);
  tf.add("mast", "lidar", lidar);
  EXPECT_FALSE(tf.lookup("base_link", "camera"));
  const auto r = tf.lookup("base_link", "lidar");
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->t[0], 0.2, 1e-12);
  EXPECT_NEAR(r->t[1], 0.1, 1e-12);
  EXPECT_NEAR(r->t[2], 0.5, 1e-12);
  const Mount m = mount_from(*r);
  EXPECT_NEAR(m.yaw, M_PI / 2, 1e-12);
  EXPECT_TRUE(m.tilted);
  // A point 1 m along the lidar's x axis: 0.2 rad below level, ahead of the lidar's heading.
  std::vector<Point> p{{1, 0, 0, 0}};
  builtin_interfaces::msg::Time stamp;
  auto cloud = std::make_unique<gpmppi_msgs::msg::PointCloud>();
  to_internal(p, {0, 0, 0, 0}, m, stamp, 0, *cloud);
  EXPECT_NEAR(cloud->points()[0].x(), std::cos(0.2), 1e-6);
  EXPECT_NEAR(cloud->points()[0].y(), 0.0, 1e-6);
  EXPECT_NEAR(cloud->points()[0].z(), -std::sin(0.2), 1e-6);
  EXPECT_FALSE(mount_from(mast).tilted);
  EXPECT_TRUE(tf.lookup("base_link", "base_link"));
}

TEST(Ros2Conversions, OdometryBecomesTheStacksOdometry) {
  nav_msgs::msg::Odometry m;
  m.header().stamp().sec(4);
  m.pose().pose().position().x(1.5);
  m.pose().pose().orientation().z(std::sin(0.25));
  m.pose().pose().orientation().w(std::cos(0.25));
  m.twist().twist().linear().x(0.8);
  m.twist().twist().angular().z(-0.3);
  gpmppi_msgs::msg::Odometry out;
  ASSERT_FALSE(to_internal(m, out));
  EXPECT_FLOAT_EQ(out.x(), 1.5f);
  EXPECT_NEAR(out.yaw(), 0.5, 1e-6);
  EXPECT_FLOAT_EQ(out.linear_velocity(), 0.8f);
  EXPECT_FLOAT_EQ(out.angular_velocity(), -0.3f);
  m.pose().pose().position().y(NAN);
  EXPECT_TRUE(to_internal(m, out));
}

TEST(Ros2Conversions, ATfBasePoseBecomesTheStacksOdometryWithVelocitiesSinceTheLast) {
  geometry_msgs::msg::TransformStamped t;
  t.header().stamp().sec(2);
  t.header().stamp().nanosec(100'000'000);
  t.transform().translation().x(1.2);
  t.transform().translation().y(0.5);
  t.transform().rotation().z(std::sin(0.1));
  t.transform().rotation().w(std::cos(0.1));
  PoseSample pose;
  ASSERT_FALSE(to_pose(t, pose));
  EXPECT_EQ(pose.stamp_ns, 2'100'000'000);
  EXPECT_NEAR(pose.yaw, 0.2, 1e-12);
  // 0.1 s before: 0.1 m behind along the heading and turned 0.05 rad less.
  const PoseSample before{2'000'000'000, 1.2 - 0.1 * std::cos(0.2), 0.5 - 0.1 * std::sin(0.2),
                          0.15};
  gpmppi_msgs::msg::Odometry out;
  to_internal(pose, before, out);
  EXPECT_EQ(out.stamp().sec(), 2);
  EXPECT_EQ(out.stamp().nanosec(), 100'000'000u);
  EXPECT_FLOAT_EQ(out.x(), 1.2f);
  EXPECT_NEAR(out.linear_velocity(), 1.0, 1e-5);
  EXPECT_NEAR(out.angular_velocity(), 0.5, 1e-5);
  to_internal(pose, std::nullopt, out);  // the first: at rest
  EXPECT_EQ(out.linear_velocity(), 0.0f);
  t.transform().translation().x(INFINITY);
  EXPECT_TRUE(to_pose(t, pose));
}

TEST(Ros2Conversions, TheMarkersShowTheCandidatesTheSubgoalTheTargetAndTheMode) {
  namespace k = gpmppi_msgs::msg::Subgoal_Constants;
  namespace v = visualization_msgs::msg::Marker_Constants;
  gpmppi_msgs::msg::Subgoal sub;
  sub.stamp().sec(3);
  sub.status(k::FRONTIER);
  sub.candidate_count(2);
  sub.candidates()[0].x(1);
  sub.candidates()[1].x(2);
  sub.candidates()[1].y(-1);
  sub.x(2);
  sub.y(-1);
  gpmppi_msgs::msg::Plan plan;
  plan.count(1);
  plan.mode(gpmppi_msgs::msg::Plan_Constants::RM);
  plan.target_x(2);
  plan.target_y(-1);
  plan.poses()[0].x(0.5);
  visualization_msgs::msg::MarkerArray out;
  to_markers(sub, marks_of(plan), "odom", out);
  ASSERT_EQ(out.markers().size(), 4u);
  const auto& candidates = out.markers()[0];
  EXPECT_EQ(candidates.ns(), "gpmppi/candidates");
  EXPECT_EQ(candidates.type(), v::SPHERE_LIST);
  EXPECT_EQ(candidates.header().frame_id(), "odom");
  EXPECT_EQ(candidates.header().stamp().sec(), 3);
  ASSERT_EQ(candidates.points().size(), 2u);
  EXPECT_EQ(candidates.points()[1].y(), -1);
  EXPECT_EQ(out.markers()[1].action(), v::ADD);
  EXPECT_EQ(out.markers()[1].pose().position().x(), 2);
  EXPECT_EQ(out.markers()[2].pose().position().y(), -1);  // the target
  EXPECT_EQ(out.markers()[3].text(), "GP-MPPI recovery mode");
  EXPECT_EQ(out.markers()[3].pose().position().x(), 0.5);  // above the robot
  for (const auto& m : out.markers()) EXPECT_EQ(m.pose().orientation().w(), 1) << m.ns();
  // No subgoal and no plan: the markers are deleted, not left stale.
  sub.status(k::NO_FRONTIER);
  sub.candidate_count(0);
  to_markers(sub, std::nullopt, "odom", out);
  ASSERT_EQ(out.markers().size(), 4u);
  for (const auto& m : out.markers()) EXPECT_EQ(m.action(), v::DELETE) << m.ns();
}

}  // namespace
}  // namespace gpmppi::ros2_bridge
