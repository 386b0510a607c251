#include "bench/bench_worlds.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "command.hpp"
#include "missions/missions.hpp"
#include "planner/planner_component.hpp"
#include "render/map_image.hpp"
#include "sim/dynamic_generator.hpp"
#include "sim/field_generator.hpp"
#include "sim/space_time.hpp"
#include "sim/world_file.hpp"
#include "sim/world_generators.hpp"

namespace gpmppi::tools {

namespace fs = std::filesystem;

namespace {

constexpr double kForestHalfSide = 20;   // [m]: forests of 40 m x 40 m
constexpr double kFieldTimeLimit = 100;  // [s]: a field's way is about 10 m

// Mixed: forests at even k, their densities spread evenly over [0.1, 0.4]; mazes at odd k.
bool is_forest(int k) { return k % 2 == 0; }

// Field k: six fills 0.10..0.35 by turns, then the next of four smoothing rounds 1..4 (unsmoothed
// cells of 0.15 m at a fill of 0.15 or more left no way for the footprint in 1000 draws).
sim::FieldParams field_params(int k, int seed) {
  sim::FieldParams p;
  p.fill = 0.10 + 0.05 * (k % 6);
  p.smooth = 1 + (k / 6) % 4;
  p.seed = static_cast<std::uint64_t>(seed);
  return p;
}

struct Generated {
  Mission mission;
  std::string kind;    // forest, maze, field or dynamic
  std::string base;    // dynamic only: the forest, maze or field under the movers
  double way = 0;      // the shortest way for the footprint [m], fields and dynamic only
  double passage = 0;  // the widest square with a way through [m], fields only
  double arrival = 0;  // dynamic only: the earliest an ideal robot gets there [s], < 0 never
};

Generated generate(const std::string& kind, int k, int worlds, int seed,
                   const std::string& folder) {
  const std::string name = "world_" + std::to_string(k + 1);
  const std::string file = fs::absolute(folder + "/" + name + ".yaml").string();
  char title[128];
  Generated g;
  sim::World world;
  sim::Endpoints ends;
  if (kind == "dynamic") {
    sim::DynamicParams p;
    p.seed = static_cast<std::uint64_t>(seed);
    const sim::DynamicWorld d = sim::generate_dynamic(p);
    world = d.world;
    ends = d.ends;
    g.kind = "dynamic";
    g.base = d.base;
    // The way the movers leave: around the static obstacles alone.
    const sim::Bounds area = sim::bounds(world);
    g.way = sim::footprint_way_length(world, area, ends.start_x, ends.start_y, ends.start_yaw,
                                      ends.goal_x, ends.goal_y, 0.25, 0.22,
                                      d.base == "field" ? 0.05 : 0.1);
    if (d.base == "field") g.mission.time_limit = kFieldTimeLimit;
    sim::SpaceTimeParams st;
    st.time_limit = g.mission.time_limit;
    g.arrival = sim::earliest_arrival(world, area, ends.start_x, ends.start_y, ends.goal_x,
                                      ends.goal_y, st);
    std::snprintf(title, sizeof title, "%zu movers in a %s, seed %d", world.movers.size(),
                  d.base.c_str(), seed);
  } else if (kind == "field") {
    const sim::FieldParams p = field_params(k, seed);
    const sim::Field field = sim::generate_field(p);
    world = field.world;
    ends = field.ends;
    g.kind = "field";
    g.way = field.way_length;
    g.passage = field.passage;
    g.mission.time_limit = kFieldTimeLimit;
    std::snprintf(title, sizeof title, "field fill %.2f smooth %d, seed %d", p.fill, p.smooth,
                  seed);
  } else if (is_forest(k)) {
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
    g.kind = "forest";
    std::snprintf(title, sizeof title, "forest %.2f trees/m^2, seed %d", density, seed);
  } else {
    sim::MazeParams p;
    p.seed = static_cast<std::uint64_t>(seed);
    const sim::Maze maze = sim::generate_maze(p);
    world = maze.world;
    ends = maze.ends;
    g.kind = "maze";
    std::snprintf(title, sizeof title, "maze with U dead ends, seed %d", seed);
  }
  world.name = name;
  sim::save_world_yaml(world, file);
  g.mission.name = name;
  g.mission.title = title;
  g.mission.world = file;
  g.mission.start = {ends.start_x, ends.start_y, ends.start_yaw};
  g.mission.goal = {ends.goal_x, ends.goal_y, ends.goal_yaw};
  return g;
}

// The time score of a trial: reached x T_opt / clip(t, 2 T_opt, 8 T_opt), T_opt the shortest way
// at the base's top speed (full speed along the shortest way scores 0.5).
double time_score(bool reached, double time, double way, double top_speed) {
  if (!reached || !(way > 0)) return 0;
  const double t_opt = way / top_speed;
  return t_opt / std::clamp(time, 2 * t_opt, 8 * t_opt);
}

struct Tally {
  int trials = 0, reached = 0, collided = 0, struck = 0, stuck = 0, timed_out = 0;
  int crossable = 0;  // dynamic: trials on a world an ideal robot can cross
  double score = 0;
};
using Tallies = std::map<std::string, std::map<std::string, Tally>>;  // [controller][kind or all]

// Every generated world (of --only, when given) with every controller.
void plan_trials(const WorldsOptions& o, const std::string& out, std::vector<Trial>& trials,
                 std::vector<Generated>& worlds) {
  for (int k = 0; k < o.worlds; ++k) {
    if (!o.only.empty() && std::find(o.only.begin(), o.only.end(), k + 1) == o.only.end()) {
      continue;
    }
    const Generated g = generate(o.kind, k, o.worlds, o.first_seed + k, out);
    for (const std::string& c : o.controllers) {
      Trial t{g.mission, c, o.first_seed + k,
              fs::absolute(out + "/" + g.mission.name + "_" + c).string()};
      t.extra = o.extra;
      t.realtime = o.realtime;
      trials.push_back(t);
      worlds.push_back(g);
    }
  }
}

// Scores every trial into worlds.csv and the tallies per controller and kind of world, and
// draws every trial that did not reach: the whole run and its last seconds.
Tallies score_trials(const std::vector<Trial>& trials, const std::vector<Generated>& worlds,
                     const std::string& out, const std::string& launch_dir,
                     std::vector<std::string>& failures, std::vector<std::string>& failures_close) {
  const double top_speed = planner::PlannerComponent::Params{}.mppi.max_linear;
  Tallies tally;
  std::ofstream csv(out + "/worlds.csv");
  csv << "world,kind,title,controller,outcome,distance,time,straight_line,way,passage,score,"
         "arrival\n";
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
    const double score = time_score(r.reached(), r.time, worlds[i].way, top_speed);
    csv << t.mission.name << "," << worlds[i].kind << ",\"" << t.mission.title << "\","
        << t.controller << "," << r.outcome_name() << "," << r.distance << "," << r.time << ","
        << std::hypot(g[0] - s[0], g[1] - s[1]) << "," << worlds[i].way << "," << worlds[i].passage
        << "," << score << "," << worlds[i].arrival << "\n";
    std::vector<std::string> keys{worlds[i].kind, "all"};
    if (!worlds[i].base.empty()) keys.push_back(worlds[i].base);
    for (const std::string& key : keys) {
      Tally& c = tally[t.controller][key];
      ++c.trials;
      c.reached += r.reached();
      c.collided += r.outcome == sim::Outcome::kCollided;
      c.struck += r.outcome == sim::Outcome::kStruck;
      c.stuck += r.outcome == sim::Outcome::kStuck;
      c.timed_out += r.outcome == sim::Outcome::kTimedOut;
      c.score += score;
      c.crossable += worlds[i].arrival >= 0;
    }
    if (!r.reached() && !r.trajectory.empty()) {
      render_trial(t, r, launch_dir, t.output + ".png");
      render_last_seconds(t, r, launch_dir, t.output + "_last_seconds.png");
      failures.push_back(t.output + ".png");
      failures_close.push_back(t.output + "_last_seconds.png");
    }
  }
  return tally;
}

// worlds.md: what was run, then a row per controller and kind of world.
std::string worlds_table(const WorldsOptions& o, const Tallies& tally, std::size_t trials) {
  std::ostringstream md;
  if (!o.only.empty()) md << trials / o.controllers.size() << " of ";
  md << o.worlds << " generated worlds (seeds " << o.first_seed << ".."
     << o.first_seed + o.worlds - 1 << "): "
     << (o.kind == "field"
             ? "constrained fields, 30 x 30 cells of 0.15 m between walls, fills 0.10-0.35, "
               "1-4 rounds of smoothing, each with a way through for the footprint; the goal "
               "10 m from the start"
         : o.kind == "dynamic"
             ? "forests, mazes and constrained fields by turns, each with 3-10 movers at "
               "0.3-1.5 m/s crossing the way from start to goal (collided: the robot's fault; "
               "struck: a mover ran into it standing still or moving away; crossable: an ideal "
               "robot that knows where every mover will be, a disc of the footprint's inscribed "
               "radius driving 1.5 m/s any way, reaches the goal in the time limit untouched)"
             : "forests of 0.1-0.4 trees/m^2 and mazes with a U-shaped dead end across the way; "
               "start and goal 15-30 m apart")
     << ". Score: the mean of reached x T_opt / clip(t, 2 T_opt, 8 T_opt), T_opt = shortest way "
        "/ top speed (fields and dynamic worlds only).\n\n";
  const bool dynamic = o.kind == "dynamic";
  md << "| controller | worlds |" << (dynamic ? " crossable |" : "") << " reached | collided |"
     << (dynamic ? " struck |" : "") << " stuck | timed out | success | score |\n|---|---|---|---|"
     << (dynamic ? "---|---|" : "") << "---|---|---|---|\n";
  for (const auto& [controller, by_kind] : tally) {
    for (const char* kind : {"forest", "maze", "field", "dynamic", "all"}) {
      if (!by_kind.count(kind)) continue;
      const Tally& c = by_kind.at(kind);
      // Only fields and dynamic worlds know their shortest way, so only they have a score.
      char score[16] = "-";
      if (o.kind == "field" || dynamic) {
        std::snprintf(score, sizeof score, "%.3f", c.score / std::max(1, c.trials));
      }
      char struck[16] = "", crossable[16] = "";
      if (dynamic) {
        std::snprintf(struck, sizeof struck, " %d |", c.struck);
        std::snprintf(crossable, sizeof crossable, " %d |", c.crossable);
      }
      char row[200];
      std::snprintf(row, sizeof row, "| %s | %s: %d |%s %d | %d |%s %d | %d | %.1f %% | %s |\n",
                    controller.c_str(), kind, c.trials, crossable, c.reached, c.collided, struck,
                    c.stuck, c.timed_out, 100.0 * c.reached / std::max(1, c.trials), score);
      md << row;
    }
  }
  return md.str();
}

}  // namespace

