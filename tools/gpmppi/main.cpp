// gpmppi: the one command-line program of the stack (README.md, The command line).

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>

#include "bench_costmap.hpp"
#include "bench_dds.hpp"
#include "bench_lidar.hpp"
#include "bench_mcap.hpp"
#include "bench_mppi.hpp"
#include "bench_realtime.hpp"
#include "bench_sgp.hpp"
#include "bench_table1.hpp"
#include "bench_worlds.hpp"
#include "launch_command.hpp"
#include "mcap_commands.hpp"
#include "missions.hpp"
#include "runtime/registry.hpp"
#include "signals.hpp"
#include "topic_command.hpp"
#include "world_command.hpp"

namespace {

std::string default_launch_dir() {
#ifdef GPMPPI_SOURCE_DIR
  return std::string(GPMPPI_SOURCE_DIR) + "/launch_cfg";
#else
  return "launch_cfg";
#endif
}

void add_domain_options(CLI::App* app, int& domain, std::string& transport) {
  app->add_option("--domain,-d", domain, "DDS domain id (0..232)")
      ->envname("GPMPPI_DOMAIN_ID")
      ->check(CLI::Range(0, 232));
  app->add_option("--transport", transport, "loopback, loopback-udp or udp")
      ->check(CLI::IsMember({"loopback", "loopback-udp", "udp"}));
}

}  // namespace

