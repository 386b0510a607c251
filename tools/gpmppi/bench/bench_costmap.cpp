#include "bench/bench_costmap.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "bench/bench_scenes.hpp"
#include "bench/bench_stats.hpp"
#include "command.hpp"
#include "costmap/local_costmap.hpp"
#include "costmap/mover_tracker.hpp"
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
  explicit Mapping(std::uint64_t seed, const costmap::MapperParams& params = {})
      : lidar(sim::LidarParams{}, seed), mapper(params) {}
  // A scan from (x, y, yaw), in the world frame, into `world`.
  void scan(const sim::Scene& scene, double x, double y, double yaw, int k) {
    lidar.scan(scene, x, y, yaw, static_cast<std::uint64_t>(k), cloud);
    scan_to_world(cloud, x, y, yaw, 0.385, world);
  }
  sim::Lidar lidar;
  costmap::OctoMapper mapper;
  costmap::Inflator inflator;
  costmap::LocalCostmap map;
  std::vector<sim::LidarPoint> cloud;
  std::vector<costmap::Point3> world;
};

// A person (radius 0.25 m) crosses 3 m ahead of a robot standing at the origin, back and forth
// over 6 m at `speed`, for 30 s, a scan every 0.1 s (the sim's), nothing behind it. Per cell
// its surface enters on the side it shows the sensor, scans until the cell reads lethal; per
// cell it leaves that read lethal, seconds until it reads lethal no more; trails: cells left
// lethal to the end. All in the planner's costmap before inflation.
struct Lags {
  std::vector<double> enter_scans, leave_s;
  int trails = 0;                // cells still lethal at the end, long after it left them
  std::vector<double> track_ms;  // the tracker's update per scan
  int tracked = 0;               // scans with the person tracked as a mover
};
Lags mover_lags(double speed) {
  sim::World w;
  sim::Mover person;
  person.name = "person";
  person.radius = 0.25;
  person.motion = {sim::Motion::Kind::kSegment, {{3, -3}, {3, 3}}, speed, 1};
  w.movers.push_back(person);
  sim::Scene scene(w);
  costmap::MapperParams params;
  params.persist_scans = 10;  // the short memory for movers (docs/design.md, Movers)
  Mapping m(3, params);
  costmap::MoverTracker tracker{costmap::TrackerParams{}};
  constexpr int kSize = 200;
  constexpr double kDt = 0.1;
  const auto inside = [&](double t, double cx, double cy) {
    const sim::MoverPose p = scene.movers().paths()[0].at(t);
    return std::hypot(cx - p.x, cy - p.y) <= person.radius;
  };
  std::vector<double> entered(kSize * kSize, -1), left(kSize * kSize, -1);
  std::vector<bool> was_lethal(kSize * kSize, false);
  Lags lags;
  const int scans = 300;
  for (int k = 0; k < scans; ++k) {
    const double t = k * kDt;
    scene.place_movers(t);
    m.scan(scene, 0, 0, 0, k);
    m.mapper.insert(m.world, {0, 0, 0.385});
    const auto t0 = Clock::now();
    tracker.update(t, m.mapper.fresh());
    lags.track_ms.push_back(ms_since(t0));
    lags.tracked += tracker.movers().size() == 1;
    costmap::project(m.mapper, 0, 0, kSize, {0, 0, 3}, m.inflator, m.map);
    const sim::MoverPose p = scene.movers().poses()[0];
    for (int j = 0; j < kSize; ++j) {
      for (int i = 0; i < kSize; ++i) {
        const std::size_t c = static_cast<std::size_t>(j) * kSize + i;
        const double cx = m.map.origin_x + (i + 0.5) * 0.05, cy = m.map.origin_y + (j + 0.5) * 0.05;
        const bool now = inside(t, cx, cy), before = k > 0 && inside(t - kDt, cx, cy);
        const bool lethal = m.map.cells[c] == costmap::kLethal;
        // Entered, on its surface toward the sensor at the origin (within 60 degrees of the line
        // of sight): the part a scan can see.
        const double ox = cx - p.x, oy = cy - p.y, to = std::hypot(p.x, p.y);
        if (now && !before && std::hypot(ox, oy) >= person.radius - 0.04 &&
            -(ox * p.x + oy * p.y) / (std::hypot(ox, oy) * to + 1e-12) > 0.5) {
          entered[c] = t;
        }
        if (entered[c] >= 0 && lethal) {
          lags.enter_scans.push_back(std::round((t - entered[c]) / kDt));
          entered[c] = -1;
        }
        if (!now && before && was_lethal[c]) left[c] = t;
        if (left[c] >= 0 && !lethal) {
          lags.leave_s.push_back(t - left[c]);
          left[c] = -1;
        }
        if (now) left[c] = -1;
        was_lethal[c] = lethal;
      }
    }
  }
  for (double l : left) lags.trails += l >= 0 && l < (scans - 20) * kDt;
  return lags;
}

void print_mover_lags() {
  std::printf(
      "\nA person crossing 3 m ahead, back and forth over 6 m, 30 s (costmap before "
      "inflation, persist_scans 10):\n\n| speed | cells entered | scans to lethal: p50 / p99 / max "
      "| cells left | s "
      "to not lethal: p50 / p99 / max | trails | tracked | tracker ms |\n"
      "|---:|---:|---|---:|---|---:|---:|---:|\n");
  for (double speed : {0.3, 0.8, 1.5}) {
    const Lags l = mover_lags(speed);
    std::printf(
        "| %.1f m/s | %zu | %.0f / %.0f / %.0f | %zu | %.2f / %.2f / %.2f | %d | %d of 300 | %.3f "
        "|\n",
        speed, l.enter_scans.size(), percentile(l.enter_scans, 0.5),
        percentile(l.enter_scans, 0.99), percentile(l.enter_scans, 1), l.leave_s.size(),
        percentile(l.leave_s, 0.5), percentile(l.leave_s, 0.99), percentile(l.leave_s, 1), l.trails,
        l.tracked, median(l.track_ms));
    std::fflush(stdout);
  }
}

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

  print_mover_lags();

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
