#include "missions/missions.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "command.hpp"
#include "mcap/reader.hpp"
#include "message_text.hpp"
#include "missions/domain_lease.hpp"
#include "mppi/guidance.hpp"
#include "mppi/kernels.hpp"
#include "planner/planner_component.hpp"
#include "render/chart.hpp"
#include "render/map_image.hpp"
#include "ros2_bridge/conversions.hpp"
#include "runtime/component/registry.hpp"
#include "runtime/dds/message_types.hpp"
#include "runtime/dds/stamp.hpp"
#include "runtime/dds/topics.hpp"
#include "signals.hpp"
#include "sim/world_file.hpp"

extern char** environ;

namespace gpmppi::tools {

namespace {

double deg(double rad) { return rad * 180.0 / M_PI; }

// x, y and the heading in degrees, as a launch file writes a pose: [x, y, 60deg].
YAML::Node pose(const std::array<double, 3>& p) {
  std::ostringstream yaw;
  yaw << deg(p[2]) << "deg";
  YAML::Node n;
  n.push_back(p[0]);
  n.push_back(p[1]);
  n.push_back(yaw.str());
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

}  // namespace

const std::vector<Mission>& missions() {
  static const std::vector<Mission> kMissions{
      {"forest1", "Forest #1", "worlds/forest1.yaml", {-5, -8, 0}, {20, 20, M_PI / 4}},
      {"maze1_mu1", "Maze #1 MU1", "worlds/maze1.yaml", {-5, -8, M_PI / 3}, {4, 4, M_PI / 4}},
      {"maze1_mu2", "Maze #1 MU2", "worlds/maze1.yaml", {-6, 8, 0}, {8, -8, 170 * M_PI / 180}},
  };
  return kMissions;
}

const Mission& find_mission(const std::string& name) {
  for (const Mission& m : missions()) {
    if (m.name == name) return m;
  }
  std::string known;
  for (const std::string& n : mission_names()) known += " " + n;
  throw std::invalid_argument("mission (" + name + ") must be one of:" + known);
}

std::vector<std::string> mission_names() {
  std::vector<std::string> names;
  for (const Mission& m : missions()) names.push_back(m.name);
  return names;
}

const std::vector<std::string>& controllers() { return mppi::controller_names(); }

namespace {

// base, then the extra params (a YAML map's contents, "preset: paper, crash_cost: 2000") over
// them, key by key.
YAML::Node with_extra(YAML::Node base, const std::string& extra) {
  if (extra.empty()) return base;
  for (const auto& entry : YAML::Load("{" + extra + "}")) {
    if (!entry.first.IsScalar()) {
      throw std::invalid_argument("params: a key must be a name, not a list or a map");
    }
    base[entry.first.Scalar()] = entry.second;
  }
  return base;
}

// The planner's: the controller and the trial's seed under the extra params.
YAML::Node planner_params(const Trial& t) {
  YAML::Node p;
  p["controller"] = t.controller;
  p["seed"] = t.seed;
  return with_extra(p, t.extra.planner);
}

YAML::Node costmap_params(const Trial& t) {
  return with_extra(YAML::Load("{resolution: 0.05, size_cells: 200}"), t.extra.costmap);
}

YAML::Node perception_params(const Trial& t) {
  return with_extra(YAML::Load("{inducing_points: 400, mode: fixed}"), t.extra.perception);
}

}  // namespace

bool params_ok(const std::vector<Trial>& trials, const std::string& label) {
  for (const Trial& t : trials) {
    std::vector<std::string> errors;
    const auto check = [&](const std::string& type, const std::string& option,
                           YAML::Node (*params)(const Trial&)) {
      try {
        const auto* factory = runtime::component_registry().find(type);
        for (const auto& e : factory->check(params(t), "")) {
          errors.push_back(option + ": " + e.message);
        }
      } catch (const std::exception& e) {  // YAML syntax, or a key that is not a name
        errors.push_back(option + ": " + e.what());
      }
    };
    check("planner", "--planner", planner_params);
    check("costmap", "--costmap", costmap_params);
    check("perception", "--perception", perception_params);
    for (const auto& e : errors) std::cerr << "gpmppi bench " << label << ": " << e << "\n";
    if (!errors.empty()) return false;
  }
  return true;
}

bool uses_perception(const std::string& controller) { return controller.rfind("gp_", 0) == 0; }

std::string world_path(const Mission& mission, const std::string& launch_dir) {
  return !mission.world.empty() && mission.world[0] == '/' ? mission.world
                                                           : launch_dir + mission.world;
}

std::string launch_yaml(const Trial& t, const std::string& launch_dir) {
  // Built as data, so that a path with ": " or "#" in it is quoted, not a broken file.
  auto component = [](const std::string& type, const YAML::Node& params, bool one_line = true) {
    YAML::Node c;
    c["type"] = type;
    c["params"] = params;
    if (one_line) c["params"].SetStyle(YAML::EmitterStyle::Flow);
    return c;
  };
  auto process = [](const std::string& name, std::vector<YAML::Node> components) {
    YAML::Node p;
    p["name"] = name;
    for (auto& c : components) p["components"].push_back(c);
    return p;
  };
  YAML::Node file;
  file["mode"] = t.realtime ? "realtime" : "lockstep";
  file["processes"].push_back(process(
      "nav", {component("costmap", costmap_params(t)), component("planner", planner_params(t))}));
  if (uses_perception(t.controller)) {
    file["processes"].push_back(
        process("perception", {component("perception", perception_params(t))}));
  }
  YAML::Node sim;
  sim["world"] = world_path(t.mission, launch_dir);
  sim["start"] = pose(t.mission.start);
  sim["goal"] = pose(t.mission.goal);
  sim["seed"] = t.seed;
  sim["time_limit"] = t.mission.time_limit;
  sim["stuck_time"] = kStuckTime;
  sim["exit_on_end"] = true;
  sim["progress"] = t.progress;
  file["processes"].push_back(process("sim", {component("sim", sim, false)}));
  YAML::Node recorder;
  recorder["output"] = t.output + ".mcap";
  if (!t.record_all) {
    // What scoring reads, and no ROS 2 views (a table's trials are scored, not viewed).
    std::string topics;
    for (const auto name :
         {runtime::topics::kEpisode.name, runtime::topics::kOdom.name, runtime::topics::kPlan.name,
          runtime::topics::kSubgoal.name, runtime::topics::kCostmap.name}) {
      topics += (topics.empty() ? "" : " ") + std::string(runtime::ros_name(name));
    }
    recorder["topics"] = topics;
    recorder["ros2_types"] = false;
  }
  file["processes"].push_back(process("recorder", {component("recorder", recorder)}));
  YAML::Emitter out;
  out << YAML::Comment(t.mission.title + ", " + t.controller +
                       ", in lockstep (--mode realtime for wall-clock time);")
      << YAML::Newline
      << YAML::Comment("split without --composed. Made by gpmppi (tools/gpmppi/missions/).")
      << YAML::Newline << file;
  return std::string(out.c_str()) + "\n";
}

int spawn_launch(const std::string& yaml, int domain, const std::string& log,
                 const std::vector<std::string>& extra, bool composed) {
  // A trial is a self-contained simulation: its discovery stays on this host.
  std::vector<std::string> args{"gpmppi",      "launch",  yaml, "--domain", std::to_string(domain),
                                "--transport", "loopback"};
  if (composed) args.push_back("--composed");
  args.insert(args.end(), extra.begin(), extra.end());
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

bool run_trials(const std::vector<Trial>& trials, int jobs, const std::string& label,
                const std::string& launch_dir) {
  struct Running {
    pid_t pid = -1;
    DomainLease domain;
  };
  std::vector<Running> running;
  std::size_t next = 0, done = 0;
  const auto t0 = std::chrono::steady_clock::now();
  auto progress = [&] {
    const int filled = static_cast<int>(30 * done / std::max<std::size_t>(1, trials.size()));
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "\r%s: [%-30.*s] %zu/%zu trials, %.0f s ", label.c_str(), filled,
                 "##############################", done, trials.size(), s);
    std::fflush(stderr);
  };
  bool interrupted = false;
  progress();
  while (done < trials.size() && !interrupted) {
    while (next < trials.size() && running.size() < static_cast<std::size_t>(jobs)) {
      std::optional<DomainLease> domain = DomainLease::take();
      if (!domain) break;  // other benches hold every domain: wait for one of ours or theirs
      const Trial& t = trials[next];
      const std::string yaml = t.output + ".yaml";
      std::ofstream(yaml) << launch_yaml(t, launch_dir);
      std::filesystem::remove(t.output + ".mcap");
      const pid_t pid = spawn_launch(yaml, domain->id(), t.output + ".log", {}, !t.realtime);
      running.push_back({pid, std::move(*domain)});
      ++next;
    }
    const int sig = wait_signal(std::chrono::steady_clock::now() + std::chrono::milliseconds(200));
    if (sig == SIGINT || sig == SIGTERM) interrupted = true;
    for (auto it = running.begin(); it != running.end();) {
      // The outcome is in the trial's files (scored after), not in the exit status.
      if (it->pid > 0 && waitpid(it->pid, nullptr, WNOHANG) != it->pid) {
        ++it;
        continue;
      }
      ++done;
      progress();
      it = running.erase(it);
    }
  }
  for (const Running& r : running) {
    kill(r.pid, SIGTERM);
    waitpid(r.pid, nullptr, 0);
  }
  std::fprintf(stderr, "\n");
  return !interrupted;
}

std::string launch_file_stem(const Mission& mission, const std::string& controller) {
  return mission.name + "_" + controller;
}

Trial launch_file_trial(const Mission& mission, const std::string& controller) {
  return {mission,
          controller,
          1,
          "../out/" + launch_file_stem(mission, controller),
          /*record_all=*/true,
          /*progress=*/true};
}

int write_mission_launch_files(const std::string& launch_dir) {
  for (const Mission& m : missions()) {
    for (const std::string& c : controllers()) {
      const std::string path = launch_dir + launch_file_stem(m, c) + ".yaml";
      std::ofstream(path) << launch_yaml(launch_file_trial(m, c), "");
      std::printf("wrote %s\n", path.c_str());
    }
  }
  return 0;
}

namespace {

// The last cycle's plan, for the last-seconds picture.
void take_plan(const gpmppi_msgs::msg::Plan& p, TrialResult::LastCycle& last) {
  last.time = 1e-9 * static_cast<double>(runtime::to_ns(p.source_stamp()));
  last.mode = static_cast<int>(p.mode());
  last.target = {p.target_x(), p.target_y()};
  last.term_costs.assign(p.term_costs().begin(), p.term_costs().end());
  last.lethal_share.assign(p.lethal_share().begin(), p.lethal_share().end());
  last.plan.clear();
  for (std::uint32_t i = 0; i < std::min<std::uint32_t>(p.count(), p.poses().size()); ++i) {
    last.plan.push_back({p.poses()[i].x(), p.poses()[i].y()});
  }
  last.rollouts.clear();
  const std::uint32_t steps = p.rollout_steps();
  for (std::uint32_t j = 0;
       steps > 0 && j < p.rollout_count() && (j + 1) * steps <= p.rollouts().size(); ++j) {
    auto& path = last.rollouts.emplace_back();
    for (std::uint32_t i = 0; i < steps; ++i) {
      const auto& q = p.rollouts()[j * steps + i];
      path.push_back({q.x(), q.y()});
    }
  }
}

// A subgoal: the frontiers chosen for the trajectory picture, the candidates for the last one.
void take_subgoal(const gpmppi_msgs::msg::Subgoal& sg, TrialResult& r) {
  const bool frontier = sg.status() == gpmppi_msgs::msg::Subgoal_Constants::FRONTIER;
  if (frontier) r.subgoals.push_back({sg.x(), sg.y()});
  r.last.candidates.clear();
  for (std::uint32_t i = 0;
       i < std::min<std::uint32_t>(sg.candidate_count(), sg.candidates().size()); ++i) {
    const auto& c = sg.candidates()[i];
    r.last.candidates.push_back({c.x(), c.y(), c.cost()});
  }
  r.last.selected = frontier ? static_cast<int>(sg.selected()) : -1;
}

// The costmap as the recording holds it, an OccupancyGrid (docs/ros2.md, Recordings).
void take_costmap(const nav_msgs::msg::OccupancyGrid& grid, TrialResult::LastCycle& last) {
  const auto& info = grid.info();
  const std::size_t n = static_cast<std::size_t>(info.width()) * info.height();
  if (n == 0 || n != grid.data().size()) return;
  last.costmap.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    last.costmap[i] = ros2_bridge::cost_of_occupancy(grid.data()[i]);
  }
  last.costmap_origin_x = info.origin().position().x();
  last.costmap_origin_y = info.origin().position().y();
  last.costmap_resolution = info.resolution();
  last.costmap_width = static_cast<int>(info.width());
  last.costmap_height = static_cast<int>(info.height());
}

std::array<double, 6> trajectory_row(const gpmppi_msgs::msg::Odometry& odom) {
  return {1e-9 * static_cast<double>(runtime::to_ns(odom.stamp())),
          odom.x(),
          odom.y(),
          odom.yaw(),
          odom.linear_velocity(),
          odom.angular_velocity()};
}

// Plans, one per tick, matched to the trajectory by the odometry stamp they planned from.
struct PlanTick {
  double t;
  int mode;
  float mean_speed;
};

// The sim's tick [s], from the trajectory's first two.
double tick_period(const Trajectory& trajectory) {
  return trajectory.size() > 1 ? trajectory[1][0] - trajectory[0][0] : 1 / 30.0;
}

void place_plans(const std::vector<PlanTick>& plan_ticks, TrialResult& r) {
  r.mode.assign(r.trajectory.size(), 0);
  r.mean_speed_plan.assign(r.trajectory.size(), 0.f);
  const double period = tick_period(r.trajectory);
  for (const PlanTick& tick : plan_ticks) {
    const auto k = static_cast<std::size_t>(std::llround(tick.t / period));
    if (k < r.mode.size()) {
      r.mode[k] = tick.mode;
      r.mean_speed_plan[k] = tick.mean_speed;
    }
  }
}

}  // namespace

TrialResult score(const Trial& trial) {
  TrialResult r;
  const std::string file = trial.output + ".mcap";
  mcap::Reader mcap(file);
  // Reused message to message (a Plan holds its whole horizon).
  eprosima::fastrtps::rtps::SerializedPayload_t payload;
  auto p = std::make_unique<gpmppi_msgs::msg::Plan>();
  auto sg = std::make_unique<gpmppi_msgs::msg::Subgoal>();
  nav_msgs::msg::OccupancyGrid grid;
  gpmppi_msgs::msg::Odometry odom;
  gpmppi_msgs::msg::Episode episode;
  bool ended = false;
  std::vector<PlanTick> plan_ticks;
  std::vector<std::byte> last_costmap;
  mcap.read({}, [&](const mcap::Channel& ch, const mcap::MessageView& m) {
    if (ch.topic == runtime::ros_name(runtime::topics::kOdom.name)) {
      if (runtime::from_cdr(m.data, m.size, odom, payload))
        r.trajectory.push_back(trajectory_row(odom));
    } else if (ch.topic == runtime::ros_name(runtime::topics::kEpisode.name)) {
      ended = runtime::from_cdr(m.data, m.size, episode, payload);
    } else if (ch.topic == runtime::ros_name(runtime::topics::kPlan.name)) {
      if (!runtime::from_cdr(m.data, m.size, *p, payload)) return;
      take_plan(*p, r.last);
      plan_ticks.push_back({r.last.time, r.last.mode, p->mean_speed()});
    } else if (ch.topic == runtime::ros_name(runtime::topics::kSubgoal.name)) {
      if (runtime::from_cdr(m.data, m.size, *sg, payload)) take_subgoal(*sg, r);
    } else if (ch.topic == runtime::ros_name(runtime::topics::kCostmap.name)) {
      // Only the last one is drawn: keep its bytes, decode it once after the read.
      last_costmap.assign(m.data, m.data + m.size);
    }
  });
  if (!ended) throw std::runtime_error(file + " holds no Episode: the trial did not end");
  if (r.trajectory.empty()) throw std::runtime_error(file + " holds no odometry");
  r.outcome = static_cast<sim::Outcome>(episode.outcome());
  r.time = episode.time();
  r.distance = episode.distance();
  r.mean_speed = r.time > 0 ? r.distance / r.time : 0;
  place_plans(plan_ticks, r);
  if (!last_costmap.empty() &&
      runtime::from_cdr(last_costmap.data(), last_costmap.size(), grid, payload)) {
    take_costmap(grid, r.last);
  }
  // The plans of the ticks before the last two. The last tick's is made after the episode ended,
  // and the one before it is published after its command, on which the sim steps to the end:
  // whether the recorder, stopped then, still has either depends on the machine's load.
  const double period = tick_period(r.trajectory);
  const long long last_counted = std::llround(r.time / period) - 2;
  std::size_t plans = 0, guided = 0;
  for (const PlanTick& tick : plan_ticks) {
    if (std::llround(tick.t / period) > last_counted) continue;
    ++plans;
    const auto mode = static_cast<std::uint32_t>(tick.mode);
    guided += mode == gpmppi_msgs::msg::Plan_Constants::RM ||
              mode == gpmppi_msgs::msg::Plan_Constants::SM;
  }
  r.a_gp = plans > 0 ? 100.0 * static_cast<double>(guided) / static_cast<double>(plans) : 0;
  return r;
}

Trajectory read_trajectory(const std::string& mcap_file) {
  Trajectory out;
  mcap::Reader mcap(mcap_file);
  mcap::ReadOptions o;
  o.topics = {std::string(runtime::ros_name(runtime::topics::kOdom.name))};
  eprosima::fastrtps::rtps::SerializedPayload_t payload;
  gpmppi_msgs::msg::Odometry odom;
  mcap.read(o, [&](const mcap::Channel&, const mcap::MessageView& m) {
    if (runtime::from_cdr(m.data, m.size, odom, payload)) out.push_back(trajectory_row(odom));
  });
  return out;
}

void write_trajectory_csv(const Trajectory& trajectory, const std::string& path) {
  std::ofstream out(path);
  out << "t,x,y,yaw,v,omega\n";
  out.precision(9);
  for (const auto& r : trajectory) {
    out << r[0] << "," << r[1] << "," << r[2] << "," << r[3] << "," << r[4] << "," << r[5] << "\n";
  }
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path);
}

