// The costmap component over DDS in one process: a cloud in, a costmap out with the cloud's stamp
// as source_stamp; a cloud with a bad pose or count is refused whole and the component goes on.
#include "costmap/costmap_component.hpp"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <filesystem>

#include "process.hpp"
#include "runtime/component/worker.hpp"
#include "runtime/dds/reader.hpp"
#include "runtime/dds/writer.hpp"
#include "sim/lidar.hpp"

namespace gpmppi::costmap {
namespace {

namespace rt = gpmppi::runtime;
using namespace std::chrono_literals;

struct Harness {
  explicit Harness(int domain)
      : runtime([&] {
          rt::RuntimeOptions o;
          o.domain_id = domain;
          o.name = "costmap_test";
          return o;
        }()),
        points(runtime, rt::topics::kPoints),
        costmap(runtime, rt::topics::kCostmap, wakeup.waker()) {}

  // Publishes a scan of a box 2.5 m ahead, taken at (x, 0) heading +x, stamped at `sec`.
  void publish(std::int32_t sec, float pose_x, std::uint32_t count_override = 0) {
    sim::World w;
    w.boxes.push_back({"box", 2.5, 0, 0.5, 0, 0.4, 0.4, 1.0});
    const sim::Scene scene(w);
    sim::Lidar lidar(sim::LidarParams{}, 1);
    std::vector<sim::LidarPoint> cloud;
    lidar.scan(scene, 0, 0, 0, 0, cloud);
    points.publish([&](gpmppi_msgs::msg::PointCloud& c) {
      c.stamp().sec(sec);
      c.stamp().nanosec(0);
      c.seq(static_cast<std::uint32_t>(sec));
      c.count(count_override ? count_override : static_cast<std::uint32_t>(cloud.size()));
      c.sensor_pose().x(pose_x);
      c.sensor_pose().y(0);
      c.sensor_pose().z(0.385f);
      c.sensor_pose().qx(0);
      c.sensor_pose().qy(0);
      c.sensor_pose().qz(0);
      c.sensor_pose().qw(1);
      for (std::size_t i = 0; i < cloud.size(); ++i) {
        c.points()[i].x(cloud[i].x);
        c.points()[i].y(cloud[i].y);
        c.points()[i].z(cloud[i].z);
        c.points()[i].intensity(1);
      }
      if (cloud.size() > 10) c.points()[10].x(NAN);  // one bad point: dropped, counted
    });
  }

  // The next costmap's source stamp [s] and its cell at world (x, y), or nothing within 10 s.
  std::optional<std::pair<std::int32_t, int>> next(double x, double y) {
    std::optional<std::pair<std::int32_t, int>> got;
    for (int i = 0; i < 100 && !got; ++i) {
      wakeup.wait_for(100ms);
      costmap.take([&](const gpmppi_msgs::msg::Costmap& m, const rt::SampleMeta&) {
        const int ci = static_cast<int>(std::floor((x - m.origin_x()) / m.resolution()));
        const int cj = static_cast<int>(std::floor((y - m.origin_y()) / m.resolution()));
        got = {m.source_stamp().sec(), m.cells()[static_cast<std::size_t>(cj) * m.width() + ci]};
      });
    }
    return got;
  }

