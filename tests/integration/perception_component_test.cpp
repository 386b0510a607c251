// The perception component over DDS in one process: one Subgoal (with its candidates) and one
// Surface per cloud, the cloud's stamp as source_stamp; without a usable cloud or goal, a Subgoal
// that says why there is none, and the component goes on.
#include "perception/perception_component.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "runtime/component/params.hpp"
#include "runtime/component/worker.hpp"
#include "runtime/dds/reader.hpp"
#include "runtime/dds/writer.hpp"
#include "sim/lidar.hpp"

namespace gpmppi::perception {
namespace {

namespace rt = gpmppi::runtime;
namespace k = gpmppi_msgs::msg::Subgoal_Constants;
using namespace std::chrono_literals;

struct Harness {
  explicit Harness(int domain)
      : runtime([&] {
          rt::RuntimeOptions o;
          o.domain_id = domain;
          o.name = "perception_test";
          return o;
        }()),
        points(runtime, rt::topics::kPoints),
        goal(runtime, rt::topics::kGoal),
        subgoal(runtime, rt::topics::kSubgoal, wakeup.waker()),
        surface(runtime, rt::topics::kSurface, wakeup.waker()) {}

  void publish_goal(float x, float y) {
    goal.publish([&](gpmppi_msgs::msg::Goal& g) {
      g.id(1);
      g.x(x);
      g.y(y);
      g.yaw(0);
    });
  }

  // A scan of a corridor open ahead (+x), taken at the origin heading +x, stamped at `sec`.
  void publish_cloud(std::int32_t sec, float pose_x) {
    sim::World w;
    w.boxes.push_back({"left", 5.25, 1.1, 1, 0, 13.5, 0.2, 2});
    w.boxes.push_back({"right", 5.25, -1.1, 1, 0, 13.5, 0.2, 2});
    w.boxes.push_back({"back", -1.6, 0, 1, 0, 0.2, 2.4, 2});
    const sim::Scene scene(w);
    sim::Lidar lidar(sim::LidarParams{}, 1);
    std::vector<sim::LidarPoint> cloud;
    lidar.scan(scene, 0, 0, 0, 0, cloud);
    points.publish([&](gpmppi_msgs::msg::PointCloud& c) {
      c.stamp().sec(sec);
      c.stamp().nanosec(0);
      c.seq(static_cast<std::uint32_t>(sec));
      c.count(static_cast<std::uint32_t>(cloud.size()));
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
    });
  }

  struct Got {
    std::int32_t source_sec = 0;
    std::uint32_t status = 0, candidates = 0;
    float x = 0, y = 0;
    bool finite = true;
  };
  // The next Subgoal, or nothing within 20 s.
  std::optional<Got> next_subgoal() {
    std::optional<Got> got;
    for (int i = 0; i < 200 && !got; ++i) {
      wakeup.wait_for(100ms);
      subgoal.take([&](const gpmppi_msgs::msg::Subgoal& s, const rt::SampleMeta&) {
        Got g{s.source_stamp().sec(), s.status(), s.candidate_count(), s.x(), s.y(), true};
        for (std::uint32_t c = 0; c < s.candidate_count(); ++c) {
          g.finite = g.finite && std::isfinite(s.candidates()[c].x()) &&
                     std::isfinite(s.candidates()[c].y()) &&
                     std::isfinite(s.candidates()[c].cost());
        }
        got = g;
      });
    }
    return got;
  }
  // Frontier counts of the Surfaces that came, each with every cell finite.
  std::vector<std::uint32_t> surfaces() {
    std::vector<std::uint32_t> out;
    surface.take([&](const gpmppi_msgs::msg::Surface& s, const rt::SampleMeta&) {
      bool finite = true;
      for (std::uint32_t i = 0; i < s.azimuth_count() * s.elevation_count(); ++i) {
        finite = finite && std::isfinite(s.mean()[i]) && std::isfinite(s.variance()[i]);
      }
      EXPECT_TRUE(finite);
      out.push_back(s.frontier_count());
    });
    return out;
  }

