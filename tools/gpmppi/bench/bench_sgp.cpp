#include "bench/bench_sgp.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "command.hpp"
#include "perception/recommender.hpp"
#include "sim/lidar.hpp"
#include "sim/world_file.hpp"

namespace gpmppi::tools {

int bench_sgp(int scans, const std::vector<std::string>& modes) {
  struct Case {
    const char* world;
    double x, y, yaw, gx, gy;
  };
  const Case cases[] = {{"forest1.yaml", -5, -8, 0, 20, 20}, {"maze1.yaml", -5, -8, 1.047, 4, 4}};
  std::printf(
      "| world | mode | n | m | iterations | fits | gradients | surface ms | fit ms | predict ms | "
      "frontiers ms | "
      "total ms |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const Case& c : cases) {
    const sim::Scene scene(
        sim::load_world(std::string(GPMPPI_SOURCE_DIR) + "/launch_cfg/worlds/" + c.world));
    sim::Lidar lidar(sim::LidarParams{}, 1);
    std::vector<sim::LidarPoint> cloud;
    lidar.scan(scene, c.x, c.y, c.yaw, 0, cloud);
    std::vector<perception::SensorPoint> points;
    for (const auto& p : cloud) points.push_back({p.x, p.y, p.z});
    for (const std::string& name : modes) {
      const perception::FitMode mode = perception::parse_fit_mode(name);
      perception::RecommenderParams params;
      params.mode = mode;
      perception::Recommender rec(params);
      std::vector<double> surface, fit, predict, frontiers;
      int n = 0, m = 0, iterations = 0, fits = 0, gradients = 0;
      for (int k = 0; k < scans; ++k) {  // the same scan again: the warm start is exercised
        const auto& r = rec.update(points, c.x, c.y, c.yaw, c.gx, c.gy);
        surface.push_back(r.surface_ms);
        fit.push_back(r.fit_ms);
        predict.push_back(r.predict_ms);
        frontiers.push_back(r.frontiers_ms);
        n = r.points;
        m = r.inducing;
        iterations = r.iterations;
        fits = r.fits;
        gradients = r.gradients;
      }
      auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
      };
      const double total = median(surface) + median(fit) + median(predict) + median(frontiers);
      std::printf("| %s | %s | %d | %d | %d | %d | %d | %.1f | %.1f | %.1f | %.1f | %.1f |\n",
                  c.world, name.c_str(), n, m, iterations, fits, gradients, median(surface),
                  median(fit), median(predict), median(frontiers), total);
      std::fflush(stdout);
    }
  }
  return 0;
}

namespace {
const bool kBenchSgp = register_command("bench", "sgp", [](CLI::App& bench) {
  struct Options {
    int scans = 3;
    std::vector<std::string> modes = perception::fit_mode_names();
  };
  auto o = std::make_shared<Options>();
  auto* cmd = bench.add_subcommand("sgp", "the GP-subgoal recommender's stages per scan");
  cmd->add_option("--scans", o->scans, "scans per world and mode")->check(CLI::PositiveNumber);
  cmd->add_option("--modes", o->modes, "fit modes to run")
      ->check(CLI::IsMember(perception::fit_mode_names()));
  return Command{cmd, [o] { return bench_sgp(o->scans, o->modes); }};
});
}  // namespace

}  // namespace gpmppi::tools