void render_trial(const Trial& trial, const TrialResult& result, const std::string& launch_dir,
                  const std::string& png) {
  const sim::World world = sim::load_world(world_path(trial.mission, launch_dir));
  render::MapImage image(render::view_of(world));
  image.draw_world(world);
  image.draw_movers(world, result.trajectory.empty() ? 0 : result.trajectory.back()[0]);
  image.draw_points(result.subgoals, render::colors::kSubgoal, 0.08);
  std::vector<std::array<double, 2>> xy;
  for (const auto& row : result.trajectory) xy.push_back({row[1], row[2]});
  image.draw_path(xy, result.mode);
  const auto& s = trial.mission.start;
  const auto& g = trial.mission.goal;
  image.draw_pose(s[0], s[1], s[2], render::colors::kStart, "start");
  image.draw_pose(g[0], g[1], g[2], render::colors::kGoal, "goal");
  image.draw_legend({{"to the goal", render::colors::kPath},
                     {"to a GP subgoal", render::colors::kSubgoalPath},
                     {"GP subgoals", render::colors::kSubgoal}});
  image.draw_title(trial.mission.title + ", " + trial.controller + ": " + result.outcome_name());
  image.save_png(png);
}

namespace {
// What the last plan cost term by term, and which crash terms the rollouts paid: why it stood.
std::vector<std::string> term_lines(const TrialResult::LastCycle& last) {
  namespace k = mppi::kernels;
  if (last.term_costs.size() != k::kTerms || last.lethal_share.size() != k::kTerms) return {};
  return {term_costs_text(last.term_costs.data()), lethal_share_text(last.lethal_share.data())};
}
}  // namespace

