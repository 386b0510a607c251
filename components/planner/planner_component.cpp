#include "planner/planner_component.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <optional>

#include "mppi/guidance.hpp"
#include "mppi/optimizer.hpp"
#include "mppi/presets.hpp"
#include "mppi/way.hpp"
#include "planner/conversions.hpp"
#include "runtime/component/diagnostics.hpp"
#include "runtime/component/input_watch.hpp"
#include "runtime/component/log.hpp"
#include "runtime/component/schedule.hpp"
#include "runtime/component/worker_component.hpp"
#include "runtime/dds/reader.hpp"
#include "runtime/dds/stamp.hpp"
#include "runtime/dds/writer.hpp"

namespace gpmppi::planner {

namespace rt = gpmppi::runtime;
using rt::to_ns;
using rt::to_stamp;
using Clock = std::chrono::steady_clock;

std::vector<std::string> PlannerComponent::Params::validate() const {
  rt::Violations v("planner");
  config::check_ranges(*this, v);
  v.require(!cmd_vel_stamped || !base_frame.empty(), "base_frame", base_frame,
            "a frame name when cmd_vel_stamped");
  v.flat(mppi.validate());
  v.flat(guidance.validate());
  v.flat(escape.validate());
  return v.take();
}

PlannerComponent::Params PlannerComponent::Params::with_preset() const {
  Params p;
  p.controller = controller;
  p.preset = preset;
  mppi::apply_preset(preset, p.mppi, p.guidance, p.escape);
  return p;
}

namespace {

// Sampled rollouts each Plan carries for pictures (Plan.idl).
constexpr int kShownRollouts = 32;

}  // namespace

const rt::TopicKeys& PlannerComponent::topics() {
  static const rt::TopicKeys topics{{"cmd_vel", "/cmd_vel"}};
  return topics;
}

namespace {

struct Planner final : rt::WorkerComponent {
  Planner(rt::Context& c, const PlannerComponent::Params& p)
      : WorkerComponent(c, "planner"),
        params_(p),
        optimizer(p.mppi, mppi::sampler_of(p.controller)),
        guidance(p.controller, p.guidance),
        escape(p.escape),
        way_finder(p.mppi.way_clearance),
        odom(c.runtime, rt::topics::kOdom, worker_.waker()),
        costmap(c.runtime, rt::topics::kCostmap, worker_.waker()),
        subgoal(c.runtime, rt::topics::kSubgoal, worker_.waker()),
        goal(c.runtime, rt::topics::kGoal, worker_.waker()),
        clock(c.runtime, rt::topics::kClock, worker_.waker()),
        cmd_vel_name(c.topic("cmd_vel", PlannerComponent::topics())),
        cmd_vel_stamped(p.cmd_vel_stamped),
        cmd(c.runtime, rt::renamed(rt::topics::kCmdVel, cmd_vel_name), !p.cmd_vel_stamped),
        cmd_stamped(
            c.runtime,
            rt::TopicSpec<geometry_msgs::msg::TwistStamped>{cmd_vel_name, rt::topics::kCmdVel.qos},
            p.cmd_vel_stamped),
        plan(c.runtime, rt::topics::kPlan),
        base_frame(p.base_frame) {
    predicted.reserve(static_cast<std::size_t>(p.mppi.horizon));
    // Every stride-th step, so that kShownRollouts whole rollouts fit the message.
    const int steps_per_rollout =
        static_cast<int>(gpmppi_msgs::msg::Plan_Constants::ROLLOUT_CAPACITY) / kShownRollouts;
    rollout_stride = (p.mppi.horizon + steps_per_rollout - 1) / steps_per_rollout;
    rollouts.reserve(gpmppi_msgs::msg::Plan_Constants::ROLLOUT_CAPACITY);
  }
  void run() override;
  void run_realtime();
  void run_lockstep();
  double input_age(std::int64_t source_ns) const;
  void say_why_not_fresh(bool odometry_old);
  const char* missing_for(std::int64_t stamp_ns) const;

  // The one cmd_vel topic carries one type: Twist, or TwistStamped for a robot that wants it.
  void make_cmd_writer() {
    if (cmd_vel_stamped) {
      cmd_stamped.make();
    } else {
      cmd.make();
    }
  }