int main(int argc, char** argv) {
  gpmppi::tools::block_shutdown_signals();

  CLI::App app{"gpmppi: GP-MPPI navigation on Fast DDS components"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "help for every sub-command");

  // launch
  gpmppi::tools::LaunchOptions launch;
  int launch_domain = -1;
  std::string launch_process;
  auto* launch_cmd = app.add_subcommand("launch", "run a launch file, composed or split");
  launch_cmd->add_option("file", launch.file, "launch file (YAML, docs/design.md, Launch files)")
      ->required();
  launch_cmd->add_flag("--composed", launch.composed, "run every process entry in this process");
  launch_cmd
      ->add_option("--domain,-d", launch_domain,
                   "DDS domain id, overrides the file and GPMPPI_DOMAIN_ID")
      ->check(CLI::Range(0, 232));
  launch_cmd->add_option("--transport", launch.transport, "loopback, loopback-udp or udp")
      ->check(CLI::IsMember({"loopback", "loopback-udp", "udp"}));
  launch_cmd->add_option("--duration", launch.duration,
                         "stop after this many seconds (0: on SIGINT)");
  std::string launch_mode;
  launch_cmd->add_option("--mode", launch_mode, "realtime or lockstep, overrides the file")
      ->check(CLI::IsMember({"realtime", "lockstep"}));
  launch_cmd->add_option("--process", launch_process, "run only this process entry")
      ->group("");  // internal: how the launcher starts its children

  // run
  double run_duration = 900;
  auto* run_cmd = app.add_subcommand(
      "run",
      "the main job: GP-MPPI RM on Maze #1 MU1, composed, in lockstep; pictures and an MCAP");
  run_cmd->add_option("--duration", run_duration, "give up after this many wall seconds");

  // topic
  gpmppi::tools::TopicOptions topic;
  auto* topic_cmd = app.add_subcommand("topic", "inspect the topics of a running system");
  topic_cmd->require_subcommand(1);
  auto* list_cmd =
      topic_cmd->add_subcommand("list", "topics seen on the domain, with type and peers");
  add_domain_options(list_cmd, topic.domain, topic.transport);
  list_cmd->add_option("--wait", topic.wait, "seconds of discovery");
  auto* echo_cmd = topic_cmd->add_subcommand("echo", "print the messages of a topic");
  add_domain_options(echo_cmd, topic.domain, topic.transport);
  echo_cmd->add_option("topic", topic.topic, "topic, e.g. /gpmppi/odom or rt/cmd_vel")->required();
  echo_cmd->add_option("--count,-n", topic.count, "stop after this many messages");
  echo_cmd->add_option("--duration", topic.duration, "stop after this many seconds");
  auto* hz_cmd = topic_cmd->add_subcommand("hz", "measure the rate of a topic");
  add_domain_options(hz_cmd, topic.domain, topic.transport);
  hz_cmd->add_option("topic", topic.topic, "topic, e.g. /gpmppi/points")->required();
  hz_cmd->add_option("--window,-w", topic.window, "intervals in the moving window")
      ->check(CLI::PositiveNumber);
  hz_cmd->add_option("--duration", topic.duration, "stop after this many seconds");

  // bench
  auto* bench_cmd = app.add_subcommand("bench", "performance benchmarks");
  bench_cmd->require_subcommand(1);
  gpmppi::tools::BenchDdsOptions bench_dds;
  auto* dds_cmd = bench_cmd->add_subcommand("dds", "DDS latency and throughput, 4 KiB … 4 MiB");
  dds_cmd->add_option("--samples", bench_dds.samples, "latency samples per payload and path");
  dds_cmd->add_option("--domain", bench_dds.domain, "DDS domain id")->check(CLI::Range(0, 232));
  dds_cmd->add_option("--output,-o", bench_dds.output,
                      "also write the table to this markdown file");
  dds_cmd->add_option("--role", bench_dds.role, "")->group("");  // internal: the remote reader

  // world
  auto* world_cmd = app.add_subcommand("world", "inspect, convert or generate world files");
  world_cmd->require_subcommand(1);
  std::string world_in, world_out;
  auto* info_cmd = world_cmd->add_subcommand("info", "shapes and bounds of a world file");
  info_cmd->add_option("file", world_in, ".yaml, .world/.sdf or .csv tree table")->required();
  auto* convert_cmd = world_cmd->add_subcommand("convert", "write a world as the project's YAML");
  convert_cmd->add_option("input", world_in, ".yaml, .world/.sdf or .csv tree table")->required();
  convert_cmd->add_option("output", world_out, "the .yaml to write")->required();
  gpmppi::sim::ForestParams forest;
  auto* forest_cmd = world_cmd->add_subcommand("forest", "generate a random forest of trunks");
  forest_cmd->add_option("output", world_out, "the .yaml to write")->required();
  forest_cmd->add_option("--min-x", forest.min_x, "area [m]");
  forest_cmd->add_option("--min-y", forest.min_y, "area [m]");
  forest_cmd->add_option("--max-x", forest.max_x, "area [m]");
  forest_cmd->add_option("--max-y", forest.max_y, "area [m]");
  forest_cmd->add_option("--density", forest.density, "trees per m^2")->check(CLI::PositiveNumber);
  forest_cmd->add_option("--min-radius", forest.min_radius, "[m]")->check(CLI::PositiveNumber);
  forest_cmd->add_option("--max-radius", forest.max_radius, "[m]")->check(CLI::PositiveNumber);
  forest_cmd->add_option("--seed", forest.seed, "random seed");
  gpmppi::sim::MazeParams maze;
  auto* maze_cmd = world_cmd->add_subcommand(
      "maze", "generate a walled maze with U-shaped dead ends, one across the way to the goal");
  maze_cmd->add_option("output", world_out, "the .yaml to write")->required();
  maze_cmd->add_option("--size", maze.size, "side of the square arena [m]")
      ->check(CLI::PositiveNumber);
  maze_cmd->add_option("--traps", maze.traps, "U-shaped dead ends")->check(CLI::PositiveNumber);
  maze_cmd->add_option("--walls", maze.walls, "straight walls")->check(CLI::NonNegativeNumber);
  maze_cmd->add_option("--seed", maze.seed, "random seed");

  // render
  gpmppi::tools::RenderOptions render;
  std::vector<double> render_start, render_goal;
  auto* render_cmd = app.add_subcommand("render", "PNG top view of a world and a trajectory");
  render_cmd->add_option("world", render.world, "world file")->required();
  render_cmd->add_option("--output,-o", render.output, "PNG to write");
  render_cmd->add_option("--trajectory,-t", render.trajectory, "CSV with x, y (and mode) columns");
  render_cmd->add_option("--start", render_start, "x y yaw")->expected(3);
  render_cmd->add_option("--goal", render_goal, "x y yaw")->expected(3);
  std::vector<double> render_costmap;
  render_cmd
      ->add_option("--costmap-at", render_costmap,
                   "x y yaw: overlay the costmap of one simulated scan from there")
      ->expected(3);
  render_cmd->add_option("--scale", render.pixels_per_meter, "pixels per metre")
      ->check(CLI::Range(1.0, 200.0));
  render_cmd->add_option("--title", render.title, "caption");

  int lidar_scans = 200;
  auto* lidar_cmd = bench_cmd->add_subcommand("lidar", "VLP-16 scan time in Forest #1 and Maze #1");
  lidar_cmd->add_option("--scans", lidar_scans, "scans per world")->check(CLI::PositiveNumber);

  int mppi_cycles = 300, mppi_threads = 2;
  auto* mppi_cmd = bench_cmd->add_subcommand("mppi", "ms per MPPI cycle for M x N configurations");
  mppi_cmd->add_option("--cycles", mppi_cycles, "cycles per configuration")
      ->check(CLI::PositiveNumber);
  mppi_cmd->add_option("--threads", mppi_threads, "worker threads")->check(CLI::Range(1, 64));

  int costmap_scans = 50;
  double drive_minutes = 10;
  auto* costmap_cmd =
      bench_cmd->add_subcommand("costmap", "costmap stages per scan, memory on a long drive");
  costmap_cmd->add_option("--scans", costmap_scans, "scans per world")->check(CLI::PositiveNumber);
  costmap_cmd->add_option("--drive-minutes", drive_minutes, "simulated minutes of driving")
      ->check(CLI::NonNegativeNumber);

  double mcap_seconds = 60, mcap_big_gb = 1.0;
  auto* mcap_bench_cmd =
      bench_cmd->add_subcommand("mcap", "recording cost per compression, read speed, index time");
  mcap_bench_cmd->add_option("--seconds", mcap_seconds, "seconds of recorded traffic")
      ->check(CLI::PositiveNumber);
  mcap_bench_cmd
      ->add_option("--big-gb", mcap_big_gb, "size of the file whose index is timed (0: skip)")
      ->check(CLI::NonNegativeNumber);

  gpmppi::tools::Table1Options table1;
  auto* table1_cmd = bench_cmd->add_subcommand(
      "table1", "the paper's Table I: trials of every controller on every mission, lockstep");
  table1_cmd->add_option("--trials", table1.trials, "trials per mission and controller")
      ->check(CLI::PositiveNumber);
  table1_cmd->add_option("--first-seed", table1.first_seed, "seed of the first trial")
      ->check(CLI::PositiveNumber);
  table1_cmd->add_option("--missions", table1.missions, "missions to run (default: all)")
      ->check(CLI::IsMember(gpmppi::tools::mission_names()));
  table1_cmd->add_option("--controllers", table1.controllers, "controllers to run (default: all)")
      ->check(CLI::IsMember(gpmppi::tools::controllers()));
  table1_cmd->add_option("--jobs,-j", table1.jobs, "trials run at once")->check(CLI::Range(1, 32));
  table1_cmd->add_option("-o,--output", table1.output, "folder (default out/table1)");
  table1_cmd->add_option("--planner", table1.planner_params,
                         "extra planner params for every trial, e.g. \"preset: paper\" or \"mppi: "
                         "{crash_cost: 2000}\"");
  table1_cmd->add_option("--costmap", table1.costmap_params,
                         "extra costmap params for every trial, e.g. \"inflation_radius: 0.22\"");
  table1_cmd->add_flag("--score-only", table1.score_only,
                       "score the trials already in the folder, run nothing");

  gpmppi::tools::WorldsOptions worlds;
  auto* worlds_cmd = bench_cmd->add_subcommand(
      "worlds", "generated forests and mazes with U dead ends: success rate, failures pictured");
  worlds_cmd->add_option("--worlds", worlds.worlds, "worlds to generate and run")
      ->check(CLI::PositiveNumber);
  worlds_cmd->add_option("--first-seed", worlds.first_seed, "seed of the first world")
      ->check(CLI::PositiveNumber);
  worlds_cmd->add_option("--controllers", worlds.controllers, "controllers to run")
      ->check(CLI::IsMember(gpmppi::tools::controllers()));
  worlds_cmd->add_option("--jobs,-j", worlds.jobs, "trials run at once")->check(CLI::Range(1, 32));
  worlds_cmd->add_option("-o,--output", worlds.output, "folder (default out/worlds)");
  worlds_cmd->add_option("--planner", worlds.planner_params,
                         "extra planner params for every trial, as bench table1 takes them");

  double realtime_seconds = 150;
  auto* realtime_cmd = bench_cmd->add_subcommand(
      "realtime", "GP-MPPI RM on MU1 in realtime: missed cycles, per-stage latency p50/p99");
  realtime_cmd->add_option("--seconds", realtime_seconds, "watch for at most this long")
      ->check(CLI::PositiveNumber);

  int sgp_scans = 3;
  auto* sgp_cmd = bench_cmd->add_subcommand("sgp", "the GP-subgoal recommender's stages per scan");
  sgp_cmd->add_option("--scans", sgp_scans, "scans per world and mode")->check(CLI::PositiveNumber);
  std::vector<std::string> sgp_modes{"fixed", "hyper", "full"};
  sgp_cmd->add_option("--modes", sgp_modes, "fit modes to run")
      ->check(CLI::IsMember({"fixed", "hyper", "full"}));

  // record, play
  gpmppi::tools::RecordOptions rec;
  auto* record_cmd =
      app.add_subcommand("record", "record topics to an MCAP file (Foxglove opens it)");
  record_cmd->add_option("topics", rec.topics,
                         "topics to record (/gpmppi/points or rt/gpmppi/points)");
  record_cmd->add_option("-o,--output", rec.output, "the MCAP file");
  record_cmd->add_flag("--all", rec.all, "every topic of the stack (the default without topics)");
  record_cmd->add_option("--regex", rec.regex, "topics whose name matches");
  record_cmd->add_option("--compression", rec.compression, "chunk compression")
      ->check(CLI::IsMember({"zstd", "lz4", "none"}));
  record_cmd->add_option("--max-size", rec.max_size_mb, "start a new file beyond this many MB")
      ->check(CLI::NonNegativeNumber);
  record_cmd->add_option("--max-duration", rec.max_duration_s, "start a new file after this many s")
      ->check(CLI::NonNegativeNumber);
  record_cmd->add_option("--duration", rec.duration, "stop after this many seconds (0: on Ctrl-C)");
  add_domain_options(record_cmd, rec.domain, rec.transport);

  gpmppi::tools::PlayOptions play;
  auto* play_cmd =
      app.add_subcommand("play", "publish the topics of an MCAP file with their timing");
  play_cmd->add_option("file", play.file, "the MCAP file")->required()->check(CLI::ExistingFile);
  play_cmd->add_option("--rate", play.rate, "speed factor")->check(CLI::PositiveNumber);
  play_cmd->add_flag("--loop", play.loop, "start again at the end");
  play_cmd->add_option("--start-offset", play.start_offset, "seconds into the recording")
      ->check(CLI::NonNegativeNumber);
  play_cmd->add_option("--topics", play.topics, "only these topics (as the file names them)");
  play_cmd->add_flag("--clock", play.clock, "publish rt/gpmppi/clock from the log times");
  play_cmd->add_flag("--pause", play.paused, "start paused: Enter publishes one message, r runs");
  play_cmd->add_flag("--lockstep", play.lockstep,
                     "stand in for the sim: Goal, then each tick's Clock, Odometry, PointCloud, "
                     "waiting for rt/cmd_vel between ticks");
  add_domain_options(play_cmd, play.domain, play.transport);

  std::string mcap_file;
  auto* mcap_cmd = app.add_subcommand("mcap", "look into MCAP files");
  mcap_cmd->require_subcommand(1);
  auto* mcap_info_cmd = mcap_cmd->add_subcommand("info", "topics, counts, time range, chunks");
  mcap_info_cmd->add_option("file", mcap_file, "the MCAP file")
      ->required()
      ->check(CLI::ExistingFile);

  auto* write_launch_cmd =
      app.add_subcommand("write-mission-launch-files",
                         "launch_cfg/<mission>_<controller>.yaml, as bench table1 runs them");
  write_launch_cmd->group("");  // for maintainers

  // components
  auto* components_cmd = app.add_subcommand("components", "list component types and their params");

  CLI11_PARSE(app, argc, argv);

  if (*launch_cmd) {
    if (launch_domain >= 0) launch.domain = launch_domain;
    if (!launch_process.empty()) launch.process = launch_process;
    if (!launch_mode.empty()) launch.mode = launch_mode;
    return gpmppi::tools::launch(launch);
  }
  if (*run_cmd) {
    // GP-MPPI RM on Maze #1 MU1, as launch_cfg/maze1_mu1_gp_mppi_rm.yaml, scored and drawn.
    const std::string dir = default_launch_dir() + "/";
    const auto& mission = gpmppi::tools::find_mission("maze1_mu1");
    gpmppi::tools::Trial trial = gpmppi::tools::launch_file_trial(mission, "gp_mppi_rm");
    trial.output = dir + trial.output;
    gpmppi::tools::LaunchOptions o;
    o.file = dir + gpmppi::tools::launch_file_stem(mission, "gp_mppi_rm") + ".yaml";
    o.composed = true;
    o.duration = run_duration;
    const int status = gpmppi::tools::launch(o);
    if (status != 0) return status;
    try {
      const auto r = gpmppi::tools::score(trial);
      std::printf(
          "\n%s, GP-MPPI RM: %s\n  distance %.2f m, time %.2f s, mean speed %.2f m/s, "
          "A_gp %.1f %% (control steps steered by a GP subgoal)\n",
          trial.mission.title.c_str(), r.outcome.c_str(), r.distance, r.time, r.mean_speed, r.a_gp);
      gpmppi::tools::render_trial(trial, r, dir, trial.output + ".png");
      gpmppi::tools::render_velocity_profile(trial, r, trial.output + "_velocity.png");
      std::printf(
          "  picture:    %s.png (orange: steering to a GP subgoal)\n"
          "  velocity:   %s_velocity.png\n"
          "  trajectory: %s.csv\n"
          "  recording:  %s.mcap (every topic; opens in Foxglove)\n",
          trial.output.c_str(), trial.output.c_str(), trial.output.c_str(), trial.output.c_str());
      return r.reached ? 0 : 1;
    } catch (const std::exception& e) {
      std::cerr << "gpmppi run: " << e.what() << "\n";
      return 1;
    }
  }
  if (*realtime_cmd) {
    return gpmppi::tools::bench_realtime(realtime_seconds, default_launch_dir() + "/");
  }
  if (*table1_cmd) return gpmppi::tools::bench_table1(table1, default_launch_dir() + "/");
  if (*worlds_cmd) return gpmppi::tools::bench_worlds(worlds, default_launch_dir() + "/");
  if (*write_launch_cmd) {
    return gpmppi::tools::write_mission_launch_files(default_launch_dir() + "/");
  }
  if (*record_cmd) {
    if (rec.all) rec.topics.clear();
    return gpmppi::tools::record(rec);
  }
  if (*play_cmd) return gpmppi::tools::play(play);
  if (*mcap_info_cmd) return gpmppi::tools::mcap_info(mcap_file);
  if (*list_cmd) return gpmppi::tools::topic_list(topic);
  if (*echo_cmd) return gpmppi::tools::topic_echo(topic);
  if (*hz_cmd) return gpmppi::tools::topic_hz(topic);
  if (*dds_cmd) return gpmppi::tools::bench_dds(bench_dds);
  if (*lidar_cmd) return gpmppi::tools::bench_lidar(lidar_scans);
  if (*costmap_cmd) return gpmppi::tools::bench_costmap(costmap_scans, drive_minutes);
  if (*mcap_bench_cmd) return gpmppi::tools::bench_mcap(mcap_seconds, mcap_big_gb);
  if (*sgp_cmd) return gpmppi::tools::bench_sgp(sgp_scans, sgp_modes);
  if (*mppi_cmd) return gpmppi::tools::bench_mppi(mppi_cycles, mppi_threads);
  if (*info_cmd) return gpmppi::tools::world_info(world_in);
  if (*convert_cmd) return gpmppi::tools::world_convert(world_in, world_out);
  if (*forest_cmd) return gpmppi::tools::world_forest(forest, world_out);
  if (*maze_cmd) return gpmppi::tools::world_maze(maze, world_out);
  if (*render_cmd) {
    if (render_start.size() == 3)
      render.start = {render_start[0], render_start[1], render_start[2]};
    if (render_goal.size() == 3) render.goal = {render_goal[0], render_goal[1], render_goal[2]};
    if (render_costmap.size() == 3) {
      render.costmap_at = {render_costmap[0], render_costmap[1], render_costmap[2]};
    }
    return gpmppi::tools::render(render);
  }
  if (*components_cmd) {
    const auto& registry = gpmppi::runtime::component_registry();
    for (const auto& type : registry.types()) {
      const auto* f = registry.find(type);
      std::cout << type << ": " << f->summary << "\n" << f->defaults();
    }
    return 0;
  }
  return 0;
}
