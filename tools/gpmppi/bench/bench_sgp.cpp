#include "bench/bench_sgp.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "bench/bench_stats.hpp"
#include "command.hpp"
#include "perception/recommender.hpp"
#include "sim/lidar.hpp"
#include "sim/world_file.hpp"

namespace gpmppi::tools {

namespace {

// The drive's step per scan: 1.5 m/s at the LiDAR's 10 Hz, along the start heading (free for the
// 15 scans of the default at both starts).
constexpr double kDriveStep = 0.15;
constexpr int kDriveLength = 15;       // poses of the drive, gone along and back
constexpr double kScanPeriodMs = 100;  // the LiDAR's 10 Hz: the drive's scans come this far apart

struct Start {
  const char* world;
  double x, y, yaw, gx, gy;
};

struct Row {
  std::vector<double> surface, fit, predict, frontiers, wait, total, n;
  std::vector<double> optimise, iterations, fits, gradients;  // per hand-over
  int waits = 0;                                              // hand-overs that waited
  void add(const perception::Recommendation& r) {
    surface.push_back(r.surface_ms);
    fit.push_back(r.fit_ms);
    predict.push_back(r.predict_ms);
    frontiers.push_back(r.frontiers_ms);
    wait.push_back(r.handover.wait_ms);
    total.push_back(r.surface_ms + r.handover.wait_ms + r.fit_ms + r.predict_ms + r.frontiers_ms);
    n.push_back(r.points);
    if (!r.handover.taken) return;
    optimise.push_back(r.handover.optimise_ms);
    iterations.push_back(r.handover.iterations);
    fits.push_back(r.handover.fits);
    gradients.push_back(r.handover.gradients);
    waits += r.handover.wait_ms > 0.1;
  }
  void print(const char* world, const char* scans, const std::string& mode) const {
    auto med = [](const std::vector<double>& v) { return percentile(v, 0.5); };
    std::printf("| %s | %s | %s | %.0f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |\n", world,
                scans, mode.c_str(), med(n), med(surface), med(wait), med(fit), med(predict),
                med(frontiers), med(total), percentile(total, 0.99));
    std::fflush(stdout);
  }
  void print_optimiser(const char* world, const std::string& mode, int refresh) const {
    auto med = [](const std::vector<double>& v) { return percentile(v, 0.5); };
    std::printf("| %s | %s | %zu | %d (%.0f ms) | %.0f / %.0f / %.0f | %.0f | %.0f | %d |\n", world,
                mode.c_str(), optimise.size(), refresh, refresh * kScanPeriodMs, med(iterations),
                med(fits), med(gradients), med(optimise), percentile(optimise, 0.99), waits);
    std::fflush(stdout);
  }
};

// The core's clock from /proc/cpuinfo [GHz]; 0 when it does not say.
double clock_ghz() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("cpu MHz", 0) == 0) return std::stod(line.substr(line.find(':') + 1)) / 1000;
  }
  return 0;
}

