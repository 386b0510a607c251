#include "bench/bench_mppi.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "bench/bench_scenes.hpp"
#include "command.hpp"
#include "mppi/kernels.hpp"
#include "mppi/optimizer.hpp"

namespace gpmppi::tools {

namespace {

using Clock = std::chrono::steady_clock;

// f timed reps times after `warm` untimed runs [ms], sorted.
template <class F>
std::vector<double> sorted_ms(int warm, int reps, F&& f) {
  std::vector<double> ms;
  for (int i = 0; i < warm + reps; ++i) {
    const auto t0 = Clock::now();
    f();
    if (i >= warm) {
      ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
  }
  std::sort(ms.begin(), ms.end());
  return ms;
}

}  // namespace

int bench_mppi(int cycles, int threads) {
  const auto map = bench_crash_map();
  const mppi::Target goal{4, 1, 0};
  std::printf(
      "| sampler | M | N | threads | median ms/cycle | p90 ms | M rollout-steps/s | rollouts ms "
      "(1 thread) | floor ms (1 thread) | rollouts / floor |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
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
    const std::vector<double> ms =
        sorted_ms(5, cycles, [&] { optimizer.step(0, 0, 0.3, goal, map); });
    // The rollout kernel alone, and its floor (kernels.hpp), on this thread over the same inputs.
    const mppi::kernels::RolloutInputs in = optimizer.cycle_inputs(0, 0, 0.3, goal, map, true);
    const int blocks = in.padded / mppi::kernels::kLanes;
    std::vector<float> costs(static_cast<std::size_t>(in.padded));
    const int reps = std::max(5, cycles / 4);
    const double kernel_ms =
        sorted_ms(0, reps, [&] { mppi::kernels::rollouts(in, 0, blocks, costs.data()); })[reps / 2];
    const double floor_ms = sorted_ms(
        0, reps, [&] { mppi::kernels::floor_rollouts(in, 0, blocks, costs.data()); })[reps / 2];
    const double median = ms[ms.size() / 2], p90 = ms[ms.size() * 9 / 10];
    std::printf("| %s | %d | %d | %d | %.3f | %.3f | %.0f | %.3f | %.3f | %.2f |\n",
                c.sampler == mppi::Sampler::kGaussian ? "MPPI" : "log-MPPI", c.m, c.n, threads,
                median, p90, c.m * double(c.n) / median / 1e3, kernel_ms, floor_ms,
                kernel_ms / floor_ms);
    std::fflush(stdout);
  }
  std::printf(
      "(floor: the limits, the unicycle step and the footprint's cell reads fused in the same "
      "lanes, without the crash latch, primitives or the other terms; mppi/kernels.hpp)\n");
  return 0;
}

namespace {
const bool kBenchMppi = register_command("bench", "mppi", [](CLI::App& bench) {
  auto o = std::make_shared<std::pair<int, int>>(300, 2);  // cycles, threads
  auto* cmd = bench.add_subcommand(
      "mppi", "ms per MPPI cycle for M x N configurations, the rollout kernel beside its floor");
  cmd->add_option("--cycles", o->first, "cycles per configuration")->check(CLI::PositiveNumber);
  cmd->add_option("--threads", o->second, "worker threads")->check(CLI::Range(1, 64));
  return Command{cmd, [o] { return bench_mppi(o->first, o->second); }};
});
}  // namespace

}  // namespace gpmppi::tools
