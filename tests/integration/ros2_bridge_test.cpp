// The ROS 2 edge over DDS: a "robot" participant publishes standard PointCloud2 (best effort, on
// a remapped name), Odometry (reliable) and PoseStamped (volatile, as RViz's goal tool), and reads
// OccupancyGrid and Path back with ROS 2's default subscription QoS; or the base pose on /tf.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "process.hpp"
#include "ros2_bridge/bridge_component.hpp"
#include "runtime/component/worker.hpp"
#include "runtime/dds/reader.hpp"
#include "runtime/dds/writer.hpp"

namespace gpmppi::ros2_bridge {
namespace {

namespace rt = gpmppi::runtime;
using namespace std::chrono_literals;

rt::RuntimeOptions options(int domain, const char* name) {
  rt::RuntimeOptions o;
  o.domain_id = domain;
  o.name = name;
  return o;
}

sensor_msgs::msg::PointCloud2 cloud(std::int32_t sec, std::uint32_t nanosec) {
  sensor_msgs::msg::PointCloud2 m;
  m.header().stamp().sec(sec);
  m.header().stamp().nanosec(nanosec);
  m.header().frame_id("velodyne");
  m.height(1);
  m.width(2);
  std::vector<sensor_msgs::msg::PointField> fields(3);
  const char* names[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    fields[k].name(names[k]);
    fields[k].offset(4 * k);
    fields[k].datatype(7);
    fields[k].count(1);
  }
  m.fields(fields);
  m.point_step(12);
  m.row_step(24);
  const float xyz[6] = {2.0f, 0.5f, 0.1f, -1.0f, 3.0f, 0.2f};
  m.data().resize(24);
  std::memcpy(m.data().data(), xyz, 24);
  m.is_dense(true);
  return m;
}

nav_msgs::msg::Odometry odometry(std::int32_t sec, std::uint32_t nanosec, double x) {
  nav_msgs::msg::Odometry m;
  m.header().stamp().sec(sec);
  m.header().stamp().nanosec(nanosec);
  m.header().frame_id("odom");
  m.child_frame_id("base_link");
  m.pose().pose().position().x(x);
  m.pose().pose().orientation().w(1);
  m.twist().twist().linear().x(1.0);
  return m;
}

// Polls until pred() or 10 s.
template <class Pred>
bool within(rt::Wakeup& wake, Pred pred) {
  for (int i = 0; i < 100; ++i) {
    if (pred()) return true;
    wake.wait_for(100ms);
  }
  return pred();
}

// Waits (10 s at most) for a message on reader, and checks the first with check.
template <class T, class Check>
bool takes_one(rt::Wakeup& wake, rt::Reader<T>& reader, Check check) {
  bool got = false;
  return within(wake, [&] {
    reader.take([&](const T& m, const rt::SampleMeta&) {
      if (!got) check(m);
      got = true;
    });
    return got;
  });
}

TEST(Ros2Bridge, StandardTopicsInAndOutWithRos2QosAndARemappedCloud) {
  constexpr int kDomain = 191;
  rt::Runtime stack(options(kDomain, "stack"));
  rt::Runtime robot(options(kDomain, "robot"));
  rt::Wakeup wake;
  rt::Reader<gpmppi_msgs::msg::PointCloud> points(stack, rt::topics::kPoints, wake.waker());
  rt::Reader<gpmppi_msgs::msg::Odometry> odom(stack, rt::topics::kOdom, wake.waker(), 10);
  rt::Reader<gpmppi_msgs::msg::Goal> goal(stack, rt::topics::kGoal, wake.waker());
  rt::Writer<gpmppi_msgs::msg::Costmap> costmap(stack, rt::topics::kCostmap);
  rt::Writer<gpmppi_msgs::msg::Plan> plan(stack, rt::topics::kPlan);
  rt::Writer<gpmppi_msgs::msg::Subgoal> subgoal(stack, rt::topics::kSubgoal);
  rt::Writer<gpmppi_msgs::msg::Clock> sim_clock(stack, rt::topics::kClock);

  rt::Writer<sensor_msgs::msg::PointCloud2> lidar(
      robot, {"rt/lidar/points", rt::QosProfile::kSensorData});  // best effort
  rt::Writer<nav_msgs::msg::Odometry> base(robot, {"rt/odom", rt::QosProfile::kStream});
  rt::Writer<geometry_msgs::msg::PoseStamped> rviz(robot,
                                                   {"rt/goal_pose", rt::QosProfile::kCommand});
  rt::Writer<tf2_msgs::msg::TFMessage> tf_static(robot, {"rt/tf_static", rt::QosProfile::kLatched});
  rt::Reader<nav_msgs::msg::OccupancyGrid> grid(
      robot, {"rt/gpmppi/costmap_grid", rt::QosProfile::kCommand}, wake.waker());
  rt::Reader<nav_msgs::msg::Path> path(robot, {"rt/gpmppi/path", rt::QosProfile::kCommand},
                                       wake.waker());
  rt::Reader<visualization_msgs::msg::MarkerArray> markers(
      robot, {"rt/gpmppi/markers", rt::QosProfile::kCommand}, wake.waker());
  rt::Reader<rosgraph_msgs::msg::Clock> clock(robot, {"rt/clock", rt::QosProfile::kSensorData},
                                              wake.waker());
  EXPECT_EQ(rt::make_type_support<nav_msgs::msg::Path>().get_type_name(),
            "nav_msgs::msg::dds_::Path_");
  EXPECT_EQ(rt::make_type_support<rosgraph_msgs::msg::Clock>().get_type_name(),
            "rosgraph_msgs::msg::dds_::Clock_");
  EXPECT_EQ(rt::make_type_support<visualization_msgs::msg::MarkerArray>().get_type_name(),
            "visualization_msgs::msg::dds_::MarkerArray_");

  rt::Context context{stack, rt::Mode::kRealtime, "test", "", {{"points", "/lidar/points"}}};
  BridgeComponent::Params p;
  p.sensor_x = 0.5;
  auto bridge = BridgeComponent::make(context, p);
  // The LiDAR on a mast: base_link <- mast (0.3 m ahead) <- velodyne (0.5 m up); as
  // robot_state_publisher latches it, before the bridge starts.
  tf2_msgs::msg::TFMessage tf;
  tf.transforms().resize(2);
  tf.transforms()[0].header().frame_id("base_link");
  tf.transforms()[0].child_frame_id("mast");
  tf.transforms()[0].transform().translation().x(0.3);
  tf.transforms()[0].transform().rotation().w(1);
  tf.transforms()[1].header().frame_id("mast");
  tf.transforms()[1].child_frame_id("velodyne");
  tf.transforms()[1].transform().translation().z(0.5);
  tf.transforms()[1].transform().rotation().w(1);
  tf_static.write(tf);
  ::testing::internal::CaptureStderr();
  bridge->start();
  ASSERT_TRUE(tf_static.wait_for_readers(1, 10s));
  ASSERT_TRUE(lidar.wait_for_readers(1, 10s));
  ASSERT_TRUE(base.wait_for_readers(1, 10s));
  ASSERT_TRUE(rviz.wait_for_readers(1, 10s));
  ASSERT_TRUE(costmap.wait_for_readers(1, 10s));
  ASSERT_TRUE(grid.wait_for_writers(1, 10s));
  // The bridge reads odometry best effort, as a driver's sensor data, and the robot's writer
  // seeing the bridge's reader does not mean the reader has seen the writer: what comes between is
  // lost (under a loaded ctest -j2, the pair below once was). Earlier odometry until one arrives.
  ASSERT_TRUE(within(wake, [&, k = 0u]() mutable {
    base.write(odometry(0, 5'000'000 * ++k, 0.0));
    bool arrived = false;
    odom.take([&](const gpmppi_msgs::msg::Odometry&, const rt::SampleMeta&) { arrived = true; });
    return arrived;
  }));

  // Odometry at 1.0 s (x = 1) and 1.1 s (x = 2); the cloud at 1.05 s sits between them.
  base.write(odometry(1, 0, 1.0));
  base.write(odometry(1, 100'000'000, 2.0));
  int odoms = 0;
  ASSERT_TRUE(within(wake, [&] {
    odom.take([&](const gpmppi_msgs::msg::Odometry& m, const rt::SampleMeta&) {
      if (m.x() < 0.5) return;  // a late probe
      ++odoms;
      EXPECT_FLOAT_EQ(m.linear_velocity(), 1.0f);
    });
    return odoms == 2;
  }));
  lidar.write(cloud(1, 50'000'000));
  ASSERT_TRUE(takes_one(wake, points, [&](const gpmppi_msgs::msg::PointCloud& m) {
    EXPECT_EQ(m.count(), 2u);
    EXPECT_EQ(m.stamp().nanosec(), 50'000'000u);
    EXPECT_NEAR(m.sensor_pose().x(), 1.5 + 0.3, 1e-5);  // interpolated base + tf mount
    EXPECT_NEAR(m.sensor_pose().z(), 0.5, 1e-6);
    EXPECT_FLOAT_EQ(m.points()[1].y(), 3.0f);
  }));
  lidar.write(cloud(9, 0));  // no odometry near 9 s: dropped and said so

  geometry_msgs::msg::PoseStamped g;
  g.header().frame_id("odom");
  g.pose().position().x(4.0);
  g.pose().position().y(-2.0);
  g.pose().orientation().z(1.0);  // yaw pi
  rviz.write(g);
  ASSERT_TRUE(takes_one(wake, goal, [&](const gpmppi_msgs::msg::Goal& m) {
    EXPECT_FLOAT_EQ(m.x(), 4.0f);
    EXPECT_FLOAT_EQ(m.y(), -2.0f);
    EXPECT_NEAR(std::abs(m.yaw()), M_PI, 1e-6);
    EXPECT_EQ(m.id(), 1u);
  }));

  costmap.publish([](gpmppi_msgs::msg::Costmap& c) {
    c.resolution(0.05f);
    c.origin_x(-1.0f);
    c.width(2);
    c.height(2);
    c.cells()[1] = 254;
    c.cells()[2] = 255;
  });
  ASSERT_TRUE(takes_one(wake, grid, [&](const nav_msgs::msg::OccupancyGrid& m) {
    EXPECT_EQ(m.header().frame_id(), "odom");
    EXPECT_DOUBLE_EQ(m.info().origin().position().x(), -1.0);
    EXPECT_EQ(m.data(), (std::vector<std::int8_t>{0, 100, -1, 0}));
  }));
  ASSERT_TRUE(plan.wait_for_readers(1, 10s));
  plan.publish([](gpmppi_msgs::msg::Plan& m) {
    m.count(3);
    m.poses()[2].x(0.3f);
  });
  ASSERT_TRUE(takes_one(wake, path, [&](const nav_msgs::msg::Path& m) {
    ASSERT_EQ(m.poses().size(), 3u);
    EXPECT_NEAR(m.poses()[2].pose().position().x(), 0.3, 1e-6);
  }));
  ASSERT_TRUE(subgoal.wait_for_readers(1, 10s));
  ASSERT_TRUE(markers.wait_for_writers(1, 10s));
  subgoal.publish([](gpmppi_msgs::msg::Subgoal& m) {
    m.status(gpmppi_msgs::msg::Subgoal_Constants::FRONTIER);
    m.x(1.5f);
    m.candidate_count(1);
    m.candidates()[0].x(1.5f);
  });
  ASSERT_TRUE(takes_one(wake, markers, [&](const visualization_msgs::msg::MarkerArray& m) {
    ASSERT_EQ(m.markers().size(), 4u);
    EXPECT_EQ(m.markers()[1].ns(), "gpmppi/subgoal");
    EXPECT_DOUBLE_EQ(m.markers()[1].pose().position().x(), 1.5);
    EXPECT_EQ(m.markers()[3].text(), "direct");  // the plan above: mode 0
  }));
  ASSERT_TRUE(sim_clock.wait_for_readers(1, 10s));
  ASSERT_TRUE(clock.wait_for_writers(1, 10s));
  sim_clock.publish([](gpmppi_msgs::msg::Clock& c) {
    c.stamp().sec(42);
    c.stamp().nanosec(7);
  });
  ASSERT_TRUE(takes_one(wake, clock, [&](const rosgraph_msgs::msg::Clock& m) {
    EXPECT_EQ(m.clock().sec(), 42);
    EXPECT_EQ(m.clock().nanosec(), 7u);
  }));
  bridge->stop();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(
      err.find("ros2_bridge: clouds in frame 'velodyne' placed with rt/tf_static base_link <- "
               "velodyne: (0.300, 0.000, 0.500) m"),
      std::string::npos)
      << err;
  EXPECT_NE(err.find("ros2_bridge: rt/lidar/points: no base pose on rt/odom within"),
            std::string::npos)
      << err;
}

// Sends this process's stderr to a file that can be read while it is written to (gtest's capture
// can be read only once it has ended).
class StderrToFile {
 public:
  explicit StderrToFile(std::filesystem::path path) : path_(std::move(path)) {
    std::fflush(stderr);
    saved_ = dup(STDERR_FILENO);
    const int fd = open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDERR_FILENO);
    close(fd);
  }
  ~StderrToFile() {
    std::fflush(stderr);
    dup2(saved_, STDERR_FILENO);
    close(saved_);
    std::filesystem::remove_all(path_.parent_path());
  }
  std::string text() const { return testing::read_file(path_); }

