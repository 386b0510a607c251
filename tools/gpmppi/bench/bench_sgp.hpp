#pragma once
// `gpmppi bench sgp`: the recommender's stages per scan (surface, fit, predict, frontiers) for the
// fixed, hyper and full modes, with n and m, on the paper's start scans.

#include <string>
#include <vector>

namespace gpmppi::tools {

int bench_sgp(int scans, const std::vector<std::string>& modes);

}  // namespace gpmppi::tools
