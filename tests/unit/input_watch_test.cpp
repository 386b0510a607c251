#include "runtime/component/input_watch.hpp"

#include <gtest/gtest.h>

namespace gpmppi::runtime {
namespace {

using namespace std::chrono_literals;
using Clock = InputWatch::Clock;

TEST(InputWatch, NamesWhatIsMissingOnceAfterTheGraceAndAgainWhenItChanges) {
  InputWatch watch(5s);
  const Clock::time_point t0{};
  InputStatus cloud{"/velodyne_points", "sensor_msgs/msg/PointCloud2", 0, 0, 0, "", false};
  InputStatus goal{"/goal_pose", "geometry_msgs/msg/PoseStamped", 0, 0, 0, "", true};
  EXPECT_EQ(watch.update(t0, {cloud, goal}), "");  // within the grace
  EXPECT_EQ(watch.update(t0 + 5s, {cloud, goal}),
            "waiting for /velodyne_points (sensor_msgs/msg/PointCloud2): no publisher; "
            "/goal_pose (geometry_msgs/msg/PoseStamped): no publisher");
  EXPECT_EQ(watch.update(t0 + 6s, {cloud, goal}), "");  // said already
  cloud.writers = 1;
  EXPECT_EQ(watch.update(t0 + 7s, {cloud, goal}),
            "waiting for /velodyne_points (sensor_msgs/msg/PointCloud2): 1 publisher, no data "
            "yet; /goal_pose (geometry_msgs/msg/PoseStamped): no publisher");
  // Clouds arrive and are refused (none was ever accepted: said at once); a goal arrives once,
  // which is all it needs.
  goal.writers = 1;
  goal.received = 1;
  for (int k = 1; k <= 6; ++k) {
    cloud.received = cloud.refused = static_cast<std::uint64_t>(k);
    cloud.refusal = "no base pose on /odom near its stamp";
    const std::string line = watch.update(t0 + 7s + k * 1s, {cloud, goal});
    EXPECT_EQ(line, k != 1 ? ""
                           : "waiting for /velodyne_points (sensor_msgs/msg/PointCloud2): data "
                             "refused: no base pose on /odom near its stamp")
        << k;
  }
  cloud.received = 7;  // one accepted
  EXPECT_EQ(watch.update(t0 + 14s, {cloud, goal}), "every input has data");
}

TEST(InputWatch, ARunningStackSaysNothing) {
  InputWatch watch(5s);
  InputStatus cloud{"/velodyne_points", "sensor_msgs/msg/PointCloud2", 1, 0, 0, "", false};
  for (int k = 0; k < 20; ++k) {
    cloud.received = static_cast<std::uint64_t>(k);
    EXPECT_EQ(watch.update(Clock::time_point{} + k * 1s, {cloud}), "") << k;
  }
}

TEST(InputWatch, RosNames) {
  EXPECT_EQ(ros_topic_name("rt/velodyne_points"), "/velodyne_points");
  EXPECT_EQ(ros_topic_name("rt/gpmppi/goal"), "/gpmppi/goal");
  EXPECT_EQ(ros_type_name("sensor_msgs::msg::dds_::PointCloud2_"), "sensor_msgs/msg/PointCloud2");
  EXPECT_EQ(ros_type_name("geometry_msgs::msg::dds_::PoseStamped_"),
            "geometry_msgs/msg/PoseStamped");
}

}  // namespace
}  // namespace gpmppi::runtime