  rt::Runtime runtime;
  rt::Wakeup wakeup;
  rt::Writer<gpmppi_msgs::msg::PointCloud> points;
  rt::Reader<gpmppi_msgs::msg::Costmap> costmap;
};

TEST(CostmapComponent, OneCostmapPerCloudWithItsStampAndBadCloudsRefused) {
  Harness h(161);
  rt::Context context{h.runtime, rt::Mode::kLockstep, "test", ""};
  CostmapComponent::Params p;
  auto component = CostmapComponent::make(context, p);
  ::testing::internal::CaptureStderr();
  component->start();
  ASSERT_TRUE(h.points.wait_for_readers(1, 10s));

  h.publish(7, 0);
  auto got = h.next(2.32, 0.0);
  ASSERT_TRUE(got);
  EXPECT_EQ(got->first, 7);
  EXPECT_EQ(got->second, 254);  // the box face is lethal

  h.publish(8, NAN);       // a non-finite sensor pose: refused whole, no costmap
  h.publish(9, 0, 70000);  // a count beyond capacity: refused whole
  h.publish(10, 0);        // good again
  got = h.next(1.0, 0.0);
  ASSERT_TRUE(got);
  EXPECT_EQ(got->first, 10);
  EXPECT_EQ(got->second, 0);  // free in front of the box
  component->stop();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("costmap: refused 1 non-finite points of a cloud"), std::string::npos) << err;
}

// Realtime: between scans the window follows the odometry, but the map is still the last scan's,
// and its source stamp says so. When the clouds stop (a LiDAR driver gone, a writer's pool dry)
// the planner sees the map grow old and stops, instead of driving on a map stamped as fresh while
// the window slides over ground no scan has seen (issue 15, defect 8).
TEST(CostmapComponent, InRealtimeTheWindowFollowsTheOdometryAndKeepsTheScansSourceStamp) {
  Harness h(198);
  rt::Writer<gpmppi_msgs::msg::Odometry> odom(h.runtime, rt::topics::kOdom);
  rt::Context context{h.runtime, rt::Mode::kRealtime, "test", ""};
  auto component = CostmapComponent::make(context, CostmapComponent::Params{});
  component->start();
  ASSERT_TRUE(h.points.wait_for_readers(1, 10s));
  ASSERT_TRUE(odom.wait_for_readers(1, 10s));
  ASSERT_TRUE(h.costmap.wait_for_writers(1, 10s));
  h.publish(7, 0);
  auto got = h.next(2.32, 0.0);
  ASSERT_TRUE(got);
  EXPECT_EQ(got->first, 7);
  // Odometry of 8 s and 9 s, the robot 1 m further: the window moves, the source stays the scan.
  // At 10 s an odometry beyond physical bounds is refused (the window stays), at 11 s a good one.
  std::vector<std::pair<std::int32_t, std::int32_t>> stamps;  // (stamp, source) in s
  for (const std::int32_t sec : {8, 9, 10, 11}) {
    if (sec == 11) std::this_thread::sleep_for(300ms);  // the refused one had its chance
    odom.publish([&](gpmppi_msgs::msg::Odometry& o) {
      o.stamp().sec(sec);
      o.stamp().nanosec(0);
      o.x(sec == 10 ? 3e38f : 1.0f);
      o.y(0);
      o.yaw(0);
      o.linear_velocity(0);
      o.angular_velocity(0);
    });
    for (int i = 0; i < 100 && sec != 10 && (stamps.empty() || stamps.back().first != sec); ++i) {
      h.wakeup.wait_for(100ms);
      h.costmap.take([&](const gpmppi_msgs::msg::Costmap& m, const rt::SampleMeta&) {
        stamps.emplace_back(m.stamp().sec(), m.source_stamp().sec());
        EXPECT_FLOAT_EQ(m.origin_x() + m.resolution() * m.width() / 2, 1.0f);  // centred on x = 1
      });
    }
  }
  component->stop();
  EXPECT_EQ(stamps, (std::vector<std::pair<std::int32_t, std::int32_t>>{{8, 7}, {9, 7}, {11, 7}}));
}

TEST(CostmapComponent, SavesTheOctoMapOnRequestAsOctoMapReadsIt) {
  Harness h(165);
  rt::Context context{h.runtime, rt::Mode::kLockstep, "test", ""};
  CostmapComponent::Params p;
  const auto bt = gpmppi::testing::test_dir("gpmppi_costmap_test") / "snapshot.bt";
  std::filesystem::remove(bt);
  p.snapshot = bt.string();
  auto component = CostmapComponent::make(context, p);
  ::testing::internal::CaptureStderr();
  component->start();
  ASSERT_TRUE(h.points.wait_for_readers(1, 10s));
  // A hit is mapped once its column has been hit in persist_scans clouds in a row.
  const int clouds = p.mapper.persist_scans;
  for (int k = 1; k <= clouds; ++k) {
    h.publish(k, 0);
    ASSERT_TRUE(h.next(2.32, 0.0));
  }
  component->save();  // what SIGUSR1 to `gpmppi launch` does
  ASSERT_TRUE(gpmppi::testing::eventually([&] { return std::filesystem::exists(bt); }, 5s));
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("costmap: OctoMap written to " + bt.string()), std::string::npos) << err;

  // Read as octovis and the octomap tools read it: the box face occupied, the ray before it free.
  octomap::OcTree tree(bt.string());
  EXPECT_DOUBLE_EQ(tree.getResolution(), 0.05);
  const octomap::OcTreeNode* face = tree.search(2.32, 0.0, 0.5);
  ASSERT_NE(face, nullptr);
  EXPECT_TRUE(tree.isNodeOccupied(face));
  const octomap::OcTreeNode* before = tree.search(1.0, 0.0, 0.5);
  ASSERT_NE(before, nullptr);
  EXPECT_FALSE(tree.isNodeOccupied(before));
  h.publish(clouds + 1, 0.5);  // the map goes on after a snapshot, and is written again on stop
  ASSERT_TRUE(h.next(2.32, 0.0));
  component->stop();
  std::filesystem::remove(bt);
}

TEST(CostmapComponent, ParamsAreValidated) {
  CostmapComponent::Params p;
  p.size_cells = 1000;
  p.inflation.inflation_radius = 0.1;
  const auto v = p.validate();
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0], "costmap.size_cells (1000) must be in 8..512 (Costmap capacity)");
  EXPECT_EQ(v[1], "costmap.inflation_radius (0.1) must be >= inscribed_radius");
}

}  // namespace
}  // namespace gpmppi::costmap
