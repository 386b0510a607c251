#pragma once
// What the campaign benches (table1, worlds) share: the extra params every trial takes, and the
// split over machines. `--shard K/N` runs one N-th of a bench's trials (trial i, in the
// bench's own order, belongs to shard i mod N + 1, so the split is the same whoever runs it) and
// leaves its recordings with a shard.json that says which campaign they belong to;
// `gpmppi bench merge` gathers the shards' recordings into one folder and scores them there as
// one run on one machine would.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "missions/missions.hpp"

namespace gpmppi::tools {

struct Shard {
  int index = 1, count = 1;  ///< K and N of K/N, 1 <= K <= N
  bool whole() const { return count == 1; }
  bool owns(std::size_t trial) const {
    return static_cast<int>(trial % static_cast<std::size_t>(count)) == index - 1;
  }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

/// --planner, --costmap and --perception.
void add_extra_params_options(CLI::App* cmd, ExtraParams& extra);
nlohmann::json to_json(const ExtraParams& extra);
ExtraParams extra_params_from_json(const nlohmann::json& j);

/// "K/N" as a Shard; throws std::invalid_argument with the reason.
Shard parse_shard(const std::string& text);
/// Adds --shard K/N to a bench's command line.
void add_shard_option(CLI::App* cmd, Shard& shard);

/// The trials of the shard, in order.
std::vector<Trial> trials_of(const std::vector<Trial>& trials, const Shard& shard);

/// Writes folder/shard.json: the bench, its options (the campaign, the same in every shard) and
/// the shard; then says on stdout how to merge.
void write_shard_file(const std::string& folder, const std::string& bench,
                      const nlohmann::json& options, const Shard& shard, std::size_t trials);

}  // namespace gpmppi::tools
