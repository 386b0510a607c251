#pragma once
// Per-scan stage latencies from what an observer saw arrive: a stage's output for a scan is the
// first message carrying that scan's stamp (the costmap republishes its window with the last
// scan's stamp, so a later copy says nothing about how fast the scan got through).

#include <algorithm>
#include <cstdint>
#include <map>
#include <vector>

namespace gpmppi::tools {

struct Arrivals {
  /// Each keyed by the scan's stamp [ns]; the value is the writer's timestamp [ns].
  std::map<std::int64_t, std::int64_t> cloud, costmap, subgoal;
  std::vector<std::int64_t> plan;  ///< every Plan's writer timestamp, in order

  static void note(std::map<std::int64_t, std::int64_t>& stage, std::int64_t stamp,
                   std::int64_t at) {
    stage.emplace(stamp, at);  // the first arrival stays
  }
};

struct StageLatencies {
  std::vector<double> to_costmap, to_subgoal, to_command;  ///< [ms] per scan that had both
  int scans_without = 0;  ///< scans whose costmap or subgoal never arrived
};

/// Scan -> costmap, scan -> subgoal and scan -> the first plan sent after both were out.
inline StageLatencies stage_latencies(const Arrivals& a) {
  StageLatencies l;
  for (const auto& [stamp, at] : a.cloud) {
    const auto c = a.costmap.find(stamp);
    const auto s = a.subgoal.find(stamp);
    if (c == a.costmap.end() || s == a.subgoal.end()) {
      ++l.scans_without;
      continue;
    }
    l.to_costmap.push_back((c->second - at) * 1e-6);
    l.to_subgoal.push_back((s->second - at) * 1e-6);
    const std::int64_t ready = std::max(c->second, s->second);
    const auto p = std::lower_bound(a.plan.begin(), a.plan.end(), ready);
    if (p != a.plan.end()) l.to_command.push_back((*p - at) * 1e-6);
  }
  return l;
}

}  // namespace gpmppi::tools
