// `gpmppi bench merge DIR... -o OUT`: the shards of one campaign (bench/campaign.hpp) joined into
// one folder and scored there, as the bench run whole on one machine scores its trials.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "bench/bench_table1.hpp"
#include "bench/bench_worlds.hpp"
#include "bench/campaign.hpp"
#include "command.hpp"

namespace gpmppi::tools {

namespace fs = std::filesystem;

namespace {

struct MergeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

nlohmann::json read_shard_file(const std::string& dir) {
  const fs::path file = fs::path(dir) / "shard.json";
  std::ifstream in(file);
  if (!in) throw MergeError(file.string() + ": not found (is " + dir + " a shard's folder?)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw MergeError(file.string() + ": " + e.what());
  }
}

// Every shard of one campaign, each once; returns the first shard file.
nlohmann::json check_campaign(const std::vector<std::string>& dirs,
                              const std::vector<nlohmann::json>& shards) {
  const nlohmann::json& first = shards.front();
  const int count = first.at("shards").get<int>();
  std::map<int, std::string> seen;
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const nlohmann::json& s = shards[i];
    if (s.at("bench") != first.at("bench") || s.at("options") != first.at("options") ||
        s.at("shards") != first.at("shards")) {
      throw MergeError(dirs[i] + " holds a shard of another campaign than " + dirs[0] +
                       " (compare their shard.json)");
    }
    const int k = s.at("shard").get<int>();
    if (!seen.emplace(k, dirs[i]).second) {
      throw MergeError("shard " + std::to_string(k) + " is in both " + seen[k] + " and " + dirs[i]);
    }
  }
  std::string missing;
  for (int k = 1; k <= count; ++k) {
    if (!seen.count(k)) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
  }
  if (!missing.empty()) {
    throw MergeError("shards " + missing + " of " + std::to_string(count) + " are missing");
  }
  return first;
}

// The shards' recordings and logs, linked (copied across file systems) into out.
std::size_t gather(const std::vector<std::string>& dirs, const std::string& out) {
  std::size_t recordings = 0;
  for (const std::string& dir : dirs) {
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".mcap" && ext != ".log")) continue;
      const fs::path to = fs::path(out) / entry.path().filename();
      recordings += ext == ".mcap";
      if (fs::exists(to) && fs::equivalent(entry.path(), to)) continue;
      fs::remove(to);
      std::error_code ec;
      fs::create_hard_link(entry.path(), to, ec);
      if (ec) fs::copy_file(entry.path(), to);
    }
  }
  return recordings;
}

int bench_merge(const std::vector<std::string>& dirs, const std::string& out,
                const std::string& launch_dir) {
  try {
    std::vector<nlohmann::json> shards;
    for (const std::string& dir : dirs) shards.push_back(read_shard_file(dir));
    const nlohmann::json campaign = check_campaign(dirs, shards);
    std::size_t trials = 0;
    for (const auto& s : shards) trials += s.at("trials").get<std::size_t>();
    fs::create_directories(out);
    const std::size_t recordings = gather(dirs, out);
    if (recordings < trials) {
      std::cerr << "gpmppi bench merge: warning: " << recordings << " recordings for " << trials
                << " trials (a shard stopped early?); the missing ones score as failed\n";
    }
    const std::string bench = campaign.at("bench");
    std::cerr << "bench merge: " << bench << ", " << dirs.size() << " shards, " << trials
              << " trials -> " << out << "\n";
    if (bench == "table1") {
      Table1Options o = table1_options_from_json(campaign.at("options"));
      o.output = out;
      o.score_only = true;
      return bench_table1(o, launch_dir);
    }
    if (bench == "worlds") {
      WorldsOptions o = worlds_options_from_json(campaign.at("options"));
      o.output = out;
      o.score_only = true;
      return bench_worlds(o, launch_dir);
    }
    throw MergeError("unknown bench \"" + bench + "\" in " + dirs[0] + "/shard.json");
  } catch (const std::exception& e) {
    std::cerr << "gpmppi bench merge: " << e.what() << "\n";
    return 2;
  }
}

const bool kBenchMerge = register_command("bench", "merge", [](CLI::App& bench) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto* cmd = bench.add_subcommand(
      "merge", "join the folders of a campaign's shards (--shard K/N) and score them as one run");
  cmd->add_option("folders", *dirs, "the shards' folders, every shard once")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("-o,--output", *out, "the merged folder")->required();
  return Command{cmd, [dirs, out] { return bench_merge(*dirs, *out, launch_dir()); }};
});

}  // namespace

}  // namespace gpmppi::tools
