#include "bench/bench_worlds.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "command.hpp"
#include "missions/missions.hpp"
#include "render/map_image.hpp"
#include "sim/world_file.hpp"
#include "sim/world_generators.hpp"

namespace gpmppi::tools {

namespace fs = std::filesystem;

namespace {

constexpr double kForestHalfSide = 20;  // [m]: forests of 40 m x 40 m

// World k: forests at even k, their densities spread evenly over [0.1, 0.4]; mazes at odd k.
bool is_forest(int k) { return k % 2 == 0; }

Mission generate(int k, int worlds, int seed, const std::string& folder) {
  const std::string name = "world_" + std::to_string(k + 1);
  const std::string file = fs::absolute(folder + "/" + name + ".yaml").string();
  char title[128];
  sim::World world;
  sim::Endpoints ends;
  if (is_forest(k)) {
    const int forests = (worlds + 1) / 2;
    const double density = forests > 1 ? 0.1 + 0.3 * (k / 2) / (forests - 1) : 0.25;
    const double h = kForestHalfSide;
    world = sim::generate_forest(
        {-h, -h, h, h, density, 0.1, 0.3, 3.0, static_cast<std::uint64_t>(seed)});
    const auto e = sim::pick_endpoints(world, {-h, -h, h, h}, {}, static_cast<std::uint64_t>(seed));
    if (!e) {
      throw sim::WorldError(name + ": no start and goal with a drivable way between them");
    }
    ends = *e;
    std::snprintf(title, sizeof title, "forest %.2f trees/m^2, seed %d", density, seed);
  } else {
    sim::MazeParams p;
    p.seed = static_cast<std::uint64_t>(seed);
    const sim::Maze maze = sim::generate_maze(p);
    world = maze.world;
    ends = maze.ends;
    std::snprintf(title, sizeof title, "maze with U dead ends, seed %d", seed);
  }
  world.name = name;
  sim::save_world_yaml(world, file);
  return {name,
          title,
          file,
          {ends.start_x, ends.start_y, ends.start_yaw},
          {ends.goal_x, ends.goal_y, ends.goal_yaw}};
}

}  // namespace

int bench_worlds(const WorldsOptions& o, const std::string& launch_dir) {
  const std::string out = o.output.empty() ? launch_dir + "../out/worlds" : o.output;
  fs::create_directories(out);
  std::vector<Trial> trials;
  std::vector<std::string> kinds;  // of trials[i]'s world
  try {
    for (int k = 0; k < o.worlds; ++k) {
      const Mission m = generate(k, o.worlds, o.first_seed + k, out);
      for (const std::string& c : o.controllers) {
        Trial t{m, c, o.first_seed + k, fs::absolute(out + "/" + m.name + "_" + c).string()};
        t.planner_params = o.planner_params;
        trials.push_back(t);
        kinds.push_back(is_forest(k) ? "forest" : "maze");
      }
    }
  } catch (const sim::WorldError& e) {
    std::cerr << "gpmppi bench worlds: " << e.what() << "\n";
    return 2;
  }
  if (!params_ok(trials, "worlds")) return 2;
  if (!run_trials(trials, o.jobs, "worlds", launch_dir)) {
    std::cerr << "gpmppi bench worlds: interrupted\n";
    return 130;
  }

  // Tally per controller and kind of world; pictures of every trial that did not reach.
  struct Tally {
    int trials = 0, reached = 0, collided = 0;
  };
  std::map<std::string, std::map<std::string, Tally>> tally;  // [controller][kind or "all"]
  std::vector<std::string> failures, failures_close;
  std::ofstream csv(out + "/worlds.csv");
  csv << "world,kind,title,controller,outcome,distance,time,straight_line\n";
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const Trial& t = trials[i];
    TrialResult r;
    try {
      r = score(t);
    } catch (const std::exception& e) {
      std::cerr << "gpmppi bench worlds: " << e.what() << " (see " << t.output << ".log)\n";
      r.outcome.reset();
    }
    const auto& s = t.mission.start;
    const auto& g = t.mission.goal;
    csv << t.mission.name << "," << kinds[i] << ",\"" << t.mission.title << "\"," << t.controller
        << "," << r.outcome_name() << "," << r.distance << "," << r.time << ","
        << std::hypot(g[0] - s[0], g[1] - s[1]) << "\n";
    for (const std::string& key : {kinds[i], std::string("all")}) {
      Tally& c = tally[t.controller][key];
      ++c.trials;
      c.reached += r.reached();
      c.collided += r.outcome == sim::Outcome::kCollided;
    }
    if (!r.reached() && !r.trajectory.empty()) {
      render_trial(t, r, launch_dir, t.output + ".png");
      render_last_seconds(t, r, launch_dir, t.output + "_last_seconds.png");
      failures.push_back(t.output + ".png");
      failures_close.push_back(t.output + "_last_seconds.png");
    }
  }
  std::ostringstream md;
  md << o.worlds << " generated worlds (seeds " << o.first_seed << ".."
     << o.first_seed + o.worlds - 1
     << "): forests of 0.1-0.4 trees/m^2 and mazes with a U-shaped dead end across the way; "
        "start and goal 15-30 m apart.\n\n| controller | worlds | reached | collided | success |\n"
        "|---|---|---|---|---|\n";
  for (const auto& [controller, by_kind] : tally) {
    for (const char* kind : {"forest", "maze", "all"}) {
      if (!by_kind.count(kind)) continue;
      const Tally& c = by_kind.at(kind);
      char row[160];
      std::snprintf(row, sizeof row, "| %s | %s: %d | %d | %d | %.0f %% |\n", controller.c_str(),
                    kind, c.trials, c.reached, c.collided,
                    100.0 * c.reached / std::max(1, c.trials));
      md << row;
    }
  }
  std::ofstream(out + "/worlds.md") << md.str();
  std::cout << md.str();
  if (!failures.empty()) {
    render::contact_sheet(failures, 4, 400, out + "/failures.png");
    render::contact_sheet(failures_close, 4, 400, out + "/failures_last_seconds.png");
  }
  std::cout << "\nwrote " << out << "/worlds.md, worlds.csv, world_*.yaml"
            << (failures.empty() ? "" : ", failures.png, failures_last_seconds.png") << "\n";
  return 0;
}

namespace {
const bool kBenchWorlds = register_command("bench", "worlds", [](CLI::App& bench) {
  auto o = std::make_shared<WorldsOptions>();
  auto* cmd = bench.add_subcommand(
      "worlds", "generated forests and mazes with U dead ends: success rate, failures pictured");
  cmd->add_option("--worlds", o->worlds, "worlds to generate and run")->check(CLI::PositiveNumber);
  cmd->add_option("--first-seed", o->first_seed, "seed of the first world")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--controllers", o->controllers, "controllers to run")
      ->check(CLI::IsMember(controllers()));
  cmd->add_option("--jobs,-j", o->jobs, "trials run at once")->check(CLI::Range(1, 32));
  cmd->add_option("-o,--output", o->output, "folder (default out/worlds)");
  cmd->add_option("--planner", o->planner_params,
                  "extra planner params for every trial, as bench table1 takes them");
  return Command{cmd, [o] { return bench_worlds(*o, launch_dir()); }};
});
}  // namespace

}  // namespace gpmppi::tools