  rt::Runtime runtime;
  rt::Wakeup wakeup;
  rt::Writer<gpmppi_msgs::msg::PointCloud> points;
  rt::Writer<gpmppi_msgs::msg::Goal> goal;
  rt::Reader<gpmppi_msgs::msg::Subgoal> subgoal;
  rt::Reader<gpmppi_msgs::msg::Surface> surface;
};

TEST(PerceptionComponent, OneSubgoalPerCloudAndBadCloudsSayWhy) {
  Harness h(162);
  rt::Context context{h.runtime, rt::Mode::kLockstep, "test", ""};
  auto component = PerceptionComponent::make(context, PerceptionComponent::Params{});
  ::testing::internal::CaptureStderr();
  component->start();
  ASSERT_TRUE(h.points.wait_for_readers(1, 10s));
  ASSERT_TRUE(h.goal.wait_for_readers(1, 10s));
  h.publish_goal(20, 0);

  h.publish_cloud(7, 0);
  auto got = h.next_subgoal();
  ASSERT_TRUE(got);
  EXPECT_EQ(got->source_sec, 7);
  EXPECT_EQ(got->status, k::FRONTIER);
  EXPECT_GE(got->candidates, 1u);
  EXPECT_GT(got->x, 4.0f);  // down the corridor
  EXPECT_TRUE(got->finite);

  h.publish_cloud(8, NAN);  // a non-finite sensor pose: no subgoal, and the reason
  got = h.next_subgoal();
  ASSERT_TRUE(got);
  EXPECT_EQ(got->source_sec, 8);
  EXPECT_EQ(got->status, k::BAD_INPUT);
  EXPECT_EQ(got->candidates, 0u);

  h.publish_cloud(9, 0);  // good again
  got = h.next_subgoal();
  ASSERT_TRUE(got);
  EXPECT_EQ(got->source_sec, 9);
  EXPECT_EQ(got->status, k::FRONTIER);
  component->stop();
  const auto surfaces = h.surfaces();  // one per usable cloud
  ASSERT_EQ(surfaces.size(), 2u);
  EXPECT_GE(surfaces[0], 1u);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("perception: refused a cloud with a bad pose or count"), std::string::npos)
      << err;
}

TEST(PerceptionComponent, RealtimeCloudBeforeAnyGoalSaysNoGoal) {
  Harness h(163);
  rt::Context context{h.runtime, rt::Mode::kRealtime, "test", ""};
  auto component = PerceptionComponent::make(context, PerceptionComponent::Params{});
  component->start();
  ASSERT_TRUE(h.points.wait_for_readers(1, 10s));
  h.publish_cloud(3, 0);
  const auto got = h.next_subgoal();
  ASSERT_TRUE(got);
  EXPECT_EQ(got->status, k::NO_GOAL);
  component->stop();
}

// The core's RecommenderParams own the keys (flat); every message names a key as the file spells
// it, whichever struct inside checks it.
TEST(PerceptionComponent, ParamsAreTheCoresAndEachMessageNamesItsKey) {
  PerceptionComponent::Params p;
  auto errors = rt::parse_params(
      YAML::Load("mode: full\ninducing_points: 300\nlidar_columns: 1024\nk_m: 0.4\n"
                 "lengthscale_elevation: 0.2\n"),
      "perception", p);
  EXPECT_TRUE(errors.empty());
  EXPECT_EQ(p.recommender.inducing, 300);
  EXPECT_EQ(p.recommender.surface.columns, 1024);
  EXPECT_EQ(p.recommender.frontiers.k_m, 0.4);
  EXPECT_EQ(p.recommender.hyper.lengthscales[1], 0.2);
  EXPECT_EQ(p.recommender.mode, FitMode::kFull);
  errors = rt::parse_params(YAML::Load("mode: exact\n"), "perception", p);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].message, "perception.mode (exact) must be fixed, hyper or full");
  p = {};
  p.recommender.inducing = 1;
  p.recommender.surface.columns = 0;
  p.recommender.frontiers.min_cells = 0;
  p.recommender.hyper.alpha = -1;
  EXPECT_EQ(p.validate(),
            (std::vector<std::string>{"perception.inducing_points (1) must be in 2..4000",
                                      "perception.lidar_columns (0) must be >= 1",
                                      "perception.min_cells (0) must be >= 1",
                                      "perception.alpha (-1) must be > 0"}));
}

}  // namespace
}  // namespace gpmppi::perception
