#include "bench/bench_sgp.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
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

struct Start {
  const char* world;
  double x, y, yaw, gx, gy;
};

struct Row {
  std::vector<double> surface, fit, predict, frontiers, total, n, fits, gradients;
  void add(const perception::Recommendation& r) {
    surface.push_back(r.surface_ms);
    fit.push_back(r.fit_ms);
    predict.push_back(r.predict_ms);
    frontiers.push_back(r.frontiers_ms);
    total.push_back(r.surface_ms + r.fit_ms + r.predict_ms + r.frontiers_ms);
    n.push_back(r.points);
    fits.push_back(r.fits);
    gradients.push_back(r.gradients);
  }
  void print(const char* world, const char* scans, const std::string& mode) const {
    auto med = [](const std::vector<double>& v) { return percentile(v, 0.5); };
    std::printf("| %s | %s | %s | %.0f | %.0f / %.0f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |\n",
                world, scans, mode.c_str(), med(n), med(fits), med(gradients), med(surface),
                med(fit), med(predict), med(frontiers), med(total), percentile(total, 0.9));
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

}  // namespace

int bench_sgp(const SgpBenchOptions& o) {
  const Start starts[] = {{"forest1.yaml", -5, -8, 0, 20, 20}, {"maze1.yaml", -5, -8, 1.047, 4, 4}};
  std::printf(
      "| world | scans | mode | n (median) | fits / gradients | surface ms | fit ms | predict ms | "
      "frontiers ms | total ms | total p90 ms |\n"
      "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  struct Floor {
    const Start* start;
    std::vector<perception::SensorPoint> scan;
    std::string which;
    sgp::Hyper hyper;
  };
  std::vector<Floor> floors;
  for (const Start& s : starts) {
    const sim::Scene scene(
        sim::load_world(std::string(GPMPPI_SOURCE_DIR) + "/launch_cfg/worlds/" + s.world));
    sim::Lidar lidar(sim::LidarParams{}, 1);
    std::vector<sim::LidarPoint> cloud;
    auto scan_at = [&](double x, double y) {
      lidar.scan(scene, x, y, s.yaw, 0, cloud);
      std::vector<perception::SensorPoint> points;
      for (const auto& p : cloud) points.push_back({p.x, p.y, p.z});
      return points;
    };
    const std::vector<perception::SensorPoint> start_scan = scan_at(s.x, s.y);
    std::vector<std::vector<perception::SensorPoint>> drive;
    for (int k = 0; k < o.drive; ++k) {
      drive.push_back(
          scan_at(s.x + k * kDriveStep * std::cos(s.yaw), s.y + k * kDriveStep * std::sin(s.yaw)));
    }
    for (const std::string& name : o.modes) {
      perception::RecommenderParams params;
      params.mode = perception::parse_fit_mode(name);
      Row at_start, driving;
      // The first scan of a recommender also makes its buffers (some 5 ms more): one untimed scan,
      // then the start scan again, each time from the initial values.
      perception::Recommender rec(params);
      rec.update(start_scan, s.x, s.y, s.yaw, s.gx, s.gy);
      for (int k = 0; k < o.scans; ++k) {
        rec.reset();
        at_start.add(rec.update(start_scan, s.x, s.y, s.yaw, s.gx, s.gy));
      }
      at_start.print(s.world, "start", name);
      rec.reset();
      for (int k = 0; k < o.drive; ++k) {
        const double x = s.x + k * kDriveStep * std::cos(s.yaw);
        const double y = s.y + k * kDriveStep * std::sin(s.yaw);
        driving.add(rec.update(drive[static_cast<std::size_t>(k)], x, y, s.yaw, s.gx, s.gy));
      }
      if (o.drive > 0) driving.print(s.world, "drive", name);
      if (floors.empty() || floors.back().start != &s) {
        floors.push_back({&s, start_scan, "initial", params.hyper});
      }
      if (params.mode != perception::FitMode::kFixed) {
        floors.push_back({&s, start_scan, "after the " + name + " drive", rec.hyper()});
      }
    }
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
