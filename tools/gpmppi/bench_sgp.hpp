#pragma once
// `gpmppi bench sgp`: the recommender's stages per scan (surface, fit, predict, frontiers) for the
// fixed, hyper and full modes, with n and m, on the paper's start scans.

namespace gpmppi::tools {

int bench_sgp(int scans);

}  // namespace gpmppi::tools