 private:
  std::filesystem::path path_;
  int saved_ = -1;
};

geometry_msgs::msg::TransformStamped transform(const char* parent, const char* child,
                                               std::uint32_t nanosec, double x) {
  geometry_msgs::msg::TransformStamped t;
  t.header().stamp().sec(1);
  t.header().stamp().nanosec(nanosec);
  t.header().frame_id(parent);
  t.child_frame_id(child);
  t.transform().translation().x(x);
  t.transform().rotation().w(1);
  return t;
}

TEST(Ros2Bridge, WithPoseSourceTfTheCloudIsPlacedByOdomToBaseLinkOnTf) {
  constexpr int kDomain = 195;
  rt::Runtime stack(options(kDomain, "stack"));
  rt::Runtime robot(options(kDomain, "robot"));
  rt::Wakeup wake;
  rt::Reader<gpmppi_msgs::msg::PointCloud> points(stack, rt::topics::kPoints, wake.waker());
  rt::Reader<gpmppi_msgs::msg::Odometry> odom(stack, rt::topics::kOdom, wake.waker(), 10);
  rt::Writer<sensor_msgs::msg::PointCloud2> lidar(
      robot, {"rt/velodyne_points", rt::QosProfile::kSensorData});
  // As tf2's TransformBroadcaster: reliable, volatile.
  rt::Writer<tf2_msgs::msg::TFMessage> tf(robot, {"rt/tf", rt::QosProfile::kStream});
  rt::Context context{stack, rt::Mode::kRealtime, "test", ""};
  BridgeComponent::Params p;
  p.pose_source = BridgeComponent::Params::PoseSource::kTf;
  p.sensor_x = 0.5;
  auto bridge = BridgeComponent::make(context, p);
  StderrToFile err(testing::test_dir("gpmppi_bridge_tf") / "stderr.txt");
  bridge->start();
  ASSERT_TRUE(tf.wait_for_readers(1, 10s));
  ASSERT_TRUE(lidar.wait_for_readers(1, 10s));
  ASSERT_TRUE(points.wait_for_writers(1, 10s));
  ASSERT_TRUE(odom.wait_for_writers(1, 10s));  // else the first odometry can go to no one
  // odom <- base_link at 1.0 s (x = 1) and 1.1 s (x = 2), each beside a wheel's transform.
  for (const auto& [ns, x] : {std::pair{0u, 1.0}, std::pair{100'000'000u, 2.0}}) {
    tf2_msgs::msg::TFMessage m;
    m.transforms({transform("base_link", "wheel", ns, 7.0), transform("odom", "base_link", ns, x)});
    tf.write(m);
  }
  int odoms = 0;
  ASSERT_TRUE(within(wake, [&] {
    odom.take([&](const gpmppi_msgs::msg::Odometry& m, const rt::SampleMeta&) {
      EXPECT_FLOAT_EQ(m.x(), odoms == 0 ? 1.0f : 2.0f);
      EXPECT_NEAR(m.linear_velocity(), odoms == 0 ? 0.0 : 10.0, 1e-4);
      ++odoms;
    });
    return odoms == 2;
  }));
  lidar.write(cloud(1, 50'000'000));
  ASSERT_TRUE(takes_one(wake, points, [&](const gpmppi_msgs::msg::PointCloud& m) {
    EXPECT_NEAR(m.sensor_pose().x(), 1.5 + 0.5, 1e-5);  // interpolated base + sensor_x
  }));
  lidar.write(cloud(9, 0));  // no transform near 9 s: dropped and said so
  const std::string said =
      "ros2_bridge: rt/velodyne_points: no base pose on rt/tf (odom <- base_link) within";
  EXPECT_TRUE(
      gpmppi::testing::eventually([&] { return err.text().find(said) != std::string::npos; }, 10s))
      << err.text();
  bridge->stop();
}

// A robot whose LiDAR driver is up but silent, with no odometry and no goal yet: the bridge names
// what it waits for, by the configured names and their ROS 2 types, then that the clouds came.
TEST(Ros2Bridge, SaysWhatItsInputsLackByTheirRosNames) {
  constexpr int kDomain = 179;
  rt::Runtime stack(options(kDomain, "stack"));
  rt::Runtime robot(options(kDomain, "robot"));
  rt::Writer<sensor_msgs::msg::PointCloud2> lidar(
      robot, {"rt/velodyne_points", rt::QosProfile::kSensorData});
  rt::Context context{stack, rt::Mode::kRealtime, "test", ""};
  auto bridge = BridgeComponent::make(context, BridgeComponent::Params{});
  StderrToFile err(testing::test_dir("gpmppi_bridge_watch") / "stderr.txt");
  bridge->start();
  ASSERT_TRUE(lidar.wait_for_readers(1, 10s));
  const std::string waiting =
      "ros2_bridge: waiting for /velodyne_points (sensor_msgs/msg/PointCloud2): 1 publisher, no "
      "data yet; /odom (nav_msgs/msg/Odometry): no publisher; /goal_pose "
      "(geometry_msgs/msg/PoseStamped): no publisher\n";
  EXPECT_TRUE(
      testing::eventually([&] { return err.text().find(waiting) != std::string::npos; }, 15s))
      << err.text();
  bridge->stop();
}

TEST(Ros2Bridge, AQosMismatchIsNamedOnBothSides) {
  constexpr int kDomain = 192;
  rt::Runtime stack(options(kDomain, "stack"));
  rt::Runtime robot(options(kDomain, "robot"));
  ::testing::internal::CaptureStderr();
  // The stack's goal reader is reliable and transient-local; a best-effort writer cannot feed it.
  rt::Reader<gpmppi_msgs::msg::Goal> goal(stack, rt::topics::kGoal);
  rt::Writer<gpmppi_msgs::msg::Goal> wrong(robot, {"rt/gpmppi/goal", rt::QosProfile::kSensorData});
  const bool both = gpmppi::testing::eventually(
      [&] { return goal.incompatible_writers() > 0 && wrong.incompatible_readers() > 0; }, 10s);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_TRUE(both) << err;
  EXPECT_NE(err.find("gpmppi: the reader on rt/gpmppi/goal cannot match a writer: incompatible "
                     "QoS, reliability"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("gpmppi: the writer on rt/gpmppi/goal cannot match a reader: incompatible "
                     "QoS, reliability"),
            std::string::npos)
      << err;
  EXPECT_EQ(goal.matched_writers(), 0);
}

TEST(Ros2Bridge, OneTopicNameCarriesOneTypeInAProcess) {
  rt::Runtime runtime(options(193, "types"));
  rt::Writer<geometry_msgs::msg::Twist> twist(runtime, rt::topics::kCmdVel);
  try {
    rt::Writer<geometry_msgs::msg::TwistStamped> stamped(
        runtime, {rt::topics::kCmdVel.name, rt::topics::kCmdVel.qos});
    ADD_FAILURE() << "a second type on rt/cmd_vel was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "topic rt/cmd_vel carries geometry_msgs::msg::dds_::Twist_ in this process, not "
                 "geometry_msgs::msg::dds_::TwistStamped_");
  }
}

}  // namespace
}  // namespace gpmppi::ros2_bridge