void render_last_seconds(const Trial& trial, const TrialResult& result,
                         const std::string& launch_dir, const std::string& png) {
  constexpr double kSeconds = 10;   // of trajectory drawn
  constexpr double kHalfWidth = 6;  // [m] of the picture around where the robot ended
  const sim::World world = sim::load_world(world_path(trial.mission, launch_dir));
  const auto& end = result.trajectory.back();
  render::View view{end[1] - kHalfWidth, end[2] - kHalfWidth, end[1] + kHalfWidth,
                    end[2] + kHalfWidth + render::kTitleBandPixels / 50.0, 50};
  render::MapImage image(view);
  const TrialResult::LastCycle& last = result.last;
  if (!last.costmap.empty()) {
    image.draw_costmap(last.costmap_origin_x, last.costmap_origin_y, last.costmap_resolution,
                       last.costmap_width, last.costmap_height, last.costmap.data());
  }
  image.draw_world(world);
  image.draw_movers(world, end[0]);
  const render::Color rollout{0.35, 0.35, 0.35, 0.35}, plan{0.0, 0.75, 0.75, 1},
      candidate{0.60, 0.10, 0.70, 0.45};
  for (const auto& path : last.rollouts) image.draw_path_colored(path, rollout, 0.015);
  std::vector<std::array<double, 2>> tail;
  std::vector<int> mode;
  for (std::size_t k = 0; k < result.trajectory.size(); ++k) {
    if (result.trajectory[k][0] < end[0] - kSeconds) continue;
    tail.push_back({result.trajectory[k][1], result.trajectory[k][2]});
    mode.push_back(k < result.mode.size() ? result.mode[k] : 0);
  }
  image.draw_path(tail, mode, 0.05);
  image.draw_path_colored(last.plan, plan, 0.04);
  std::vector<std::array<double, 2>> others;
  for (std::size_t i = 0; i < last.candidates.size(); ++i) {
    if (static_cast<int>(i) != last.selected) {
      others.push_back({last.candidates[i][0], last.candidates[i][1]});
    }
  }
  image.draw_points(others, candidate, 0.06);
  if (last.selected >= 0 && last.selected < static_cast<int>(last.candidates.size())) {
    const auto& c = last.candidates[static_cast<std::size_t>(last.selected)];
    image.draw_points({{c[0], c[1]}}, render::colors::kSubgoal, 0.12);
  }
  image.draw_points({last.target}, render::colors::kGoal, 0.08);
  const auto& g = trial.mission.goal;
  image.draw_pose(g[0], g[1], g[2], render::colors::kGoal, "goal");
  image.draw_pose(end[1], end[2], end[3], render::colors::kStart, "robot");
  static const char* const kModes[] = {"to the goal", "SM: to the subgoal", "RM: to the subgoal"};
  const std::string mode_name = last.mode >= 0 && last.mode < 3 ? kModes[last.mode] : "?";
  image.draw_legend({{"sampled rollouts", rollout},
                     {"plan", plan},
                     {"last 10 s, to the goal", render::colors::kPath},
                     {"last 10 s, to a subgoal", render::colors::kSubgoalPath},
                     {"subgoal candidates", candidate},
                     {"chosen subgoal", render::colors::kSubgoal},
                     {"target", render::colors::kGoal}});
  char title[256];
  std::snprintf(title, sizeof title, "%s, %s, seed %d: %s at t = %.1f s, %s",
                trial.mission.title.c_str(), trial.controller.c_str(), trial.seed,
                result.outcome_name().c_str(), end[0], mode_name.c_str());
  image.draw_title(title);
  image.draw_notes(term_lines(last));
  image.save_png(png);
}

