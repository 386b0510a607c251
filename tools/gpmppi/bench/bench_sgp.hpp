#pragma once
// `gpmppi bench sgp`: the recommender's stages per scan (surface, fit, predict, frontiers) for the
// fixed, hyper and full modes, on the paper's two start scans (each fitted from the initial
// hyper-parameters, as the first scan of a run is) and on a drive of successive scans from each
// start (warm-started scan to scan, as the component runs); medians with p90.

#include <string>
#include <vector>

namespace gpmppi::tools {

struct SgpBenchOptions {
  int scans = 5;   ///< fits of each start scan
  int drive = 15;  ///< scans of each drive
  std::vector<std::string> modes;
};

int bench_sgp(const SgpBenchOptions& o);

}  // namespace gpmppi::tools