// One fit and one gradient of the start scan, timed and set beside the time their matrix
// arithmetic would take at the core's peak: two 256-bit FMA pipes, 16 double or 32 float flops a
// cycle (AVX2, what the portable build targets).
void floor_row(const char* world, const char* which,
               const std::vector<perception::SensorPoint>& scan,
               const perception::RecommenderParams& params, const sgp::Hyper& hyper, int reps) {
  Eigen::MatrixXd X;
  Eigen::VectorXd y;
  perception::occupancy_surface(scan, params.surface, X, y);
  perception::sort_by_azimuth(X, y);
  const Eigen::MatrixXd Z = perception::pick_inducing(X, params.inducing);
  sgp::Sgpr model;
  std::vector<double> fit, gradient;
  using Clock = std::chrono::steady_clock;
  for (int k = 0; k < reps; ++k) {
    auto t0 = Clock::now();
    model.fit(X, y, Z, hyper);
    auto t1 = Clock::now();
    model.gradient();
    auto t2 = Clock::now();
    fit.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    gradient.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
  }
  const sgp::Sgpr::Work w = model.work();
  const double ghz = clock_ghz();
  auto peak_ms = [&](double dbl, double flt) {
    return ghz > 0 ? (dbl / 16 + flt / 32) / (ghz * 1e6) : 0.0;
  };
  const double fit_peak = peak_ms(w.fit_double, w.fit_float);
  const double grad_peak = peak_ms(w.gradient_double, w.gradient_float);
  const double fit_ms = percentile(fit, 0.5), grad_ms = percentile(gradient, 0.5);
  std::printf(
      "| %s | %s | %.3f | %.2f | %ld | %.2f | %.0f + %.0f | %.0f | %.1f | %.1f | %.1f | %.0f + "
      "%.0f | %.0f | "
      "%.1f | %.1f | %.1f |\n",
      world, which, hyper.lengthscales[0], hyper.alpha, static_cast<long>(X.rows()),
      model.band_fraction(), w.fit_double / 1e6, w.fit_float / 1e6, w.fit_entries / 1e3, fit_ms,
      fit_peak, fit_ms / fit_peak, w.gradient_double / 1e6, w.gradient_float / 1e6,
      w.gradient_entries / 1e3, grad_ms, grad_peak, grad_ms / grad_peak);
  std::fflush(stdout);
}

// The drive's k-th pose index: along the kDriveLength poses from the start, then back, and again.
int drive_pose(int k) {
  const int period = 2 * (kDriveLength - 1);
  const int i = k % period;
  return i < kDriveLength ? i : period - i;
}

// A start scan and the hyper-parameters to set the floor of its fit at.
struct Floor {
  const Start* start;
  std::vector<perception::SensorPoint> scan;
  std::string which;
  sgp::Hyper hyper;
};
// An optimising mode's drive, for the hand-over table.
struct Optimiser {
  std::string world, mode;
  Row drive;
};

// Every mode on one world: the start scan's rows (fixed mode) and the drive's, paced at the LiDAR's
// period; what the floor and hand-over tables need.
void run_world(const Start& s, const SgpBenchOptions& o, std::vector<Floor>& floors,
               std::vector<Optimiser>& optimisers) {
  const sim::Scene scene(
      sim::load_world(std::string(GPMPPI_SOURCE_DIR) + "/launch_cfg/worlds/" + s.world));
  sim::Lidar lidar(sim::LidarParams{}, 1);
  std::vector<sim::LidarPoint> cloud;
  auto pose = [&](int i) {
    return std::array<double, 2>{s.x + i * kDriveStep * std::cos(s.yaw),
                                 s.y + i * kDriveStep * std::sin(s.yaw)};
  };
  auto scan_at = [&](double x, double y) {
    lidar.scan(scene, x, y, s.yaw, 0, cloud);
    std::vector<perception::SensorPoint> points;
    for (const auto& p : cloud) points.push_back({p.x, p.y, p.z});
    return points;
  };
  const std::vector<perception::SensorPoint> start_scan = scan_at(s.x, s.y);
  std::vector<std::vector<perception::SensorPoint>> drive;
  for (int i = 0; i < kDriveLength; ++i) drive.push_back(scan_at(pose(i)[0], pose(i)[1]));
  floors.push_back({&s, start_scan, "initial", perception::RecommenderParams{}.hyper});
  for (const std::string& name : o.modes) {
    perception::RecommenderParams params;
    params.mode = perception::parse_fit_mode(name);
    const bool fixed = params.mode == perception::FitMode::kFixed;
    Row at_start, driving;
    // The first scan of a recommender also makes its buffers (some 5 ms more): one untimed scan,
    // then the start scan again, each time from the initial values.
    perception::Recommender rec(params);
    rec.update(start_scan, s.x, s.y, s.yaw, s.gx, s.gy);
    for (int k = 0; k < o.scans; ++k) {
      rec.reset();
      at_start.add(rec.update(start_scan, s.x, s.y, s.yaw, s.gx, s.gy));
    }
    if (fixed) at_start.print(s.world, "start", name);
    rec.reset();
    // The drive's scans 100 ms apart, as the LiDAR sends them: the optimiser runs beside.
    auto next = std::chrono::steady_clock::now();
    for (int k = 0; k < o.drive; ++k) {
      std::this_thread::sleep_until(next);
      next += std::chrono::microseconds(static_cast<int>(kScanPeriodMs * 1000));
      const int i = drive_pose(k);
      driving.add(rec.update(drive[static_cast<std::size_t>(i)], pose(i)[0], pose(i)[1], s.yaw,
                             s.gx, s.gy));
    }
    if (o.drive > 0) driving.print(s.world, "drive", name);
    if (!fixed) {
      optimisers.push_back({s.world, name, driving});
      floors.push_back({&s, start_scan, "after the " + name + " drive", rec.hyper()});
    }
  }
}

}  // namespace