  // Lockstep starts when the sim finds the cmd_vel writer (docs/design.md, Lockstep): it is made
  // once every input has a writer, so that no input of tick 0 goes to a reader not yet matched.
  bool inputs_matched() const {
    return odom.matched_writers() > 0 && costmap.matched_writers() > 0 &&
           clock.matched_writers() > 0 && (!uses_subgoal() || subgoal.matched_writers() > 0);
  }

  bool uses_subgoal() const {
    return params_.controller == mppi::Controller::kGpMppiSm ||
           params_.controller == mppi::Controller::kGpMppiRm;
  }

  // Takes everything new into the state below, refusing what fails its check.
  void drain(std::vector<std::pair<std::int64_t, std::optional<Pose>>>* odometry) {
    costmap.take([&](const gpmppi_msgs::msg::Costmap& m, const rt::SampleMeta&) {
      if (auto e = check(m)) return refuse(*e);
      to_crash_map(m, map);
      map_source_ns = to_ns(m.source_stamp());
      has_map = true;
      ++map_version;
    });
    subgoal.take([&](const gpmppi_msgs::msg::Subgoal& m, const rt::SampleMeta&) {
      if (auto e = check(m)) return refuse(*e);
      latest_subgoal = from_message(m);
      subgoal_source_ns = to_ns(m.source_stamp());
    });
    goal.take([&](const gpmppi_msgs::msg::Goal& m, const rt::SampleMeta&) {
      if (auto e = check(m)) {
        refuse(*e);
        target_goal.reset();
        return;
      }
      const mppi::Target g = from_message(m);
      // The same goal sent again (the sim re-sends it in realtime) keeps the plan.
      if (target_goal && g.x == target_goal->x && g.y == target_goal->y &&
          g.yaw == target_goal->yaw) {
        return;
      }
      target_goal = g;
      optimizer.reset();
      escape.reset();
    });
    clock.take([&](const gpmppi_msgs::msg::Clock& c, const rt::SampleMeta&) {
      clock_ns = to_ns(c.stamp());
      if (c.scan_tick()) scan_ns = clock_ns;
    });
    odom.take([&](const gpmppi_msgs::msg::Odometry& m, const rt::SampleMeta&) {
      std::optional<Pose> pose;
      if (auto e = check(m)) {
        refuse(*e);
      } else {
        pose = from_message(m);
        latest_pose = pose;
        odom_ns = to_ns(m.stamp());
        odom_received = Clock::now();
      }
      if (odometry) odometry->push_back({to_ns(m.stamp()), pose});
    });
  }

  // One cycle from pose, stamped stamp_ns; nullopt pose, no goal or no map: zero velocity.
  void cycle(std::int64_t stamp_ns, const std::optional<Pose>& pose, bool inputs_fresh) {
    const auto t0 = Clock::now();
    std::optional<mppi::StepResult> planned;
    mppi::Mode mode = mppi::Mode::kDirect;
    mppi::Target target{};
    if (pose && target_goal && has_map && inputs_fresh) {
      const double d = std::hypot(target_goal->x - pose->x, target_goal->y - pose->y);
      const double dyaw = std::abs(std::remainder(target_goal->yaw - pose->yaw, 2 * M_PI));
      if (d <= params_.goal_tolerance && dyaw <= params_.goal_yaw_tolerance) {
        optimizer.reset();
      } else {
        static const std::vector<mppi::Candidate> kNone;
        target =
            guidance.choose(pose->x, pose->y, *target_goal, subgoal_stale ? kNone : latest_subgoal,
                            mean_speed_prev, blocked_prev);
        mode = guidance.mode();
        // The way only when something follows it: a wavefront per costmap is not free.
        const bool escaping =
            escape.update(1e-9 * static_cast<double>(stamp_ns), pose->x, pose->y, pose->yaw);
        way.clear();
        if (escaping || params_.mppi.way_rollouts > 0) {
          way = way_finder.find(map, map_version, pose->x, pose->y, target);
        }
        if (auto point = escape.point(target, way)) target = *point;
        map.movers_age = std::max(0.0, 1e-9 * static_cast<double>(stamp_ns - map_source_ns));
        planned = optimizer.step(pose->x, pose->y, pose->yaw, target, map, way);
        mean_speed_prev = planned->mean_speed;
        blocked_prev = planned->plan_blocked;
        if (planned->reset) refuse("a non-finite optimiser update (the optimiser reset)");
      }
    }
    write_command(stamp_ns, planned ? planned->v : 0, planned ? planned->omega : 0);
    if (planned) {
      optimizer.predict(pose->x, pose->y, pose->yaw, predicted);
      optimizer.sampled_rollouts(pose->x, pose->y, pose->yaw, kShownRollouts, rollout_stride,
                                 rollouts);
      plan.publish([&](gpmppi_msgs::msg::Plan& p) {
        to_message(PlanOf{stamp_ns, mode, target, *planned, predicted, rollouts, rollout_stride},
                   p);
      });
    }
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    report().stats.add_cycle(ms);
    report().stats.dropped = odom.skipped();
    report().stats.rejected = log.total();
    report().tick(stamp_ns);
  }

