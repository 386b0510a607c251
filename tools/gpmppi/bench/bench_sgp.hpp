#pragma once
// `gpmppi bench sgp`: the recommender's latency per scan (surface, wait for the optimiser, fit,
// predict, frontiers; median and p99) for the fixed, hyper and full modes on a drive from each of
// the paper's two starts, its scans 100 ms apart as the LiDAR's, so that the optimiser runs beside
// them as in the stack; the optimiser's hand-overs; and where the fit's floor is, at the start
// scan (fixed mode's first scan, timed too).

#include <string>
#include <vector>

namespace gpmppi::tools {

struct SgpBenchOptions {
  int scans = 5;   ///< fits of each start scan
  int drive = 60;  ///< scans of each drive (along 15 poses and back)
  std::vector<std::string> modes;
};

int bench_sgp(const SgpBenchOptions& o);

}  // namespace gpmppi::tools
