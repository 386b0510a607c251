#include "sim/sim_component.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "runtime/component/bounds.hpp"
#include "runtime/component/diagnostics.hpp"
#include "runtime/component/log.hpp"
#include "runtime/component/schedule.hpp"
#include "runtime/component/worker_component.hpp"
#include "runtime/dds/message_types.hpp"
#include "runtime/dds/reader.hpp"
#include "runtime/dds/stamp.hpp"
#include "runtime/dds/writer.hpp"
#include "sim/conversions.hpp"
#include "sim/episode.hpp"
#include "sim/world_file.hpp"

namespace gpmppi::sim {

namespace rt = gpmppi::runtime;
using rt::to_stamp;
using Clock = std::chrono::steady_clock;

namespace {

std::string resolve(const std::string& path, const std::string& base_dir) {
  std::filesystem::path p(path);
  if (p.is_relative() && !base_dir.empty()) p = std::filesystem::path(base_dir) / p;
  return p.string();
}

World load(const std::string& path) {
  try {
    return load_world(path);
  } catch (const WorldError& e) {
    throw rt::ConfigError(std::string("sim.world: ") + e.what());
  }
}

}  // namespace

std::vector<std::string> SimComponent::Params::validate() const {
  rt::Violations v("sim");
  // control_hz: below 1 Hz a tick is no control loop, and 1e-300 Hz overflowed the period.
  config::check_ranges(*this, v);
  v.require(!world.empty(), "world", world, "a world file");
  for (const auto& [name, pose] : {std::pair{"start", start}, std::pair{"goal", goal}}) {
    v.require(std::abs(pose.x) <= rt::kWorldExtent && std::abs(pose.y) <= rt::kWorldExtent, name,
              pose, kPoseRule);
  }
  v.flat(lidar.validate());
  v.flat(base.validate());
  v.flat(episode.validate());
  return v.take();
}

std::vector<std::string> SimComponent::Params::check_files(const std::string& base_dir) const {
  std::vector<std::string> errors;
  try {
    load(resolve(world, base_dir));
  } catch (const rt::ConfigError& e) {
    errors.push_back(e.what());
  }
  return errors;
}

namespace {

struct Sim final : rt::WorkerComponent {
  Sim(rt::Context& c, const SimComponent::Params& p)
      // Diagnostics' cycles: ticks done; rejected: commands refused
      : WorkerComponent(c, "sim"),
        params_(with_paths(p, c.base_dir)),
        scene(load(params_.world)),
        lidar(p.lidar, static_cast<std::uint64_t>(p.seed)),
        drive(p.base, BaseState{p.start.x, p.start.y, p.start.yaw, 0, 0}),
        episode(p.episode, {p.goal.x, p.goal.y, p.goal.yaw}),
        clock(c.runtime, rt::renamed(rt::topics::kClock, c.topic("clock", SimComponent::topics()))),
        odom(c.runtime, rt::renamed(rt::topics::kOdom, c.topic("odom", SimComponent::topics()))),
        points(c.runtime,
               rt::renamed(rt::topics::kPoints, c.topic("points", SimComponent::topics()))),
        goal(c.runtime, rt::renamed(rt::topics::kGoal, c.topic("goal", SimComponent::topics()))),
        cmd(c.runtime, rt::renamed(rt::topics::kCmdVel, c.topic("cmd_vel", SimComponent::topics())),
            worker_.waker()),
        episode_end(c.runtime, rt::topics::kEpisode) {
    if (!scene.movers().empty()) movers.emplace(c.runtime, rt::topics::kMovers);
  }
  void run() override;
  void publish_goal();
  bool wait_for_readers();
  void publish_tick(std::uint64_t k, std::int64_t stamp_ns, const BaseState& state,
                    std::uint32_t* scan_seq);
  void drain(double t);
  bool wait_for_command(std::uint64_t k, double t);
  void show_progress(double t, const BaseState& state) const;
  void finish(Outcome ended);

  // The world relative to the launch file.
  static SimComponent::Params with_paths(SimComponent::Params p, const std::string& base_dir) {
    p.world = resolve(p.world, base_dir);
    return p;
  }