  void write_command(std::int64_t stamp_ns, double v, double w) {
    geometry_msgs::msg::Twist twist;
    twist.linear().x(v);
    twist.angular().z(w);
    if (cmd) {
      cmd->write(twist);
      return;
    }
    geometry_msgs::msg::TwistStamped stamped;
    to_stamp(stamp_ns, stamped.header().stamp());
    stamped.header().frame_id(base_frame);
    stamped.twist(twist);
    cmd_stamped->write(stamped);
  }

  const PlannerComponent::Params params_;
  mppi::Optimizer optimizer;
  mppi::Guidance guidance;
  mppi::Escape escape;
  mppi::WayFinder way_finder;
  mppi::Way way;  ///< this cycle's, to the target (cut by the escape)
  rt::Reader<gpmppi_msgs::msg::Odometry> odom;
  rt::Reader<gpmppi_msgs::msg::Costmap> costmap;
  rt::Reader<gpmppi_msgs::msg::Subgoal> subgoal;
  rt::Reader<gpmppi_msgs::msg::Goal> goal;
  rt::Reader<gpmppi_msgs::msg::Clock> clock;
  std::string cmd_vel_name;
  bool cmd_vel_stamped = false;
  rt::LaterWriter<geometry_msgs::msg::Twist> cmd;
  rt::LaterWriter<geometry_msgs::msg::TwistStamped> cmd_stamped;
  rt::Writer<gpmppi_msgs::msg::Plan> plan;
  std::string base_frame;

