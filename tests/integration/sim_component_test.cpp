// The sim component over DDS in one process: lockstep is bit-identical run to run, never advances
// without a command and says which input it waited for, refuses non-finite commands, and
// publishes where a world's movers are.
#include "sim/sim_component.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "runtime/component/params.hpp"
#include "runtime/component/worker.hpp"
#include "runtime/dds/message_types.hpp"
#include "runtime/dds/reader.hpp"
#include "runtime/dds/writer.hpp"

namespace gpmppi::sim {
namespace {

namespace rt = gpmppi::runtime;
using namespace std::chrono_literals;

SimComponent::Params maze_params() {
  SimComponent::Params p;
  p.world = "worlds/maze1.yaml";
  p.start = {-5, -8, M_PI / 3};
  p.goal = {4, 4, M_PI / 4};
  p.seed = 3;
  p.lockstep_deadline = 20;
  return p;
}

struct Recording {
  std::vector<std::array<float, 5>> odometry;
  std::vector<std::uint64_t> cloud_hashes;
  std::uint32_t refused = 0;
};

std::uint64_t fnv(const void* data, std::size_t n, std::uint64_t h = 1469598103934665603ull) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

// Plays the planner: one command per odometry, chosen by command(tick).
Recording drive(int domain, int ticks,
                const std::function<geometry_msgs::msg::Twist(int)>& command) {
  rt::RuntimeOptions o;
  o.domain_id = domain;
  o.name = "sim_test";
  rt::Runtime runtime(o);
  rt::Wakeup wakeup;
  rt::Reader<gpmppi_msgs::msg::Odometry> odom(runtime, rt::topics::kOdom, wakeup.waker());
  rt::Reader<gpmppi_msgs::msg::PointCloud> points(runtime, rt::topics::kPoints, wakeup.waker());
  rt::Reader<gpmppi_msgs::msg::Diagnostics> diagnostics(runtime, rt::topics::kDiagnostics);
  rt::Writer<geometry_msgs::msg::Twist> cmd(runtime, rt::topics::kCmdVel);
  rt::Context context{runtime, rt::Mode::kLockstep, "test",
                      std::string(GPMPPI_SOURCE_DIR) + "/launch_cfg"};
  Recording run;
  {
    auto sim = SimComponent::make(context, maze_params());
    sim->start();
    const auto give_up = std::chrono::steady_clock::now() + 120s;
    while (static_cast<int>(run.odometry.size()) < ticks &&
           std::chrono::steady_clock::now() < give_up) {
      wakeup.wait_for(100ms);
      points.take([&](const gpmppi_msgs::msg::PointCloud& c, const rt::SampleMeta&) {
        run.cloud_hashes.push_back(
            fnv(c.points().data(), c.count() * sizeof(gpmppi_msgs::msg::PointXYZI), c.count()));
      });
      odom.take([&](const gpmppi_msgs::msg::Odometry& m, const rt::SampleMeta&) {
        if (static_cast<int>(run.odometry.size()) >= ticks) return;  // the next tick may be in too
        run.odometry.push_back({m.x(), m.y(), m.yaw(), m.linear_velocity(), m.angular_velocity()});
        cmd.write(command(static_cast<int>(run.odometry.size()) - 1));
      });
    }
    sim->stop();
  }
  diagnostics.take([&](const gpmppi_msgs::msg::Diagnostics& d, const rt::SampleMeta&) {
    run.refused = d.rejected();
  });
  return run;
}

geometry_msgs::msg::Twist twist(double v, double w) {
  geometry_msgs::msg::Twist t;
  t.linear().x(v);
  t.angular().z(w);
  return t;
}

TEST(SimComponent, LockstepIsBitIdenticalRunToRun) {
  auto weave = [](int k) { return twist(0.5, 0.6 * std::sin(k / 12.0)); };
  const Recording a = drive(141, 120, weave);
  const Recording b = drive(141, 120, weave);
  ASSERT_EQ(a.odometry.size(), 120u);
  ASSERT_EQ(b.odometry.size(), 120u);
  EXPECT_EQ(0, std::memcmp(a.odometry.data(), b.odometry.data(), a.odometry.size() * 20));
  EXPECT_GE(a.cloud_hashes.size(), 39u);  // one scan every 3rd tick
  const std::size_t n = std::min(a.cloud_hashes.size(), b.cloud_hashes.size());
  EXPECT_TRUE(
      std::equal(a.cloud_hashes.begin(), a.cloud_hashes.begin() + n, b.cloud_hashes.begin()));
  // It moved as commanded: 4 s at 0.5 m/s from the start, short of the wall ahead.
  const auto& last = a.odometry.back();
  EXPECT_GT(std::hypot(last[0] + 5, last[1] + 8), 1.5);
}

// A world with movers: each scan tick the sim publishes where they are as markers (what the
// recording carries and Foxglove draws), a cylinder or cube and a velocity arrow per mover.
TEST(SimComponent, TheMoversAreMarkersWhereTheyAreAtEachScan) {
  rt::RuntimeOptions o;
  o.domain_id = 157;
  o.name = "sim_movers_test";
  rt::Runtime runtime(o);
  rt::Wakeup wakeup;
  rt::Reader<gpmppi_msgs::msg::Odometry> odom(runtime, rt::topics::kOdom, wakeup.waker());
  rt::Reader<visualization_msgs::msg::MarkerArray> movers(runtime, rt::topics::kMovers);
  rt::Writer<geometry_msgs::msg::Twist> cmd(runtime, rt::topics::kCmdVel);
  rt::Context context{runtime, rt::Mode::kLockstep, "test",
                      std::string(GPMPPI_SOURCE_DIR) + "/launch_cfg"};
  SimComponent::Params p = maze_params();
  p.world = "worlds/crossing.yaml";
  p.start = {-6, 0, 0};
  p.goal = {6, 0, 0};
  auto sim = SimComponent::make(context, p);
  sim->start();
  int ticks = 0, scans = 0;
  const auto give_up = std::chrono::steady_clock::now() + 60s;
  while (ticks < 60 && std::chrono::steady_clock::now() < give_up) {
    wakeup.wait_for(100ms);
    movers.take([&](const visualization_msgs::msg::MarkerArray& m, const rt::SampleMeta&) {
      ASSERT_EQ(m.markers().size(), 6u);
      const auto& person = m.markers()[0];
      EXPECT_EQ(person.text(), "person0");
      EXPECT_EQ(person.type(), visualization_msgs::msg::Marker_Constants::CYLINDER);
      // From (-1.5, -4) north at 1 m/s (launch_cfg/worlds/crossing.yaml).
      const double t = person.header().stamp().sec() + 1e-9 * person.header().stamp().nanosec();
      EXPECT_NEAR(person.pose().position().x(), -1.5, 1e-9);
      EXPECT_NEAR(person.pose().position().y(), -4 + t, 1e-6);
      EXPECT_EQ(m.markers()[2].type(), visualization_msgs::msg::Marker_Constants::CUBE);
      ++scans;
    });
    odom.take([&](const gpmppi_msgs::msg::Odometry&, const rt::SampleMeta&) {
      ++ticks;
      cmd.write(twist(0, 0));
    });
  }
  sim->stop();
  EXPECT_GE(scans, 15);  // a scan every third tick
}

TEST(SimComponent, NonFiniteCommandsAreRefusedCountedAndStopTheRobot) {
  const Recording r = drive(142, 40, [](int k) {
    if (k >= 15 && k < 20) return twist(k % 2 ? NAN : 1.0, k % 2 ? 0.0 : INFINITY);
    return twist(1.0, 0.0);
  });
  ASSERT_EQ(r.odometry.size(), 40u);
  EXPECT_FLOAT_EQ(r.odometry[15][3], 1.0f);  // cruising
  EXPECT_FLOAT_EQ(r.odometry[18][3], 0.0f);  // stopped after refused commands
  EXPECT_FLOAT_EQ(r.odometry[39][3], 1.0f);  // good commands again
  EXPECT_EQ(r.refused, 5u);
}

TEST(SimComponent, LockstepWaitsForTheCommandAndGivesUpAtTheDeadline) {
  rt::RuntimeOptions o;
  o.domain_id = 143;
  rt::Runtime runtime(o);
  rt::Reader<gpmppi_msgs::msg::Clock> clock(runtime, rt::topics::kClock);
  rt::Reader<gpmppi_msgs::msg::Diagnostics> diagnostics(runtime, rt::topics::kDiagnostics);
  rt::Reader<gpmppi_msgs::msg::Episode> episode(runtime, rt::topics::kEpisode);
  rt::Context context{runtime, rt::Mode::kLockstep, "test",
                      std::string(GPMPPI_SOURCE_DIR) + "/launch_cfg"};
  auto p = maze_params();
  p.lockstep_deadline = 0.5;
  auto sim = SimComponent::make(context, p);
  ::testing::internal::CaptureStderr();
  sim->start();
  std::uint32_t final_ticks = 0;
  for (int i = 0; i < 100 && final_ticks == 0; ++i) {
    std::this_thread::sleep_for(50ms);
    diagnostics.take([&](const gpmppi_msgs::msg::Diagnostics& d, const rt::SampleMeta&) {
      final_ticks = d.cycles();
    });
  }
  sim->stop();
  const std::string err = ::testing::internal::GetCapturedStderr();
  int clocks = 0;
  clock.take([&](const gpmppi_msgs::msg::Clock& c, const rt::SampleMeta&) {
    EXPECT_EQ(c.tick(), 0u);
    ++clocks;
  });
  EXPECT_EQ(clocks, 1);
  EXPECT_EQ(final_ticks, 1u);
  // How it ended, as a message (the recorder's, scoring's): stalled at t = 0, no command.
  int ends = 0;
  episode.take([&](const gpmppi_msgs::msg::Episode& e, const rt::SampleMeta&) {
    EXPECT_EQ(e.outcome(), gpmppi_msgs::msg::Episode_Constants::STALLED);
    EXPECT_EQ(e.time(), 0.f);
    EXPECT_EQ(e.commands(), 0u);
    ++ends;
  });
  EXPECT_EQ(ends, 1);
  EXPECT_NE(err.find("sim: lockstep tick 0 (t = 0.000 s): no rt/cmd_vel within 0.5 s"),
            std::string::npos)
      << err;
}

// The core's LiDAR, base and episode params are keys of the sim's one flat map; every message
// names the key as the file spells it.
TEST(SimComponent, ParamsOfTheCoresLidarBaseAndEpisodeAreTheSimsKeys) {
  SimComponent::Params p;
  auto errors = rt::parse_params(
      YAML::Load("world: w.yaml\nbeams: 32\ncolumns: 1024\nmax_linear: 1.0\ntime_limit: 60\n"),
      "sim", p);
  EXPECT_TRUE(errors.empty());
  EXPECT_EQ(p.lidar.beams, 32);
  EXPECT_EQ(p.lidar.columns, 1024);
  EXPECT_EQ(p.base.max_linear, 1.0);
  EXPECT_EQ(p.episode.time_limit, 60);
  errors = rt::parse_params(YAML::Load("world: w.yaml\nbeams: 0\nmax_linear: -1\ntime_limit: -5\n"),
                            "sim", p);
  std::vector<std::string> messages;
  for (const auto& e : errors) messages.push_back(e.message);
  EXPECT_EQ(messages, (std::vector<std::string>{"sim.beams (0) must be in 1..128",
                                                "sim.max_linear (-1) must be > 0",
                                                "sim.time_limit (-5) must be > 0"}));
}

TEST(SimComponent, MissingWorldIsAConfigError) {
  rt::RuntimeOptions o;
  o.domain_id = 144;
  rt::Runtime runtime(o);
  rt::Context context{runtime, rt::Mode::kLockstep, "test", "/nonexistent"};
  auto p = maze_params();
  try {
    auto sim = SimComponent::make(context, p);
    FAIL();
  } catch (const rt::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "sim.world: /nonexistent/worlds/maze1.yaml: no such world file");
  }
}

}  // namespace
}  // namespace gpmppi::sim
