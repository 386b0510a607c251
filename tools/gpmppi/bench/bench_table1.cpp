#include "bench/bench_table1.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <numeric>

#include "command.hpp"
#include "missions/missions.hpp"
#include "render/map_image.hpp"
#include "sim/world_file.hpp"

namespace gpmppi::tools {

namespace fs = std::filesystem;

namespace {

struct Stat {
  double mean = 0, std = 0;
};
Stat stat(const std::vector<double>& v) {
  Stat s;
  if (v.empty()) return s;
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.std = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0;
  return s;
}
std::string pm(const Stat& s) {
  char t[64];
  std::snprintf(t, sizeof t, "%.2f ± %.2f", s.mean, s.std);
  return t;
}

// The paper's Table I (docs/paper.md): [mission][controller] = {T_c, R_lm, d_av, v_av, A_gp}.
struct PaperCell {
  const char* t_c;
  const char* d_av;
  const char* v_av;
  const char* a_gp;
};
const std::map<std::string, std::map<std::string, PaperCell>>& paper() {
  static const std::map<std::string, std::map<std::string, PaperCell>> kPaper{
      {"forest1",
       {{"mppi", {"86.87 (6)", "38.60 ± 0.04", "1.29 ± 0.01", "–"}},
        {"log_mppi", {"95.72 (2)", "38.62 ± 0.39", "1.18 ± 0.24", "–"}},
        {"gp_mppi_sm", {"100 (0)", "40.19 ± 0.54", "1.29 ± 0.01", "–"}},
        {"gp_mppi_rm", {"100 (0)", "39.16 ± 0.35", "1.30 ± 0.01", "11.04 ± 3.58"}}}},
      {"maze1_mu1",
       {{"mppi", {"10.93 (10)", "3.58 ± 0.03", "–", "–"}},
        {"log_mppi", {"10.96 (10)", "3.59 ± 0.06", "–", "–"}},
        {"gp_mppi_sm", {"100 (0)", "34.48 ± 1.85", "–", "–"}},
        {"gp_mppi_rm", {"100 (0)", "32.74 ± 0.41", "–", "46.82 ± 5.33"}}}},
      {"maze1_mu2",
       {{"mppi", {"22.66 (10)", "8.82 ± 0.08", "–", "–"}},
        {"log_mppi", {"22.76 (10)", "8.86 ± 0.09", "–", "–"}},
        {"gp_mppi_sm", {"100 (0)", "38.92 ± 1.11", "–", "–"}},
        {"gp_mppi_rm", {"100 (0)", "41.74 ± 1.36", "–", "45.88 ± 4.89"}}}},
  };
  return kPaper;
}

const render::Color kControllerColors[] = {{0.85, 0.15, 0.15, 0.8},
                                           {0.55, 0.30, 0.05, 0.8},
                                           {0.15, 0.55, 0.20, 0.8},
                                           {0.10, 0.35, 0.85, 0.8}};

using Cell = std::vector<std::pair<double, TrialResult>>;  // (T_c, result) per trial
using Cells = std::map<std::pair<std::string, std::string>, Cell>;

std::vector<Trial> table1_trials(const Table1Options& o, const std::string& out) {
  std::vector<Trial> trials;  // names are checked on the command line
  for (const std::string& m : o.missions) {
    for (const std::string& c : o.controllers) {
      for (int k = o.first_seed; k < o.first_seed + o.trials; ++k) {
        const std::string name = m + "_" + c + "_" + std::to_string(k);
        Trial t{find_mission(m), c, k, fs::absolute(out + "/" + name).string()};
        t.extra = o.extra;
        trials.push_back(t);
      }
    }
  }
  return trials;
}

// T_c of each trial as the paper's figures imply (their MPPI on MU1: 3.58 m of RM's 32.74 m is
// 10.93 %): 100 when reached, else the distance travelled over the mean length of the runs that
// reached that goal (any controller; the straight line when none did).
std::vector<double> completion(const std::vector<Trial>& trials,
                               const std::vector<TrialResult>& results) {
  std::map<std::string, std::vector<double>> reached_lengths;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (results[i].reached())
      reached_lengths[trials[i].mission.name].push_back(results[i].distance);
  }
  std::vector<double> t_c;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const Trial& t = trials[i];
    const TrialResult& r = results[i];
    if (r.reached()) {
      t_c.push_back(100.0);
      continue;
    }
    const auto& lengths = reached_lengths[t.mission.name];
    const auto& s = t.mission.start;
    const auto& g = t.mission.goal;
    const double length =
        lengths.empty() ? std::hypot(g[0] - s[0], g[1] - s[1]) : stat(lengths).mean;
    t_c.push_back(std::min(100.0, 100.0 * r.distance / length));
  }
  return t_c;
}

