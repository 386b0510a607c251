#pragma once
// `gpmppi bench worlds`: how the planner generalises. Generated worlds of a kind: `mixed`, half
// forests of 0.1–0.4 trees/m^2, half walled mazes with a U-shaped dead end across the way, each
// with a start and a goal 15–30 m apart that a robot can drive between; or `field`, constrained
// fields (field_generator.hpp) over fills 0.10–0.35 and 1–4 rounds of smoothing; or `dynamic`,
// any of those with movers crossing the way (dynamic_generator.hpp). One lockstep
// trial per world and controller; the success rate, the time score, and pictures of every
// failure.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/campaign.hpp"

namespace gpmppi::tools {

struct WorldsOptions {
  std::string kind = "mixed";  ///< mixed, field or dynamic
  int worlds = 30;
  int first_seed = 1;  ///< world k (0..worlds-1) is generated and run with seed first_seed + k
  /// Run only these of the set, numbered 1..worlds as in worlds.csv (world_<n>); empty: all.
  std::vector<int> only;
  std::vector<std::string> controllers = {"gp_mppi_rm"};  ///< each one of controllers()
  int jobs = 1;
  std::string output;       ///< folder (default out/worlds beside launch_cfg)
  ExtraParams extra;        ///< over every trial's params
  bool realtime = false;    ///< split processes on wall-clock time (Trial::realtime)
  bool score_only = false;  ///< score the trials already in the folder, run nothing
  Shard shard;              ///< run only this shard of the trials (bench/campaign.hpp)
};

/// The campaign's options (what every shard shares), and back.
nlohmann::json to_json(const WorldsOptions& options);
WorldsOptions worlds_options_from_json(const nlohmann::json& j);

int bench_worlds(const WorldsOptions& options, const std::string& launch_dir);

}  // namespace gpmppi::tools