nlohmann::json to_json(const WorldsOptions& o) {
  return {{"kind", o.kind},        {"worlds", o.worlds},           {"first_seed", o.first_seed},
          {"only", o.only},        {"controllers", o.controllers}, {"extra", to_json(o.extra)},
          {"realtime", o.realtime}};
}

WorldsOptions worlds_options_from_json(const nlohmann::json& j) {
  WorldsOptions o;
  o.kind = j.at("kind");
  o.worlds = j.at("worlds");
  o.first_seed = j.at("first_seed");
  o.only = j.at("only").get<std::vector<int>>();
  o.controllers = j.at("controllers").get<std::vector<std::string>>();
  o.extra = extra_params_from_json(j.at("extra"));
  o.realtime = j.value("realtime", false);
  return o;
}

int bench_worlds(const WorldsOptions& o, const std::string& launch_dir) {
  const std::string out = o.output.empty() ? launch_dir + "../out/worlds" : o.output;
  fs::create_directories(out);
  std::vector<Trial> trials;
  std::vector<Generated> worlds;  // of trials[i]
  try {
    plan_trials(o, out, trials, worlds);
  } catch (const sim::WorldError& e) {
    std::cerr << "gpmppi bench worlds: " << e.what() << "\n";
    return 2;
  }
  if (!params_ok(trials, "worlds")) return 2;
  const std::vector<Trial> mine = trials_of(trials, o.shard);
  if (!o.score_only && !run_trials(mine, o.jobs, "worlds", launch_dir)) {
    std::cerr << "gpmppi bench worlds: interrupted\n";
    return 130;
  }
  if (!o.shard.whole()) {
    write_shard_file(out, "worlds", to_json(o), o.shard, mine.size());
    return 0;
  }
  std::vector<std::string> failures, failures_close;
  const Tallies tally = score_trials(trials, worlds, out, launch_dir, failures, failures_close);
  const std::string md = worlds_table(o, tally, worlds.size());
  std::ofstream(out + "/worlds.md") << md;
  std::cout << md;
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
      "worlds",
      "generated worlds (forests and mazes, or constrained fields): success, score, failures");
  cmd->add_option("--kind", o->kind,
                  "mixed (forests and mazes), field, or dynamic (any of them with movers)")
      ->check(CLI::IsMember({"mixed", "field", "dynamic"}));
  cmd->add_option("--worlds", o->worlds, "worlds to generate and run")->check(CLI::PositiveNumber);
  cmd->add_option("--first-seed", o->first_seed, "seed of the first world")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--only", o->only,
                  "run only these worlds of the set, by their number in worlds.csv (world_N)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--controllers", o->controllers, "controllers to run")
      ->check(CLI::IsMember(controllers()));
  cmd->add_option("--jobs,-j", o->jobs, "trials run at once")->check(CLI::Range(1, 32));
  cmd->add_option("-o,--output", o->output, "folder (default out/worlds)");
  add_extra_params_options(cmd, o->extra);
  cmd->add_flag("--realtime", o->realtime,
                "split processes on wall-clock time, as on a robot (not repeatable; use -j 1)");
  cmd->add_flag("--score-only", o->score_only,
                "score the trials already in the folder, run nothing");
  add_shard_option(cmd, o->shard);
  return Command{cmd, [o] { return bench_worlds(*o, launch_dir()); }};
});
}  // namespace

}  // namespace gpmppi::tools
