// Every plain message type has the same layout in C++ as in CDR (no hidden padding), is 4-byte
// aligned so a loan is usable at 4 mod 8, and carries its ROS 2 DDS type name.
#include <gtest/gtest.h>

#include "runtime/dds/message_types.hpp"
#include "runtime/dds/topics.hpp"

namespace gpmppi::runtime {
namespace {

template <class T>
void expect_plain(const std::string& dds_name, std::size_t bytes) {
  SCOPED_TRACE(dds_name);
  EXPECT_EQ(sizeof(T), bytes);
  EXPECT_EQ(T::getMaxCdrSerializedSize(), sizeof(T));
  EXPECT_LE(alignof(T), 4u);
  eprosima::fastdds::dds::TypeSupport type;
  EXPECT_NO_THROW(type = make_type_support<T>());
  EXPECT_EQ(type.get_type_name(), dds_name);
  EXPECT_TRUE(type->is_plain());
  EXPECT_TRUE(type->is_bounded());
}

TEST(MessageLayout, OurTypesArePlainWithRos2Names) {
  expect_plain<gpmppi_msgs::msg::PointCloud>("gpmppi_msgs::msg::dds_::PointCloud_",
                                             8 + 4 + 4 + 28 + 65536 * 16);
  expect_plain<gpmppi_msgs::msg::Odometry>("gpmppi_msgs::msg::dds_::Odometry_", 8 + 5 * 4);
  expect_plain<gpmppi_msgs::msg::Goal>("gpmppi_msgs::msg::dds_::Goal_", 8 + 4 + 3 * 4);
  expect_plain<gpmppi_msgs::msg::Costmap>("gpmppi_msgs::msg::dds_::Costmap_",
                                          16 + 5 * 4 + 512 * 512 + 4 + 16 * 6 * 4);
  expect_plain<gpmppi_msgs::msg::Subgoal>("gpmppi_msgs::msg::dds_::Subgoal_", 16 + 5 * 4 + 64 * 16);
  expect_plain<gpmppi_msgs::msg::Plan>("gpmppi_msgs::msg::dds_::Plan_",
                                       16 + 5 * 4 + 512 * 12 + 2 * 4 + 2048 * 12 + 2 * 7 * 4);
  expect_plain<gpmppi_msgs::msg::Surface>("gpmppi_msgs::msg::dds_::Surface_",
                                          16 + 8 * 4 + 2 * 2048 * 4 + 64 * 16);
  expect_plain<gpmppi_msgs::msg::Clock>("gpmppi_msgs::msg::dds_::Clock_", 8 + 8);
  expect_plain<gpmppi_msgs::msg::Diagnostics>("gpmppi_msgs::msg::dds_::Diagnostics_",
                                              8 + 32 + 5 * 4 + 32);  // name, counters, state
  expect_plain<gpmppi_msgs::msg::Episode>("gpmppi_msgs::msg::dds_::Episode_", 8 + 5 * 4);
}

TEST(MessageLayout, TwistIsTheRos2Type) {
  auto type = make_type_support<geometry_msgs::msg::Twist>();
  EXPECT_EQ(type.get_type_name(), "geometry_msgs::msg::dds_::Twist_");
  EXPECT_EQ(sizeof(geometry_msgs::msg::Twist), 48u);
  EXPECT_EQ(geometry_msgs::msg::Twist::getMaxCdrSerializedSize(), 48u);
}

TEST(MessageLayout, Ros2StandardTypesCarryRos2Names) {
  EXPECT_EQ(make_type_support<sensor_msgs::msg::PointCloud2>().get_type_name(),
            "sensor_msgs::msg::dds_::PointCloud2_");
  EXPECT_EQ(make_type_support<nav_msgs::msg::Odometry>().get_type_name(),
            "nav_msgs::msg::dds_::Odometry_");
  EXPECT_EQ(make_type_support<nav_msgs::msg::OccupancyGrid>().get_type_name(),
            "nav_msgs::msg::dds_::OccupancyGrid_");
  EXPECT_EQ(make_type_support<geometry_msgs::msg::PoseStamped>().get_type_name(),
            "geometry_msgs::msg::dds_::PoseStamped_");
  EXPECT_FALSE(make_type_support<sensor_msgs::msg::PointCloud2>()->is_plain());
}

TEST(MessageLayout, TopicsAreDefinedOnceWithRos2Names) {
  int n = 0;
  for_each_topic([&](const auto& spec) {
    ++n;
    EXPECT_EQ(spec.name.substr(0, 3), "rt/");
  });
  EXPECT_EQ(n, 12);
  EXPECT_EQ(topics::kCmdVel.name, "rt/cmd_vel");
  EXPECT_EQ(topics::kGoal.qos, QosProfile::kLatched);
  EXPECT_EQ(topics::kEpisode.qos, QosProfile::kLatched);  // a late recorder still gets the end
}

}  // namespace
}  // namespace gpmppi::runtime
