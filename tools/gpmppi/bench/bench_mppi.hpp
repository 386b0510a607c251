#pragma once
// `gpmppi bench mppi`: milliseconds per whole MPPI cycle and rollout-steps per second.

namespace gpmppi::tools {

int bench_mppi(int cycles, int threads);

}  // namespace gpmppi::tools