// The table, ours beside the paper's.
std::string table1_markdown(const Table1Options& o, Cells& cells) {
  std::ostringstream md;
  md << "Table I, " << o.trials << " trials per cell (seeds " << o.first_seed << ".."
     << o.first_seed + o.trials - 1 << "); each cell: ours / the paper's.\n\n| mission | metric |";
  for (const auto& c : o.controllers) md << " " << c << " |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < o.controllers.size(); ++i) md << "---|";
  md << "\n";
  for (const std::string& m : o.missions) {
    const auto& title = find_mission(m).title;
    auto row = [&](const char* metric, auto&& cell) {
      md << "| " << (std::string(metric) == "T_c % (R_lm)" ? title : std::string()) << " | "
         << metric << " |";
      for (const auto& c : o.controllers) {
        md << " " << cell(cells[{m, c}], paper().at(m).at(c), c) << " |";
      }
      md << "\n";
    };
    row("T_c % (R_lm)", [](const Cell& rs, const PaperCell& p, const std::string&) {
      std::vector<double> tc;
      int lm = 0;
      for (const auto& [c, r] : rs) {
        tc.push_back(c);
        lm += r.outcome == sim::Outcome::kStuck;
      }
      char t[64];
      std::snprintf(t, sizeof t, "%.2f (%d)", stat(tc).mean, lm);
      return std::string(t) + " / " + p.t_c;
    });
    row("d_av m", [](const Cell& rs, const PaperCell& p, const std::string&) {
      std::vector<double> d;
      for (const auto& [c, r] : rs) d.push_back(r.distance);
      return pm(stat(d)) + " / " + p.d_av;
    });
    row("v_av m/s", [](const Cell& rs, const PaperCell& p, const std::string&) {
      std::vector<double> v;
      for (const auto& [c, r] : rs) v.push_back(r.mean_speed);
      return pm(stat(v)) + " / " + p.v_av;
    });
    row("A_gp %", [](const Cell& rs, const PaperCell& p, const std::string& controller) {
      if (controller != "gp_mppi_rm") return std::string("– / ") + p.a_gp;
      std::vector<double> a;
      for (const auto& [c, r] : rs) a.push_back(r.a_gp);
      return pm(stat(a)) + " / " + p.a_gp;
    });
    row("reached / collided", [](const Cell& rs, const PaperCell&, const std::string&) {
      int reached = 0, collided = 0;
      for (const auto& [c, r] : rs) {
        reached += r.reached();
        collided += r.outcome == sim::Outcome::kCollided;
      }
      return std::to_string(reached) + " / " + std::to_string(collided);
    });
  }
  return md.str();
}

// Trajectories of one mission, coloured by controller.
void draw_trajectories(const Table1Options& o, const Mission& mission,
                       const std::vector<std::pair<std::string, TrialResult>>& runs,
                       const std::string& launch_dir, const std::string& png) {
  const sim::World world = sim::load_world(world_path(mission, launch_dir));
  render::MapImage image(render::view_of(world));
  image.draw_world(world);
  std::vector<std::pair<std::string, render::Color>> legend;
  for (std::size_t c = 0; c < controllers().size(); ++c) {
    if (std::find(o.controllers.begin(), o.controllers.end(), controllers()[c]) ==
        o.controllers.end()) {
      continue;
    }
    legend.push_back({controllers()[c], kControllerColors[c]});
  }
  for (const auto& [c, r] : runs) {
    const auto idx = static_cast<std::size_t>(
        std::find(controllers().begin(), controllers().end(), c) - controllers().begin());
    std::vector<std::array<double, 2>> xy;
    for (const auto& row : r.trajectory) xy.push_back({row[1], row[2]});
    image.draw_path_colored(xy, kControllerColors[idx], 0.05);
  }
  image.draw_pose(mission.start[0], mission.start[1], mission.start[2], render::colors::kStart,
                  "start");
  image.draw_pose(mission.goal[0], mission.goal[1], mission.goal[2], render::colors::kGoal, "goal");
  image.draw_legend(legend);
  image.draw_title(mission.title + ": " + std::to_string(o.trials) + " trials per controller");
  image.save_png(png);
}

}  // namespace

