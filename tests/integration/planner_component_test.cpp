// The planner component over DDS in one process, in lockstep: one command per odometry once the
// costmap of the latest scan is in; it drives a simulated base to a goal; it refuses bad inputs,
// counts them and commands zero until valid data arrives.
#include "planner/planner_component.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "planner/conversions.hpp"
#include "runtime/component/worker.hpp"
#include "runtime/dds/message_types.hpp"
#include "runtime/dds/reader.hpp"
#include "runtime/dds/writer.hpp"
#include "sim/diff_drive.hpp"

namespace gpmppi::planner {
namespace {

namespace rt = gpmppi::runtime;
using namespace std::chrono_literals;

void stamp(std::int64_t ns, builtin_interfaces::msg::Time& t) {
  t.sec(static_cast<std::int32_t>(ns / 1'000'000'000));
  t.nanosec(static_cast<std::uint32_t>(ns % 1'000'000'000));
}

// Plays sim and costmap for the planner.
struct Harness {
  explicit Harness(int domain)
      : runtime([&] {
          rt::RuntimeOptions o;
          o.domain_id = domain;
          o.name = "planner_test";
          return o;
        }()),
        clock(runtime, rt::topics::kClock),
        odom(runtime, rt::topics::kOdom),
        costmap(runtime, rt::topics::kCostmap),
        goal(runtime, rt::topics::kGoal),
        subgoal(runtime, rt::topics::kSubgoal),
        cmd(runtime, rt::topics::kCmdVel, wakeup.waker()),
        plan(runtime, rt::topics::kPlan),
        diagnostics(runtime, rt::topics::kDiagnostics) {}

  void publish_goal(float x, float y, float yaw) {
    goal.publish([&](gpmppi_msgs::msg::Goal& g) {
      stamp(0, g.stamp());
      g.id(1);
      g.x(x);
      g.y(y);
      g.yaw(yaw);
    });
  }
  // Tick k: Clock, the costmap of this scan (every third tick), then Odometry; returns the command.
  std::optional<std::array<double, 2>> tick(std::uint32_t k, const sim::BaseState& s,
                                            std::uint32_t costmap_width = 200, float odom_x = 0,
                                            bool odom_override = false) {
    send(k, s, costmap_width, odom_x, odom_override);
    std::optional<std::array<double, 2>> got;
    const auto give_up = std::chrono::steady_clock::now() + 30s;
    while (!got && std::chrono::steady_clock::now() < give_up) {
      wakeup.wait_for(100ms);
      cmd.take([&](const geometry_msgs::msg::Twist& t, const rt::SampleMeta&) {
        got = std::array<double, 2>{t.linear().x(), t.angular().z()};
      });
    }
    return got;
  }
  // Tick k's inputs only.
  void send(std::uint32_t k, const sim::BaseState& s, std::uint32_t costmap_width = 200,
            float odom_x = 0, bool odom_override = false) {
    const std::int64_t ns = std::int64_t{k} * 33'333'333;
    const bool scan = k % 3 == 0;
    clock.publish([&](gpmppi_msgs::msg::Clock& c) {
      stamp(ns, c.stamp());
      c.tick(k);
      c.scan_tick(scan ? 1 : 0);
    });
    if (scan) {
      costmap.publish([&](gpmppi_msgs::msg::Costmap& m) {
        stamp(ns, m.stamp());
        stamp(ns, m.source_stamp());
        m.width(costmap_width);
        m.height(200);
        m.resolution(0.05f);
        m.origin_x(static_cast<float>(s.x - 5));
        m.origin_y(static_cast<float>(s.y - 5));
        std::fill(m.cells().begin(), m.cells().begin() + 200 * 200, 0);
      });
    }
    odom.publish([&](gpmppi_msgs::msg::Odometry& o) {
      stamp(ns, o.stamp());
      o.x(odom_override ? odom_x : static_cast<float>(s.x));
      o.y(static_cast<float>(s.y));
      o.yaw(static_cast<float>(s.yaw));
      o.linear_velocity(static_cast<float>(s.v));
      o.angular_velocity(static_cast<float>(s.omega));
    });
  }

  rt::Runtime runtime;
  rt::Wakeup wakeup;
  rt::Writer<gpmppi_msgs::msg::Clock> clock;
  rt::Writer<gpmppi_msgs::msg::Odometry> odom;
  rt::Writer<gpmppi_msgs::msg::Costmap> costmap;
  rt::Writer<gpmppi_msgs::msg::Goal> goal;
  rt::Writer<gpmppi_msgs::msg::Subgoal> subgoal;
  rt::Reader<geometry_msgs::msg::Twist> cmd;
  rt::Reader<gpmppi_msgs::msg::Plan> plan;
  rt::Reader<gpmppi_msgs::msg::Diagnostics> diagnostics;
};

PlannerComponent::Params params() {
  PlannerComponent::Params p;
  p.controller = mppi::Controller::kMppi;
  p.lockstep_deadline = 20;
  return p;
}

TEST(PlannerComponent, LockstepDrivesABaseToAGoalFiveMetresAway) {
  Harness h(151);
  rt::Context context{h.runtime, rt::Mode::kLockstep, "test", ""};
  auto planner = PlannerComponent::make(context, params());
  planner->start();
  h.publish_goal(5, 0, 0);
  sim::DiffDrive base(sim::DiffDriveParams{}, {});
  int k = 0, plans = 0;
  double closest = 1e9;
  for (; k < 400 && closest > 0.25; ++k) {
    const auto c = h.tick(static_cast<std::uint32_t>(k), base.state());
    ASSERT_TRUE(c) << "no command for tick " << k;
    base.command((*c)[0], (*c)[1], k / 30.0);
    base.step(k / 30.0, 1 / 30.0);
    closest = std::min(closest, std::hypot(5 - base.state().x, base.state().y));
    h.plan.take([&](const gpmppi_msgs::msg::Plan& p, const rt::SampleMeta&) {
      EXPECT_EQ(p.mode(), 0u);
      EXPECT_EQ(p.count(), 180u);
      // An open map: the plan pays the goal's terms and nothing for crashes.
      EXPECT_GT(p.term_costs()[gpmppi_msgs::msg::Plan_Constants::DISTANCE], 0.f);
      EXPECT_EQ(p.term_costs()[gpmppi_msgs::msg::Plan_Constants::COLLISION], 0.f);
      EXPECT_EQ(p.lethal_share()[gpmppi_msgs::msg::Plan_Constants::COLLISION], 0.f);
      ++plans;
    });
  }
  planner->stop();
  EXPECT_LT(closest, 0.25);
  EXPECT_GT(plans, 0);
}

// The sim re-sends its goal once a second in realtime: the same goal again must not restart the
// plan, so the commands are those of a goal sent once.
TEST(PlannerComponent, TheSameGoalSentAgainKeepsThePlan) {
  Harness h(151);
  rt::Context context{h.runtime, rt::Mode::kLockstep, "test", ""};
  h.publish_goal(5, 1, 0);
  const auto drive = [&](bool resend) {
    auto planner = PlannerComponent::make(context, params());
    planner->start();
    sim::DiffDrive base(sim::DiffDriveParams{}, {});
    std::vector<std::array<double, 2>> commands;
    for (int k = 0; k < 60; ++k) {
      if (resend && k % 10 == 5) h.publish_goal(5, 1, 0);
      const auto c = h.tick(static_cast<std::uint32_t>(k), base.state());
      if (!c) break;
      commands.push_back(*c);
      base.command((*c)[0], (*c)[1], k / 30.0);
      base.step(k / 30.0, 1 / 30.0);
    }
    planner->stop();
    return commands;
  };
  const auto once = drive(false);
  ASSERT_EQ(once.size(), 60u);
  EXPECT_EQ(drive(true), once);
}

TEST(PlannerComponent, BadInputsAreRefusedCountedAndGiveZeroVelocity) {
  Harness h(152);
  rt::Context context{h.runtime, rt::Mode::kLockstep, "test", ""};
  auto p = params();
  p.lockstep_deadline = 1;
  auto planner = PlannerComponent::make(context, p);
  ::testing::internal::CaptureStderr();
  planner->start();
  h.publish_goal(5, 0, 0);
  sim::BaseState s{};
  auto c = h.tick(0, s);
  ASSERT_TRUE(c);
  EXPECT_GT((*c)[0], 0.0);           // valid: it moves
  c = h.tick(1, s, 200, NAN, true);  // NaN odometry
  ASSERT_TRUE(c);
  EXPECT_EQ((*c)[0], 0.0);
  EXPECT_EQ((*c)[1], 0.0);
  c = h.tick(2, s);  // valid again
  ASSERT_TRUE(c);
  EXPECT_GT((*c)[0], 0.0);
  c = h.tick(3, s, 0);  // a costmap of zero size: refused, so the scan's costmap never comes
  planner->stop();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("planner: refused odometry with a non-finite value (1 so far)"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("planner: refused costmap of zero size (1 so far)"), std::string::npos) << err;
}

// Realtime: what the planner steers to while odometry comes at 30 Hz with the costmap of a scan
// scan_age_ns older and a subgoal (at 0, 3) of a scan subgoal_age_ns older; the last Plan's
// target after the ticks, or nullopt when every command was zero.
struct RealtimeRun {
  std::optional<std::array<float, 2>> target;
  int moving = 0;  // commands with v != 0
};
RealtimeRun run_realtime(Harness& h, std::int64_t& ns, std::int64_t scan_age_ns,
                         std::int64_t subgoal_age_ns, int ticks) {
  RealtimeRun out;
  for (int k = 0; k < ticks; ++k, ns += 33'333'333) {
    h.costmap.publish([&](gpmppi_msgs::msg::Costmap& m) {
      stamp(ns, m.stamp());
      stamp(ns - scan_age_ns, m.source_stamp());
      m.width(200);
      m.height(200);
      m.resolution(0.05f);
      m.origin_x(-5);
      m.origin_y(-5);
      std::fill(m.cells().begin(), m.cells().begin() + 200 * 200, 0);
    });
    h.subgoal.publish([&](gpmppi_msgs::msg::Subgoal& m) {
      stamp(ns, m.stamp());
      stamp(ns - subgoal_age_ns, m.source_stamp());
      m.status(gpmppi_msgs::msg::Subgoal_Constants::GOAL_VISIBLE);
      m.x(0);
      m.y(3);
    });
    h.odom.publish([&](gpmppi_msgs::msg::Odometry& o) { stamp(ns, o.stamp()); });
    h.wakeup.wait_for(33ms);
    h.cmd.take([&](const geometry_msgs::msg::Twist& t, const rt::SampleMeta&) {
      if (t.linear().x() != 0) ++out.moving;
    });
    h.plan.take([&](const gpmppi_msgs::msg::Plan& p, const rt::SampleMeta&) {
      out.target = std::array<float, 2>{p.target_x(), p.target_y()};
    });
  }
  return out;
}

TEST(PlannerComponent, RealtimeJudgesInputAgesByTheirStamps) {
  Harness h(154);
  rt::Context context{h.runtime, rt::Mode::kRealtime, "test", ""};
  auto p = params();
  p.controller = mppi::Controller::kGpMppiSm;
  auto planner = PlannerComponent::make(context, p);
  ::testing::internal::CaptureStderr();
  planner->start();
  std::int64_t ns = 10'000'000'000;
  // Fresh inputs but no goal for over 2 s: it says, once, that it waits for one.
  for (const auto until = std::chrono::steady_clock::now() + 2500ms;
       std::chrono::steady_clock::now() < until;) {
    EXPECT_EQ(run_realtime(h, ns, 0, 0, 10).moving, 0);
  }
  h.publish_goal(5, 0, 0);
  // Fresh costmap and subgoal: SM steers to the subgoal.
  auto r = run_realtime(h, ns, 0, 100'000'000, 30);
  ASSERT_TRUE(r.target);
  EXPECT_EQ((*r.target)[1], 3.0f);
  EXPECT_GT(r.moving, 0);
  // The subgoal's scan 3 s old (perception stopped): the goal, as MPPI would.
  r = run_realtime(h, ns, 0, 3'000'000'000, 30);
  ASSERT_TRUE(r.target);
  EXPECT_EQ((*r.target)[0], 5.0f);
  EXPECT_EQ((*r.target)[1], 0.0f);
  // The costmaps arrive now but are of a scan 0.8 s old (a backlog after a stall): zero.
  run_realtime(h, ns, 800'000'000, 0, 10);  // the last fresh cycles' commands drain
  r = run_realtime(h, ns, 800'000'000, 0, 30);
  EXPECT_EQ(r.moving, 0);
  // Old costmaps for over 2 s more: it says why it commands zero.
  for (const auto until = std::chrono::steady_clock::now() + 2500ms;
       std::chrono::steady_clock::now() < until;) {
    EXPECT_EQ(run_realtime(h, ns, 800'000'000, 0, 10).moving, 0);
  }
  planner->stop();
  const std::string err = ::testing::internal::GetCapturedStderr();
  const std::string waiting = "planner: waiting for a goal on /gpmppi/goal (1 publisher)";
  ASSERT_NE(err.find(waiting), std::string::npos) << err;
  EXPECT_EQ(err.find(waiting, err.find(waiting) + 1), std::string::npos) << err;
  EXPECT_NE(err.find("planner: the subgoal is 3.0 s old"), std::string::npos) << err;
  // Zero for over 2 s: it says why.
  EXPECT_NE(err.find("planner: the costmap is of a scan 0.8 s old (max_input_age 0.5 s)"),
            std::string::npos)
      << err;
}

// Every input check the component applies before a message reaches MPPI, one bad field at a time.
TEST(PlannerInputs, EachBadFieldIsRefusedWithItsReason) {
  gpmppi_msgs::msg::Odometry odom;
  EXPECT_FALSE(check(odom));
  odom.yaw(NAN);
  EXPECT_EQ(check(odom), "odometry with a non-finite value");
  odom.yaw(0);
  odom.linear_velocity(INFINITY);
  EXPECT_EQ(check(odom), "odometry with a non-finite value");
  odom.linear_velocity(0);
  // Finite but beyond what a robot does: each of these poisoned the optimiser.
  odom.x(3e38f);
  EXPECT_EQ(check(odom), "odometry beyond physical bounds");
  odom.x(0);
  odom.yaw(1e30f);
  EXPECT_EQ(check(odom), "odometry beyond physical bounds");
  odom.yaw(0);
  odom.angular_velocity(1e20f);
  EXPECT_EQ(check(odom), "odometry beyond physical bounds");
  odom.angular_velocity(0);
  odom.x(-9e5f);  // 900 km from the origin: still a pose
  EXPECT_FALSE(check(odom));

  auto map = std::make_unique<gpmppi_msgs::msg::Costmap>();
  map->width(200);
  map->height(200);
  map->resolution(0.05f);
  EXPECT_FALSE(check(*map));
  map->origin_y(NAN);
  EXPECT_EQ(check(*map), "costmap with a non-finite origin or resolution");
  map->origin_y(2e6f);
  EXPECT_EQ(check(*map), "costmap beyond physical bounds");
  map->origin_y(0);
  map->resolution(0);
  EXPECT_EQ(check(*map), "costmap with a non-finite origin or resolution");
  map->resolution(0.05f);
  map->height(0);
  EXPECT_EQ(check(*map), "costmap of zero size");
  map->height(100000);
  EXPECT_EQ(check(*map), "costmap larger than its capacity");

  namespace k = gpmppi_msgs::msg::Subgoal_Constants;
  gpmppi_msgs::msg::Subgoal sub;
  sub.status(k::FRONTIER);
  EXPECT_FALSE(check(sub));
  sub.x(NAN);
  EXPECT_EQ(check(sub), "subgoal not finite or beyond the world extent");
  sub.status(k::NO_FRONTIER);  // no position to use: a NaN there is harmless
  EXPECT_FALSE(check(sub));
  sub.status(k::FIT_FAILED + 1);
  EXPECT_EQ(check(sub), "subgoal with an unknown status");

  gpmppi_msgs::msg::Goal goal;
  EXPECT_FALSE(check(goal));
  goal.x(2e6f);
  EXPECT_EQ(check(goal), "goal not finite or beyond the world extent");
  goal.x(0);
  goal.yaw(NAN);
  EXPECT_EQ(check(goal), "goal not finite or beyond the world extent");
}

TEST(PlannerComponent, GoalAtInfinityIsRefused) {
  Harness h(153);
  rt::Context context{h.runtime, rt::Mode::kLockstep, "test", ""};
  auto p = params();
  p.lockstep_deadline = 0.5;
  auto planner = PlannerComponent::make(context, p);
  ::testing::internal::CaptureStderr();
  planner->start();
  h.publish_goal(INFINITY, 0, 0);
  const auto c = h.tick(0, {});
  planner->stop();
  const std::string err = ::testing::internal::GetCapturedStderr();
  ASSERT_TRUE(c);
  EXPECT_EQ((*c)[0], 0.0);
  EXPECT_NE(err.find("planner: refused goal not finite or beyond the world extent"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("no rt/gpmppi/goal for it within 0.5 s; commanding zero"), std::string::npos)
      << err;
}

TEST(PlannerComponent, CmdVelIsTwistStampedWhenAskedWithTheOdometrysStamp) {
  Harness h(158);
  // cmd_vel carries one type per participant: the robot side reads TwistStamped on its own.
  auto options = [](const char* name) {
    rt::RuntimeOptions o;
    o.domain_id = 158;
    o.name = name;
    return o;
  };
  rt::Runtime robot(options("robot"));
  rt::Wakeup wake;
  rt::Reader<geometry_msgs::msg::TwistStamped> stamped(
      robot, {rt::topics::kCmdVel.name, rt::topics::kCmdVel.qos}, wake.waker());
  rt::Runtime stack(options("stack"));
  rt::Context context{stack, rt::Mode::kLockstep, "test", ""};
  auto p = params();
  p.cmd_vel_stamped = true;
  auto planner = PlannerComponent::make(context, p);
  planner->start();
  // The planner lives in another participant here: let discovery finish before the tick.
  ASSERT_TRUE(h.clock.wait_for_readers(1, 10s));
  ASSERT_TRUE(h.costmap.wait_for_readers(1, 10s));
  ASSERT_TRUE(h.odom.wait_for_readers(1, 10s));
  ASSERT_TRUE(stamped.wait_for_writers(1, 10s));
  h.publish_goal(5, 0, 0);
  // Ticks until a moving command comes (a tick sent while discovery still settles may be lost).
  std::optional<geometry_msgs::msg::TwistStamped> got;
  for (std::uint32_t k = 0; k < 25 && !(got && got->twist().linear().x() > 0); ++k) {
    h.send(k, sim::BaseState{});
    for (int i = 0; i < 10; ++i) {
      wake.wait_for(100ms);
      stamped.take(
          [&](const geometry_msgs::msg::TwistStamped& t, const rt::SampleMeta&) { got = t; });
    }
  }
  planner->stop();
  ASSERT_TRUE(got);
  EXPECT_EQ(got->header().frame_id(), "base_link");
  EXPECT_EQ(got->header().stamp().sec(), 0);  // a tick's odometry stamp: k / 30 s, k < 25
  EXPECT_GT(got->twist().linear().x(), 0.0);
}

TEST(PlannerComponent, ParamsAreValidated) {
  PlannerComponent::Params p;
  auto errors = rt::parse_params(YAML::Load("controller: pid\n"), "planner", p);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].message,
            "planner.controller (pid) must be mppi, log_mppi, gp_mppi_sm or gp_mppi_rm");
  errors = rt::parse_params(YAML::Load("controller: log_mppi\nhorizon: 600\n"), "planner", p);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].message, "planner.horizon (600) must be in 2..512 (Plan capacity)");
  EXPECT_EQ(errors[0].line, 2);
}

}  // namespace
}  // namespace gpmppi::planner