int bench_sgp(const SgpBenchOptions& o) {
  const Start starts[] = {{"forest1.yaml", -5, -8, 0, 20, 20}, {"maze1.yaml", -5, -8, 1.047, 4, 4}};
  std::printf(
      "| world | scans | mode | n (median) | surface ms | wait ms | fit ms | predict ms | "
      "frontiers ms | total ms | total p99 ms |\n"
      "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  std::vector<Floor> floors;
  std::vector<Optimiser> optimisers;
  for (const Start& s : starts) run_world(s, o, floors, optimisers);
  std::printf(
      "\nThe optimiser beside the scans (hyper, full): its hand-overs in the drive, the refresh "
      "period, its median L-BFGS iterations / bound evaluations / gradients, its time on its own "
      "thread, and the hand-overs that waited for it.\n\n"
      "| world | mode | hand-overs | refresh: scans (ms) | iterations / fits / gradients | "
      "optimise ms | optimise p99 ms | waited |\n|---|---|---:|---:|---:|---:|---:|---:|\n");
  const int refresh = perception::RecommenderParams{}.refresh_scans;
  for (const Optimiser& op : optimisers) {
    op.drive.print_optimiser(op.world.c_str(), op.mode, refresh);
  }
  // Where the floor is: the same start scan at the initial hyper-parameters (fixed mode's) and at
  // those each optimising drive ended with (its bands are wider).
  std::printf(
      "\n| world | hyper-parameters | azimuth lengthscale | alpha | n | band fraction | fit Mflop "
      "(double + float) | fit "
      "kernel entries (k) | fit ms | at peak ms | ratio | gradient Mflop (double + float) | "
      "gradient entries (k) | gradient ms | at peak ms | ratio |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const Floor& f : floors) {
    floor_row(f.start->world, f.which.c_str(), f.scan, perception::RecommenderParams{}, f.hyper,
              o.scans);
  }
  std::printf(
      "(clock %.2f GHz from /proc/cpuinfo; peak = 16 double or 32 float flops a cycle, "
      "matrix arithmetic only: the kernel entries' logs and exps come on top)\n",
      clock_ghz());
  return 0;
}

namespace {
const bool kBenchSgp = register_command("bench", "sgp", [](CLI::App& bench) {
  auto o = std::make_shared<SgpBenchOptions>();
  o->modes = perception::fit_mode_names();
  auto* cmd = bench.add_subcommand("sgp", "the GP-subgoal recommender's stages per scan");
  cmd->add_option("--scans", o->scans, "fits of each start scan, each from the initial values")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--drive", o->drive, "scans of the drive from each start, warm-started")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--modes", o->modes, "fit modes to run")
      ->check(CLI::IsMember(perception::fit_mode_names()));
  return Command{cmd, [o] { return bench_sgp(*o); }};
});
}  // namespace

}  // namespace gpmppi::tools