nlohmann::json to_json(const Table1Options& o) {
  return {{"trials", o.trials},
          {"first_seed", o.first_seed},
          {"missions", o.missions},
          {"controllers", o.controllers},
          {"extra", to_json(o.extra)}};
}

Table1Options table1_options_from_json(const nlohmann::json& j) {
  Table1Options o;
  o.trials = j.at("trials");
  o.first_seed = j.at("first_seed");
  o.missions = j.at("missions").get<std::vector<std::string>>();
  o.controllers = j.at("controllers").get<std::vector<std::string>>();
  o.extra = extra_params_from_json(j.at("extra"));
  return o;
}

int bench_table1(const Table1Options& o, const std::string& launch_dir) {
  const std::string out = o.output.empty() ? launch_dir + "../out/table1" : o.output;
  fs::create_directories(out);
  const std::vector<Trial> trials = table1_trials(o, out);
  if (!params_ok(trials, "table1")) return 2;
  const std::vector<Trial> mine = trials_of(trials, o.shard);
  if (!o.score_only && !run_trials(mine, o.jobs, "table1", launch_dir)) {
    std::cerr << "gpmppi bench table1: interrupted\n";
    return 130;
  }
  if (!o.shard.whole()) {
    write_shard_file(out, "table1", to_json(o), o.shard, mine.size());
    return 0;
  }

  std::vector<TrialResult> results(trials.size());
  for (std::size_t i = 0; i < trials.size(); ++i) {
    try {
      results[i] = score(trials[i]);
    } catch (const std::exception& e) {
      std::cerr << "gpmppi bench table1: " << e.what() << " (see " << trials[i].output << ".log)\n";
      results[i].outcome.reset();
    }
  }
  const std::vector<double> t_c = completion(trials, results);
  std::ofstream csv(out + "/trials.csv");
  csv << "mission,controller,trial,outcome,t_c,distance,time,mean_speed,a_gp\n";
  Cells cells;
  std::map<std::string, std::vector<std::pair<std::string, TrialResult>>> by_mission;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const Trial& t = trials[i];
    const TrialResult& r = results[i];
    csv << t.mission.name << "," << t.controller << "," << t.seed << "," << r.outcome_name() << ","
        << t_c[i] << "," << r.distance << "," << r.time << "," << r.mean_speed << "," << r.a_gp
        << "\n";
    cells[{t.mission.name, t.controller}].push_back({t_c[i], r});
    if (!r.trajectory.empty()) by_mission[t.mission.name].push_back({t.controller, r});
    if (!r.reached() && !r.trajectory.empty()) {
      render_last_seconds(t, r, launch_dir, t.output + "_last_seconds.png");
    }
    if (t.seed == 1 && t.controller == "gp_mppi_rm" && !r.trajectory.empty()) {
      render_velocity_profile(t, r, out + "/" + t.mission.name + "_gp_mppi_rm_velocity.png");
    }
  }
  const std::string md = table1_markdown(o, cells);
  std::ofstream(out + "/table1.md") << md;
  std::cout << md;
  for (const auto& [m, runs] : by_mission) {
    draw_trajectories(o, find_mission(m), runs, launch_dir, out + "/" + m + "_trajectories.png");
  }
  std::cout
      << "\nwrote " << out << "/table1.md, trials.csv, *_trajectories.png, "
      << "*_gp_mppi_rm_velocity.png, and <trial>_last_seconds.png of each that did not reach\n";
  return 0;
}

namespace {
const bool kBenchTable1 = register_command("bench", "table1", [](CLI::App& bench) {
  auto o = std::make_shared<Table1Options>();
  auto* cmd = bench.add_subcommand(
      "table1", "the paper's Table I: trials of every controller on every mission, lockstep");
  cmd->add_option("--trials", o->trials, "trials per mission and controller")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--first-seed", o->first_seed, "seed of the first trial")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--missions", o->missions, "missions to run (default: all)")
      ->check(CLI::IsMember(mission_names()));
  cmd->add_option("--controllers", o->controllers, "controllers to run (default: all)")
      ->check(CLI::IsMember(controllers()));
  cmd->add_option("--jobs,-j", o->jobs, "trials run at once")->check(CLI::Range(1, 32));
  cmd->add_option("-o,--output", o->output, "folder (default out/table1)");
  add_extra_params_options(cmd, o->extra);
  cmd->add_flag("--score-only", o->score_only,
                "score the trials already in the folder, run nothing");
  add_shard_option(cmd, o->shard);
  return Command{cmd, [o] { return bench_table1(*o, launch_dir()); }};
});
}  // namespace

}  // namespace gpmppi::tools
