#include "bench/campaign.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

namespace gpmppi::tools {

void add_extra_params_options(CLI::App* cmd, ExtraParams& extra) {
  cmd->add_option("--planner", extra.planner,
                  "extra planner params for every trial, e.g. \"preset: paper\" or "
                  "\"crash_cost: 2000\"");
  cmd->add_option("--costmap", extra.costmap,
                  "extra costmap params for every trial, e.g. \"inscribed_radius: 0.22, "
                  "inflation_radius: 0.22\"");
  cmd->add_option("--perception", extra.perception,
                  "extra perception params for every GP trial, e.g. \"mode: full\"");
}

nlohmann::json to_json(const ExtraParams& extra) {
  return {{"planner", extra.planner}, {"costmap", extra.costmap}, {"perception", extra.perception}};
}

ExtraParams extra_params_from_json(const nlohmann::json& j) {
  return {j.at("planner"), j.at("costmap"), j.at("perception")};
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    std::size_t used = 0;
    s.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("");
    const std::string n = text.substr(slash + 1);
    s.count = std::stoi(n, &used);
    if (used != n.size()) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard takes K/N, two whole numbers (got \"" + text + "\")");
  }
  if (s.count < 1 || s.index < 1 || s.index > s.count) {
    throw std::invalid_argument("--shard K/N needs 1 <= K <= N (got " + text + ")");
  }
  return s;
}

void add_shard_option(CLI::App* cmd, Shard& shard) {
  cmd->add_option_function<std::string>(
         "--shard", [&shard](const std::string& text) { shard = parse_shard(text); },
         "run only shard K of N of the trials (K/N, e.g. $SLURM_ARRAY_TASK_ID/4); join the "
         "shards' folders with gpmppi bench merge")
      ->check([](const std::string& text) {
        try {
          parse_shard(text);
          return std::string();
        } catch (const std::invalid_argument& e) {
          return std::string(e.what());
        }
      });
}

std::vector<Trial> trials_of(const std::vector<Trial>& trials, const Shard& shard) {
  std::vector<Trial> mine;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (shard.owns(i)) mine.push_back(trials[i]);
  }
  return mine;
}

void write_shard_file(const std::string& folder, const std::string& bench,
                      const nlohmann::json& options, const Shard& shard, std::size_t trials) {
  const nlohmann::json j{{"bench", bench},
                         {"shard", shard.index},
                         {"shards", shard.count},
                         {"trials", trials},
                         {"options", options}};
  std::ofstream(folder + "/shard.json") << j.dump(2) << "\n";
  std::cout << "shard " << shard.text() << ": " << trials << " trials in " << folder
            << "\njoin the shards with: gpmppi bench merge FOLDER_1 ... FOLDER_" << shard.count
            << " -o MERGED\n";
}

}  // namespace gpmppi::tools
