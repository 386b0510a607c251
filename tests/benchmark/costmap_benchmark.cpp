// One VLP-16 scan (28,800 rays) of Forest #1 and Maze #1 into the costmap: insertion, projection
// and inflation separately, and stock full-range OctoMap insertion side by side.
#include <benchmark/benchmark.h>

#include <cmath>

#include "bench/bench_scenes.hpp"
#include "costmap/local_costmap.hpp"
#include "sim/lidar.hpp"
#include "sim/world_file.hpp"

namespace {

struct Scan {
  std::vector<gpmppi::costmap::Point3> world;
  gpmppi::costmap::Point3 origin;
};

// A sequence of scans along a straight drive from (x, y) heading yaw.
std::vector<Scan> scans(const char* file, double x, double y, double yaw, int n) {
  const gpmppi::sim::Scene scene(
      gpmppi::sim::load_world(std::string(GPMPPI_SOURCE_DIR) + "/launch_cfg/worlds/" + file));
  gpmppi::sim::Lidar lidar(gpmppi::sim::LidarParams{}, 1);
  std::vector<Scan> out;
  std::vector<gpmppi::sim::LidarPoint> cloud;
  for (int k = 0; k < n; ++k) {
    const double px = x + 0.1 * k * std::cos(yaw), py = y + 0.1 * k * std::sin(yaw);
    lidar.scan(scene, px, py, yaw, static_cast<std::uint64_t>(k), cloud);
    Scan s;
    s.origin = {px, py, 0.385};
    gpmppi::tools::scan_to_world(cloud, px, py, yaw, 0.385, s.world);
    out.push_back(std::move(s));
  }
  return out;
}

template <int Stage>
void run(benchmark::State& state, const char* file, double x, double y, double yaw) {
  const auto data = scans(file, x, y, yaw, 16);
  gpmppi::costmap::OctoMapper mapper(gpmppi::costmap::MapperParams{});
  gpmppi::costmap::Inflator inflator;
  gpmppi::costmap::LocalCostmap map;
  for (const auto& s : data) mapper.insert(s.world, s.origin);  // a warm map
  gpmppi::costmap::project(mapper, data[0].origin.x, data[0].origin.y, 200, {}, inflator, map);
  std::size_t k = 0;
  for (auto _ : state) {
    const Scan& s = data[k++ % data.size()];
    if (Stage == 0 || Stage == 3) mapper.insert(s.world, s.origin);
    if (Stage == 1 || Stage == 3) {
      gpmppi::costmap::project(mapper, s.origin.x, s.origin.y, 200, {}, inflator, map);
    }
    if (Stage == 2) inflator.inflate(map.cells.data(), 200, 200, 0.05, {});
  }
  state.counters["memory_MB"] = mapper.memory_bytes() / 1e6;
}

void stock(benchmark::State& state, const char* file, double x, double y, double yaw) {
  const auto data = scans(file, x, y, yaw, 4);
  octomap::OcTree tree(0.05);
  std::size_t k = 0;
  for (auto _ : state) {
    const Scan& s = data[k++ % data.size()];
    octomap::Pointcloud pc;
    for (const auto& p : s.world) pc.push_back(float(p.x), float(p.y), float(p.z));
    tree.insertPointCloud(pc, octomap::point3d(s.origin.x, s.origin.y, s.origin.z));
  }
}

#define SCENES(name, fn)                                                           \
  void name##_Maze1(benchmark::State& s) { fn(s, "maze1.yaml", -5, -8, 1.047); }   \
  void name##_Forest1(benchmark::State& s) { fn(s, "forest1.yaml", -5, -8, 0.0); } \
  BENCHMARK(name##_Maze1)->Unit(benchmark::kMillisecond);                          \
  BENCHMARK(name##_Forest1)->Unit(benchmark::kMillisecond);

SCENES(BM_Insert, run<0>)
SCENES(BM_Project, run<1>)
SCENES(BM_Inflate, run<2>)
SCENES(BM_InsertProjectInflate, run<3>)
SCENES(BM_StockOctoMapInsert, stock)

}  // namespace

BENCHMARK_MAIN();
