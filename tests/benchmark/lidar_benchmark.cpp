// A full VLP-16 scan (16 x 1,800 rays) of Forest #1 and of Maze #1, on one core.
#include <benchmark/benchmark.h>

#include "sim/lidar.hpp"
#include "sim/world_file.hpp"

namespace {

void scan_world(benchmark::State& state, const char* file, double x, double y, double yaw) {
  const gpmppi::sim::Scene scene(
      gpmppi::sim::load_world(std::string(GPMPPI_SOURCE_DIR) + "/launch_cfg/worlds/" + file));
  gpmppi::sim::Lidar lidar(gpmppi::sim::LidarParams{}, 1);
  std::vector<gpmppi::sim::LidarPoint> cloud;
  cloud.reserve(28800);
  std::uint64_t scan = 0;
  for (auto _ : state) {
    lidar.scan(scene, x, y, yaw, scan++, cloud);
    benchmark::DoNotOptimize(cloud.data());
  }
  state.counters["points"] = static_cast<double>(cloud.size());
  state.counters["rays/s"] =
      benchmark::Counter(28800.0, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_ScanForest1(benchmark::State& state) { scan_world(state, "forest1.yaml", -5, -8, 0); }
void BM_ScanMaze1(benchmark::State& state) { scan_world(state, "maze1.yaml", -5, -8, 1.047); }
BENCHMARK(BM_ScanForest1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScanMaze1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
