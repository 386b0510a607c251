#include "bench/bench_costmap.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "bench/bench_scenes.hpp"
#include "command.hpp"
#include "costmap/local_costmap.hpp"
#include "sim/lidar.hpp"
#include "sim/world_file.hpp"

namespace gpmppi::tools {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

long rss_kb() {
  std::ifstream in("/proc/self/status");
  std::string key;
  long value = 0;
  while (in >> key) {
    if (key == "VmRSS:") {
      in >> value;
      return value;
    }
    in.ignore(256, '\n');
  }
  return 0;
}

// The costmap's stages and what they work on, as the component has them.
struct Mapping {
  explicit Mapping(std::uint64_t seed) : lidar(sim::LidarParams{}, seed) {}
  // A scan from (x, y, yaw), in the world frame, into `world`.
  void scan(const sim::Scene& scene, double x, double y, double yaw, int k) {
    lidar.scan(scene, x, y, yaw, static_cast<std::uint64_t>(k), cloud);
    scan_to_world(cloud, x, y, yaw, 0.385, world);
  }
  sim::Lidar lidar;
  costmap::OctoMapper mapper{costmap::MapperParams{}};
  costmap::Inflator inflator;
  costmap::LocalCostmap map;
  std::vector<sim::LidarPoint> cloud;
  std::vector<costmap::Point3> world;
};

}  // namespace

int bench_costmap(int scans, double drive_minutes) {
  std::printf(
      "| world | insert (+ trim) ms | project ms | inflate ms | total ms | stock OctoMap insert ms "
      "|\n"
      "|---|---:|---:|---:|---:|---:|\n");
  for (const char* name : {"maze1.yaml", "forest1.yaml"}) {
    const sim::Scene scene(
        sim::load_world(std::string(GPMPPI_SOURCE_DIR) + "/launch_cfg/worlds/" + name));
    Mapping m(1);
    std::vector<double> insert, project, inflate, stock;
    for (int k = 0; k < scans; ++k) {
      const double x = -5 + 0.1 * k, y = -8 + 0.05 * k, yaw = 0.4;
      m.scan(scene, x, y, yaw, k);
      auto t0 = Clock::now();
      m.mapper.insert(m.world, {x, y, 0.385});
      m.mapper.trim(x, y);
      insert.push_back(ms_since(t0));
      t0 = Clock::now();
      // Projection without inflation, then inflation alone, to time the stages apart.
      costmap::project(m.mapper, x, y, 200, {0, 0, 3}, m.inflator, m.map);
      project.push_back(ms_since(t0));
      t0 = Clock::now();
      m.inflator.inflate(m.map.cells.data(), 200, 200, 0.05, {0.22, 0.22, 3});
      inflate.push_back(ms_since(t0));
      if (k < 3) {  // stock insertion is slow: a few scans are enough
        octomap::OcTree tree(0.05);
        octomap::Pointcloud pc;
        for (const auto& p : m.world) pc.push_back(float(p.x), float(p.y), float(p.z));
        t0 = Clock::now();
        tree.insertPointCloud(pc, octomap::point3d(x, y, 0.385));
        stock.push_back(ms_since(t0));
      }
    }
    std::printf("| %s | %.2f | %.2f | %.2f | %.2f | %.0f |\n", name, median(insert),
                median(project), median(inflate),
                median(insert) + median(project) + median(inflate), median(stock));
    std::fflush(stdout);
  }

  // A long drive: circles of 15 m radius through Forest #1 at 1.2 m/s, a scan every 0.1 s.
  const sim::Scene forest(
      sim::load_world(std::string(GPMPPI_SOURCE_DIR) + "/launch_cfg/worlds/forest1.yaml"));
  Mapping m(2);
  const int total = static_cast<int>(drive_minutes * 600);
  const long rss0 = rss_kb();
  std::size_t peak = 0;
  const auto t_start = Clock::now();
  for (int k = 0; k < total; ++k) {
    const double a = 1.2 * 0.1 * k / 15.0;
    const double x = 15 * std::cos(a), y = 15 * std::sin(a), yaw = a + M_PI / 2;
    m.scan(forest, x, y, yaw, k);
    m.mapper.insert(m.world, {x, y, 0.385});
    m.mapper.trim(x, y);
    costmap::project(m.mapper, x, y, 200, {0.22, 0.22, 3}, m.inflator, m.map);
    peak = std::max(peak, m.mapper.memory_bytes());
    if (k % 600 == 599) {
      std::fprintf(stderr, "\rdrive: %d of %.0f simulated minutes", (k + 1) / 600, drive_minutes);
    }
  }
  std::fprintf(stderr, "\n");
  std::printf(
      "\n%.0f-minute drive (%d scans, %.1f s of computing): map memory %.1f MB at the end, "
      "%.1f MB at the peak; process RSS grew by %.1f MB\n",
      drive_minutes, total, std::chrono::duration<double>(Clock::now() - t_start).count(),
      m.mapper.memory_bytes() / 1e6, peak / 1e6, (rss_kb() - rss0) / 1024.0);
  return 0;
}

namespace {
const bool kBenchCostmap = register_command("bench", "costmap", [](CLI::App& bench) {
  auto o = std::make_shared<std::pair<int, double>>(50, 10.0);  // scans, drive minutes
  auto* cmd = bench.add_subcommand("costmap", "costmap stages per scan, memory on a long drive");
  cmd->add_option("--scans", o->first, "scans per world")->check(CLI::PositiveNumber);
  cmd->add_option("--drive-minutes", o->second, "simulated minutes of driving")
      ->check(CLI::NonNegativeNumber);
  return Command{cmd, [o] { return bench_costmap(o->first, o->second); }};
});
}  // namespace

}  // namespace gpmppi::tools