  const SimComponent::Params params_;
  Scene scene;
  Lidar lidar;
  DiffDrive drive;
  Episode episode;
  std::vector<LidarPoint> cloud;
  rt::Writer<gpmppi_msgs::msg::Clock> clock;
  rt::Writer<gpmppi_msgs::msg::Odometry> odom;
  rt::Writer<gpmppi_msgs::msg::PointCloud> points;
  rt::Writer<gpmppi_msgs::msg::Goal> goal;
  rt::Reader<geometry_msgs::msg::Twist> cmd;
  rt::Writer<gpmppi_msgs::msg::Episode> episode_end;
  std::optional<rt::Writer<visualization_msgs::msg::MarkerArray>> movers;  // a world with movers
  visualization_msgs::msg::MarkerArray mover_markers;
  std::uint64_t commands = 0, rejected = 0;
  std::uint64_t ticks = 0;  // done
  double last_t = 0;        // the last tick's time [s]
  double distance = 0;
  rt::Log log{"sim"};
};
}  // namespace

rt::ComponentPtr SimComponent::make(rt::Context& context, const Params& params) {
  return rt::make_component<Sim>(context, params);
}

const rt::TopicKeys& SimComponent::topics() {
  static const rt::TopicKeys topics{
      {"clock", std::string(rt::ros_name(rt::topics::kClock.name))},
      {"odom", std::string(rt::ros_name(rt::topics::kOdom.name))},
      {"points", std::string(rt::ros_name(rt::topics::kPoints.name))},
      {"goal", std::string(rt::ros_name(rt::topics::kGoal.name))},
      {"cmd_vel", std::string(rt::ros_name(rt::topics::kCmdVel.name))}};
  return topics;
}

void Sim::run() {
  const auto period_ns = static_cast<std::int64_t>(std::llround(1e9 / params_.control_hz));
  const double dt = period_ns * 1e-9;
  publish_goal();
  const auto ticks_per_second =
      static_cast<std::uint64_t>(std::max(1.0, std::round(params_.control_hz)));
  if (lockstep() && !wait_for_readers()) return;
  auto next_tick = Clock::now();
  std::uint32_t scan_seq = 0;
  Outcome ended = Outcome::kStopped;  // unless the episode or the lockstep ends it
  for (std::uint64_t k = 0; !worker_.cancelled(); ++k) {
    const std::int64_t stamp_ns = static_cast<std::int64_t>(k) * period_ns;
    const double t = stamp_ns * 1e-9;
    const BaseState state = drive.state();
    const bool scan_tick = k % static_cast<std::uint64_t>(params_.scan_every) == 0;
    ++ticks;
    last_t = t;
    scene.place_movers(t);
    publish_tick(k, stamp_ns, state, scan_tick ? &scan_seq : nullptr);
    const Outcome outcome = episode.update(t, state, scene);
    if (outcome != Outcome::kRunning) {
      ended = outcome;
      break;
    }
    if (lockstep()) {
      if (!wait_for_command(k, t)) {
        if (!worker_.cancelled()) ended = Outcome::kStalled;
        break;
      }
    } else {
      // A stop ends the wait; the loop's condition then ends the run.
      pace(next_tick, std::chrono::nanoseconds(period_ns), log, "ticks", [&] { drain(t); });
    }
    report().stats.cycles = ticks;
    report().stats.rejected = rejected;
    report().tick(stamp_ns);
    if ((k + 1) % ticks_per_second == 0) {
      show_progress(t, state);
      // Fast DDS now and then fails to hand a latched sample to a late reader (eProsima/Fast-DDS
      // issue 3822); once a second again keeps a realtime stack from waiting for ever.
      if (!lockstep()) publish_goal();
    }
    drive.step(t, dt);
    const BaseState& n = drive.state();
    distance += std::hypot(n.x - state.x, n.y - state.y);
  }
  if (params_.progress) std::fprintf(stderr, "\n");
  finish(ended);
  if (params_.exit_on_end && !worker_.cancelled()) {
    // The launcher exports its pid to its children; alone, this process is the launcher.
    const char* launcher = std::getenv("GPMPPI_LAUNCHER_PID");
    ::kill(launcher ? static_cast<pid_t>(std::atol(launcher)) : ::getpid(), SIGTERM);
  }
}

void Sim::publish_goal() {
  goal.publish([&](gpmppi_msgs::msg::Goal& g) {
    to_message(params_.goal.x, params_.goal.y, params_.goal.yaw, 1, g);
  });
}

// Tick 0 must not be published before every reader listens: a reader that matches later misses
// it (volatile QoS), never answers, and the run stalls. Waits for a cmd_vel writer, then until the
// matches of the sim's writers have not changed for a moment (under DDS-Security each match
// waits for a handshake, and they came in over a second). False when stopped.
bool Sim::wait_for_readers() {
  const auto give_up = Clock::now() + rt::to_duration(params_.lockstep_deadline);
  while (cmd.matched_writers() < 1 && Clock::now() < give_up) {
    if (!worker_.wait_for(std::chrono::milliseconds(10))) return false;
  }
  const auto matches = [&] {
    return std::array{clock.matched_readers(), odom.matched_readers(), points.matched_readers(),
                      goal.matched_readers()};
  };
  auto seen = matches();
  auto unchanged_since = Clock::now();
  while (Clock::now() - unchanged_since < std::chrono::milliseconds(300) &&
         Clock::now() < give_up) {
    if (!worker_.wait_for(std::chrono::milliseconds(10))) return false;
    if (const auto now_seen = matches(); now_seen != seen) {
      seen = now_seen;
      unchanged_since = Clock::now();
    }
  }
  cmd.take([](const geometry_msgs::msg::Twist&, const rt::SampleMeta&) {});  // none is ours yet
  return true;
}

// Clock and odometry of tick k, and a scan numbered *scan_seq when given (then counted on).
void Sim::publish_tick(std::uint64_t k, std::int64_t stamp_ns, const BaseState& state,
                       std::uint32_t* scan_seq) {
  clock.publish([&](gpmppi_msgs::msg::Clock& c) {
    to_stamp(stamp_ns, c.stamp());
    c.tick(static_cast<std::uint32_t>(k));
    c.scan_tick(scan_seq ? 1 : 0);
  });
  odom.publish([&](gpmppi_msgs::msg::Odometry& o) { to_message(state, stamp_ns, o); });
  if (!scan_seq) return;
  lidar.scan(scene, state.x, state.y, state.yaw, *scan_seq, cloud);
  points.publish([&](gpmppi_msgs::msg::PointCloud& c) {
    to_message(cloud, state, lidar.params().mount_height, stamp_ns, *scan_seq, c);
  });
  if (movers) {
    to_markers(scene.movers(), stamp_ns, "odom", mover_markers);
    movers->write(mover_markers);
  }
  ++*scan_seq;
}

// Applies every command received so far; in lockstep each one is the command of one tick.
void Sim::drain(double t) {
  cmd.take([&](const geometry_msgs::msg::Twist& twist, const rt::SampleMeta&) {
    ++commands;
    double v = 0, w = 0;
    if (!from_message(twist, v, w)) {
      ++rejected;
      drive.command(NAN, NAN, t);  // refused: the base stops
      return;
    }
    drive.command(v, w, t);
  });
}

// Lockstep: never advance before the command for tick k has arrived. False when stopped, or
// when none came within the deadline (said on the log).
bool Sim::wait_for_command(std::uint64_t k, double t) {
  const auto deadline = Clock::now() + rt::to_duration(params_.lockstep_deadline);
  drain(t);
  while (commands <= k && Clock::now() < deadline) {
    if (!worker_.wait_until(deadline)) break;
    drain(t);
  }
  if (worker_.cancelled()) return false;
  if (commands > k) return true;
  log.say(
      "lockstep tick %llu (t = %.3f s): no rt/cmd_vel within %.1f s; "
      "waiting for the planner's command for this tick, stopping",
      static_cast<unsigned long long>(k), t, params_.lockstep_deadline);
  return false;
}

void Sim::show_progress(double t, const BaseState& state) const {
  if (!params_.progress) return;
  const double left = std::hypot(params_.goal.x - state.x, params_.goal.y - state.y);
  const int filled = static_cast<int>(20 * std::min(1.0, t / params_.episode.time_limit));
  std::fprintf(stderr, "\rsim: [%-20.*s] t = %5.1f s, %5.1f m travelled, %4.1f m to the goal ",
               filled, "####################", t, distance, left);
}

// Says how the episode ended, and publishes its end for the recorder and the tools that score
// runs (gpmppi run, bench table1): before the launch ends, the recorder must have it.
void Sim::finish(Outcome ended) {
  const auto end_ns = static_cast<std::int64_t>(std::llround(last_t * 1e9));
  report().stats.cycles = ticks;
  report().stats.rejected = rejected;
  report().publish(end_ns);
  log.say("%s at t = %.2f s, %.2f m travelled, %llu commands (%llu refused)", to_string(ended),
          last_t, distance, static_cast<unsigned long long>(commands),
          static_cast<unsigned long long>(rejected));
  episode_end.publish([&](gpmppi_msgs::msg::Episode& e) {
    to_message(EpisodeEnd{ended, last_t, distance, commands, rejected}, e);
  });
  episode_end.wait_for_acknowledgments(std::chrono::seconds(2));
}

}  // namespace gpmppi::sim
