// Whole MPPI cycles (noise, rollouts with footprint checks, weights, update, filter) on a 200 x 200
// costmap with obstacles, for M x N in {1000, 2528, 10000} x {56, 180}, MPPI and log-MPPI.
#include <benchmark/benchmark.h>

#include "bench/bench_scenes.hpp"
#include "mppi/optimizer.hpp"

namespace {

void run(benchmark::State& state, gpmppi::mppi::Sampler sampler) {
  gpmppi::mppi::MppiParams p;
  p.samples = static_cast<int>(state.range(0));
  p.horizon = static_cast<int>(state.range(1));
  p.threads = static_cast<int>(state.range(2));
  if (sampler == gpmppi::mppi::Sampler::kNormalLogNormal) p.lambda = 0.169;
  gpmppi::mppi::Optimizer optimizer(p, sampler);
  const auto map = gpmppi::tools::bench_crash_map();
  for (auto _ : state) {
    auto r = optimizer.step(0, 0, 0.3, {4, 1, 0}, map);
    benchmark::DoNotOptimize(r);
  }
  state.counters["rollout_steps/s"] = benchmark::Counter(
      static_cast<double>(p.samples) * p.horizon, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Mppi(benchmark::State& s) { run(s, gpmppi::mppi::Sampler::kGaussian); }
void BM_LogMppi(benchmark::State& s) { run(s, gpmppi::mppi::Sampler::kNormalLogNormal); }

void sizes(benchmark::internal::Benchmark* b) {
  for (int m : {1000, 2528, 10000}) {
    for (int n : {56, 180}) b->Args({m, n, 2});
  }
  b->Args({2528, 180, 1});
}
BENCHMARK(BM_Mppi)->Apply(sizes)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LogMppi)->Args({2528, 180, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