void render_velocity_profile(const Trial& trial, const TrialResult& result,
                             const std::string& png) {
  const double u_th =
      planner::PlannerComponent::Params{}.guidance.u_th;  // the missions' planners keep it
  render::Chart c;
  c.title = trial.mission.title + ", " + trial.controller + ": velocity";
  c.x_label = "t [s]";
  c.y_label = "[m/s]";
  c.max_x = std::max(1.0, result.trajectory.back()[0]);
  c.min_y = -0.2;
  c.max_y = 1.0;
  for (const auto& row : result.trajectory) {
    c.min_y = std::min(c.min_y, row[4] - 0.1);
    c.max_y = std::max(c.max_y, row[4] + 0.2);
  }
  render::Series v{"v", render::colors::kPath, {}}, mu{"mu_u", render::colors::kSubgoal, {}};
  for (std::size_t k = 0; k < result.trajectory.size(); ++k) {
    v.xy.push_back({result.trajectory[k][0], result.trajectory[k][4]});
    mu.xy.push_back({result.trajectory[k][0], result.mean_speed_plan[k]});
  }
  c.series = {v, mu};
  c.hlines.push_back({u_th, {"u_th", render::colors::kGoal, {}}});
  for (std::size_t k = 0; k < result.mode.size(); ++k) {
    if (result.mode[k] == 0) continue;
    const double t0 = result.trajectory[k][0];
    if (!c.shaded.empty() && std::abs(c.shaded.back()[1] - t0) < 0.05) {
      c.shaded.back()[1] = t0 + 1 / 30.0;
    } else {
      c.shaded.push_back({t0, t0 + 1 / 30.0});
    }
  }
  c.shade_label = "GP subgoal";
  c.save_png(png);
}

namespace {
const bool kWriteLaunchFiles =
    register_command("", "write-mission-launch-files", [](CLI::App& app) {
      auto* cmd =
          app.add_subcommand("write-mission-launch-files",
                             "launch_cfg/<mission>_<controller>.yaml, as bench table1 runs them");
      cmd->group("");  // for maintainers
      return Command{cmd, [] { return write_mission_launch_files(launch_dir()); }};
    });
}  // namespace

}  // namespace gpmppi::tools
