#include "bench/bench_mppi.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "bench/bench_scenes.hpp"
#include "command.hpp"
#include "mppi/optimizer.hpp"

namespace gpmppi::tools {

int bench_mppi(int cycles, int threads) {
  const auto map = bench_crash_map();
  std::printf(
      "| sampler | M | N | threads | median ms/cycle | p90 ms | M rollout-steps/s |\n"
      "|---|---:|---:|---:|---:|---:|---:|\n");
  struct Case {
    mppi::Sampler sampler;
    int m, n;
  };
  std::vector<Case> cases;
  for (int m : {1000, 2528, 10000}) {
    for (int n : {56, 180}) cases.push_back({mppi::Sampler::kGaussian, m, n});
  }
  cases.push_back({mppi::Sampler::kNormalLogNormal, 2528, 180});
  for (const Case& c : cases) {
    mppi::MppiParams p;
    p.samples = c.m;
    p.horizon = c.n;
    p.threads = threads;
    mppi::Optimizer optimizer(p, c.sampler);
    std::vector<double> ms;
    for (int i = 0; i < cycles + 5; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      optimizer.step(0, 0, 0.3, {4, 1, 0}, map);
      if (i >= 5) {
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
      }
    }
    std::sort(ms.begin(), ms.end());
    const double median = ms[ms.size() / 2], p90 = ms[ms.size() * 9 / 10];
    std::printf("| %s | %d | %d | %d | %.3f | %.3f | %.0f |\n",
                c.sampler == mppi::Sampler::kGaussian ? "MPPI" : "log-MPPI", c.m, c.n, threads,
                median, p90, c.m * double(c.n) / median / 1e3);
    std::fflush(stdout);
  }
  return 0;
}

namespace {
const bool kBenchMppi = register_command("bench", "mppi", [](CLI::App& bench) {
  auto o = std::make_shared<std::pair<int, int>>(300, 2);  // cycles, threads
  auto* cmd = bench.add_subcommand("mppi", "ms per MPPI cycle for M x N configurations");
  cmd->add_option("--cycles", o->first, "cycles per configuration")->check(CLI::PositiveNumber);
  cmd->add_option("--threads", o->second, "worker threads")->check(CLI::Range(1, 64));
  return Command{cmd, [o] { return bench_mppi(o->first, o->second); }};
});
}  // namespace

}  // namespace gpmppi::tools
