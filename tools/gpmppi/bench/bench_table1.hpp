#pragma once
// `gpmppi bench table1`: the paper's Table I. Every (mission, controller, trial) runs as its own
// composed lockstep launch (a child process, --jobs at a time, seeds differing per trial); then
// per-trial CSV, the table in the paper's layout beside the paper's numbers, and pictures.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/campaign.hpp"
#include "missions/missions.hpp"

namespace gpmppi::tools {

struct Table1Options {
  int trials = 10;
  int first_seed = 1;  ///< trial k (1..trials) runs seed first_seed + k - 1
  std::vector<std::string> missions = mission_names();          ///< each one of mission_names()
  std::vector<std::string> controllers = tools::controllers();  ///< each one of controllers()
  int jobs = 1;
  std::string output;       ///< folder (default out/table1 beside launch_cfg)
  bool score_only = false;  ///< score the trials already in the folder, run nothing
  ExtraParams extra;        ///< over every trial's params
  Shard shard;              ///< run only this shard of the trials (bench/campaign.hpp)
};

/// The campaign's options (what every shard shares), and back.
nlohmann::json to_json(const Table1Options& options);
Table1Options table1_options_from_json(const nlohmann::json& j);

int bench_table1(const Table1Options& options, const std::string& launch_dir);

}  // namespace gpmppi::tools