  mppi::CrashMap map;
  bool has_map = false;
  std::uint64_t map_version = 0;  ///< counts the costmaps taken
  std::int64_t map_source_ns = -1, subgoal_source_ns = -1, clock_ns = -1, scan_ns = -1;
  Clock::time_point odom_received{};
  std::optional<Pose> latest_pose;
  std::optional<mppi::Target> target_goal;
  std::vector<mppi::Candidate> latest_subgoal;  // the candidates, recommended first
  bool subgoal_stale = false;  // realtime: older than max_subgoal_age: steer as with none
  std::int64_t odom_ns = -1;   // the last valid odometry's stamp
  double mean_speed_prev = 0;
  bool blocked_prev = false;
  std::vector<std::array<float, 3>> predicted, rollouts;
  int rollout_stride = 1;
  // Refused inputs, by kind; the command is zero until valid data comes.
  void refuse(const std::string& what) {
    log(what, "refused " + what, "; commanding zero until valid data");
  }
  rt::Log log{"planner"};
  std::optional<Clock::time_point> unfresh_since;  // realtime: inputs missing or old since
  bool said_waiting_for_goal = false;
};
}  // namespace

rt::ComponentPtr PlannerComponent::make(rt::Context& context, const Params& params) {
  return rt::make_component<Planner>(context, params);
}

void Planner::run() {
  if (mode_ == rt::Mode::kRealtime) {
    run_realtime();
  } else {
    run_lockstep();
  }
}

// One cycle per period on the latest inputs; their ages by their own stamps against the last
// odometry's.
void Planner::run_realtime() {
  make_cmd_writer();
  const auto period = rt::to_duration(params_.mppi.dt);
  const auto max_age = std::chrono::duration<double>(params_.max_input_age);
  auto next = Clock::now();
  while (!worker_.cancelled()) {
    if (!pace(next, period, log, "cycles", [&] { drain(nullptr); })) return;
    const auto now = Clock::now();
    const bool fresh = now - odom_received < max_age && has_map &&
                       input_age(map_source_ns) < params_.max_input_age;
    const bool stale = uses_subgoal() && !latest_subgoal.empty() &&
                       input_age(subgoal_source_ns) > params_.max_subgoal_age;
    if (stale && !subgoal_stale) {
      log.say(
          "the subgoal is %.1f s old (max_subgoal_age %.1f s); steering to "
          "the goal until a fresh one arrives",
          input_age(subgoal_source_ns), params_.max_subgoal_age);
    }
    subgoal_stale = stale;
    // Zero for over 2 s (a start takes about one): say which input is missing or old.
    if (fresh && target_goal) {
      unfresh_since.reset();
    } else if (!unfresh_since) {
      unfresh_since = now;
    } else if (now - *unfresh_since > std::chrono::seconds(2)) {
      say_why_not_fresh(now - odom_received >= max_age);
    }
    cycle(rt::wall_ns(), latest_pose, fresh);
  }
}

double Planner::input_age(std::int64_t source_ns) const { return (odom_ns - source_ns) * 1e-9; }

// Waiting for a goal is said once, as an idle robot may wait long.
void Planner::say_why_not_fresh(bool odometry_old) {
  if (!target_goal) {
    if (!said_waiting_for_goal) {
      const int n = goal.matched_writers();
      log.say("waiting for a goal on %s (%d publisher%s)",
              rt::ros_topic_name(std::string(rt::topics::kGoal.name)).c_str(), n,
              n == 1 ? "" : "s");
      said_waiting_for_goal = true;
    }
    return;
  }
  char why[160];
  if (odometry_old) {
    std::snprintf(why, sizeof why, "no odometry on %s within %.1f s (%d publishers)",
                  rt::ros_topic_name(std::string(rt::topics::kOdom.name)).c_str(),
                  params_.max_input_age, odom.matched_writers());
  } else if (!has_map) {
    std::snprintf(why, sizeof why, "no costmap yet on %s (%d publishers)",
                  rt::ros_topic_name(std::string(rt::topics::kCostmap.name)).c_str(),
                  costmap.matched_writers());
  } else {
    std::snprintf(why, sizeof why, "the costmap is of a scan %.1f s old (max_input_age %.1f s)",
                  input_age(map_source_ns), params_.max_input_age);
  }
  log("not fresh", why, "; commanding zero");
}

// One command per odometry, once the inputs of the latest scan are in.
void Planner::run_lockstep() {
  if (!worker_.wait_until_true([&] { return inputs_matched(); })) return;
  make_cmd_writer();
  std::vector<std::pair<std::int64_t, std::optional<Pose>>> queue;
  std::size_t head = 0;
  while (!worker_.cancelled()) {
    drain(&queue);
    if (head == queue.size()) {
      queue.clear();
      head = 0;
      worker_.wait_for(std::chrono::milliseconds(100));
      continue;
    }
    const auto [stamp, pose] = queue[head];
    const auto deadline = Clock::now() + rt::to_duration(params_.lockstep_deadline);
    while (missing_for(stamp) != nullptr && Clock::now() < deadline) {
      if (!worker_.wait_until(deadline)) return;
      drain(&queue);
    }
    if (const char* what = missing_for(stamp)) {
      log.say(
          "lockstep odometry at t = %.3f s: no %s for it within %.1f s; "
          "commanding zero",
          stamp * 1e-9, what, params_.lockstep_deadline);
      cycle(stamp, std::nullopt, false);
    } else {
      cycle(stamp, pose, true);
    }
    ++head;
  }
}

// The input that the odometry stamped stamp_ns still lacks in lockstep, or nullptr.
const char* Planner::missing_for(std::int64_t stamp_ns) const {
  if (!target_goal) return rt::topics::kGoal.name.data();
  if (clock_ns < stamp_ns) return rt::topics::kClock.name.data();
  if (map_source_ns != scan_ns) return rt::topics::kCostmap.name.data();
  if (uses_subgoal() && subgoal_source_ns != scan_ns) return rt::topics::kSubgoal.name.data();
  return nullptr;
}

}  // namespace gpmppi::planner
