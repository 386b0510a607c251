#include "bench/bench_lidar.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "command.hpp"
#include "sim/lidar.hpp"
#include "sim/world_file.hpp"

namespace gpmppi::tools {

int bench_lidar(int scans) {
  struct Case {
    const char* world;
    double x, y, yaw;
  };
  const Case cases[] = {{"forest1.yaml", -5, -8, 0}, {"maze1.yaml", -5, -8, 1.047}};
  std::printf("| world | rays | points | median ms/scan | M rays/s |\n|---|---:|---:|---:|---:|\n");
  for (const Case& c : cases) {
    const sim::Scene scene(
        sim::load_world(std::string(GPMPPI_SOURCE_DIR) + "/launch_cfg/worlds/" + c.world));
    sim::Lidar lidar(sim::LidarParams{}, 1);
    std::vector<sim::LidarPoint> cloud;
    cloud.reserve(65536);
    std::vector<double> ms;
    for (int i = 0; i < scans; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      lidar.scan(scene, c.x, c.y, c.yaw, static_cast<std::uint64_t>(i), cloud);
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(ms.begin(), ms.end());
    const double median = ms[ms.size() / 2];
    const int rays = lidar.params().beams * lidar.params().columns;
    std::printf("| %s | %d | %zu | %.2f | %.1f |\n", c.world, rays, cloud.size(), median,
                rays / median / 1e3);
  }
  return 0;
}

namespace {
const bool kBenchLidar = register_command("bench", "lidar", [](CLI::App& bench) {
  auto scans = std::make_shared<int>(200);
  auto* cmd = bench.add_subcommand("lidar", "VLP-16 scan time in Forest #1 and Maze #1");
  cmd->add_option("--scans", *scans, "scans per world")->check(CLI::PositiveNumber);
  return Command{cmd, [scans] { return bench_lidar(*scans); }};
});
}  // namespace

}  // namespace gpmppi::tools
