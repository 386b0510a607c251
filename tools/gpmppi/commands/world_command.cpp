#include "commands/world_command.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "bench/bench_scenes.hpp"
#include "command.hpp"
#include "costmap/local_costmap.hpp"
#include "render/map_image.hpp"
#include "sim/lidar.hpp"
#include "sim/world_file.hpp"

namespace gpmppi::tools {

int world_info(const std::string& path) {
  const sim::World w = sim::load_world(path);
  const sim::Bounds b = sim::bounds(w);
  std::printf(
      "%s\n  name: %s\n  boxes: %zu\n  cylinders: %zu\n  spheres: %zu\n  movers: %zu\n"
      "  bounds: x [%.2f, %.2f], y [%.2f, %.2f] m\n",
      path.c_str(), w.name.c_str(), w.boxes.size(), w.cylinders.size(), w.spheres.size(),
      w.movers.size(), b.min_x, b.max_x, b.min_y, b.max_y);
  return 0;
}

int world_convert(const std::string& in, const std::string& out) {
  sim::save_world_yaml(sim::load_world(in), out);
  std::cout << "wrote " << out << "\n";
  return 0;
}

int world_forest(const sim::ForestParams& params, const std::string& out) {
  sim::World w = sim::generate_forest(params);
  sim::save_world_yaml(w, out);
  std::cout << "wrote " << out << " (" << w.cylinders.size() << " trees)\n";
  return 0;
}

int world_maze(const sim::MazeParams& params, const std::string& out) {
  const sim::Maze m = sim::generate_maze(params);
  sim::save_world_yaml(m.world, out);
  const auto& e = m.ends;
  std::printf(
      "wrote %s (%zu walls)\n  start: [%.2f, %.2f, %.1fdeg]\n  goal: [%.2f, %.2f, %.1fdeg]\n",
      out.c_str(), m.world.boxes.size(), e.start_x, e.start_y, e.start_yaw * 180 / M_PI, e.goal_x,
      e.goal_y, e.goal_yaw * 180 / M_PI);
  return 0;
}

int world_field(const sim::FieldParams& params, const std::string& out) {
  const sim::Field f = sim::generate_field(params);
  sim::save_world_yaml(f.world, out);
  const auto& e = f.ends;
  std::printf(
      "wrote %s (%zu boxes, draw %d)\n  start: [%.2f, %.2f, %.1fdeg]\n  goal: [%.2f, %.2f, "
      "%.1fdeg]\n  shortest way for the footprint: %.2f m\n  narrowest passage: the widest square "
      "through is %.2f m\n",
      out.c_str(), f.world.boxes.size(), f.attempts, e.start_x, e.start_y, e.start_yaw * 180 / M_PI,
      e.goal_x, e.goal_y, e.goal_yaw * 180 / M_PI, f.way_length, f.passage);
  return 0;
}

int world_dynamic(const sim::DynamicParams& params, const std::string& out) {
  const sim::DynamicWorld d = sim::generate_dynamic(params);
  sim::save_world_yaml(d.world, out);
  const auto& e = d.ends;
  std::printf(
      "wrote %s (a %s with %zu movers)\n  start: [%.2f, %.2f, %.1fdeg]\n  goal: [%.2f, "
      "%.2f, %.1fdeg]\n",
      out.c_str(), d.base.c_str(), d.world.movers.size(), e.start_x, e.start_y,
      e.start_yaw * 180 / M_PI, e.goal_x, e.goal_y, e.goal_yaw * 180 / M_PI);
  return 0;
}

namespace {

// Reads columns x, y and (if present) mode of a CSV with a header line; `at` gets the pose
// (x, y, yaw) of the first row at or after time t when it has t and yaw columns.
bool read_trajectory(const std::string& path, double t, std::vector<std::array<double, 2>>& xy,
                     std::vector<int>& mode, std::optional<std::array<double, 3>>& at) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::istringstream h(line);
  for (std::string c; std::getline(h, c, ',');) header.push_back(c);
  int cx = -1, cy = -1, cm = -1, ct = -1, cyaw = -1;
  for (int i = 0; i < static_cast<int>(header.size()); ++i) {
    if (header[i] == "x") cx = i;
    if (header[i] == "y") cy = i;
    if (header[i] == "mode") cm = i;
    if (header[i] == "t") ct = i;
    if (header[i] == "yaw") cyaw = i;
  }
  if (cx < 0 || cy < 0) return false;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::istringstream row(line);
    for (std::string c; std::getline(row, c, ',');) v.push_back(std::strtod(c.c_str(), nullptr));
    if (static_cast<int>(v.size()) <= std::max(cx, cy)) continue;
    xy.push_back({v[cx], v[cy]});
    if (cm >= 0 && cm < static_cast<int>(v.size())) mode.push_back(static_cast<int>(v[cm]));
    if (!at && ct >= 0 && cyaw >= 0 && std::max(ct, cyaw) < static_cast<int>(v.size()) &&
        v[ct] >= t) {
      at = std::array<double, 3>{v[cx], v[cy], v[cyaw]};
    }
  }
  return true;
}

}  // namespace

int render(const RenderOptions& o) {
  const sim::World w = sim::load_world(o.world);
  std::vector<std::array<double, 2>> ends;
  for (const auto& pose : {o.start, o.goal}) {
    if (pose) ends.push_back({(*pose)[0], (*pose)[1]});
  }
  render::MapImage image(render::view_of(w, 1.5, o.pixels_per_meter, ends));
  image.draw_world(w);
  image.draw_movers(w, o.time);
  if (o.costmap_at) {
    const auto [x, y, yaw] = *o.costmap_at;
    const sim::Scene scene(w);
    sim::Lidar lidar(sim::LidarParams{}, 1);
    std::vector<sim::LidarPoint> cloud;
    lidar.scan(scene, x, y, yaw, 0, cloud);
    std::vector<costmap::Point3> points;
    scan_to_world(cloud, x, y, yaw, lidar.params().mount_height, points);
    costmap::OctoMapper mapper(costmap::MapperParams{});
    mapper.insert(points, {x, y, 0.385});
    costmap::Inflator inflator;
    costmap::LocalCostmap map;
    costmap::project(mapper, x, y, 200, {0.22, 0.22, 3.0}, inflator, map);
    image.draw_costmap(map.origin_x, map.origin_y, map.resolution, map.width, map.height,
                       map.cells.data());
  }
  if (!o.trajectory.empty()) {
    std::vector<std::array<double, 2>> xy;
    std::vector<int> mode;
    std::optional<std::array<double, 3>> at;
    if (!read_trajectory(o.trajectory, o.time, xy, mode, at)) {
      std::cerr << o.trajectory << ": cannot read a trajectory (CSV with x and y columns)\n";
      return 2;
    }
    image.draw_path(xy, mode);
    if (at && !w.movers.empty()) {
      char label[32];
      std::snprintf(label, sizeof label, "t = %.1f s", o.time);
      image.draw_pose((*at)[0], (*at)[1], (*at)[2], render::colors::kPath, label);
    }
  }
  if (o.start)
    image.draw_pose((*o.start)[0], (*o.start)[1], (*o.start)[2], render::colors::kStart, "start");
  if (o.goal)
    image.draw_pose((*o.goal)[0], (*o.goal)[1], (*o.goal)[2], render::colors::kGoal, "goal");
  image.draw_title(o.title.empty() ? w.name : o.title);
  image.save_png(o.output);
  std::cout << "wrote " << o.output << "\n";
  return 0;
}

namespace {

const bool kWorldInfo = register_command("world", "info", [](CLI::App& world) {
  auto in = std::make_shared<std::string>();
  auto* cmd = world.add_subcommand("info", "shapes and bounds of a world file");
  cmd->add_option("file", *in, ".yaml, .world/.sdf or .csv tree table")->required();
  return Command{cmd, [in] { return world_info(*in); }};
});

const bool kWorldConvert = register_command("world", "convert", [](CLI::App& world) {
  auto files = std::make_shared<std::pair<std::string, std::string>>();
  auto* cmd = world.add_subcommand("convert", "write a world as the project's YAML");
  cmd->add_option("input", files->first, ".yaml, .world/.sdf or .csv tree table")->required();
  cmd->add_option("output", files->second, "the .yaml to write")->required();
  return Command{cmd, [files] { return world_convert(files->first, files->second); }};
});

const bool kWorldForest = register_command("world", "forest", [](CLI::App& world) {
  auto forest = std::make_shared<sim::ForestParams>();
  auto out = std::make_shared<std::string>();
  auto* cmd = world.add_subcommand("forest", "generate a random forest of trunks");
  cmd->add_option("output", *out, "the .yaml to write")->required();
  cmd->add_option("--min-x", forest->min_x, "area [m]");
  cmd->add_option("--min-y", forest->min_y, "area [m]");
  cmd->add_option("--max-x", forest->max_x, "area [m]");
  cmd->add_option("--max-y", forest->max_y, "area [m]");
  cmd->add_option("--density", forest->density, "trees per m^2")->check(CLI::PositiveNumber);
  cmd->add_option("--min-radius", forest->min_radius, "[m]")->check(CLI::PositiveNumber);
  cmd->add_option("--max-radius", forest->max_radius, "[m]")->check(CLI::PositiveNumber);
  cmd->add_option("--seed", forest->seed, "random seed");
  return Command{cmd, [forest, out] { return world_forest(*forest, *out); }};
});

const bool kWorldMaze = register_command("world", "maze", [](CLI::App& world) {
  auto maze = std::make_shared<sim::MazeParams>();
  auto out = std::make_shared<std::string>();
  auto* cmd = world.add_subcommand(
      "maze", "generate a walled maze with U-shaped dead ends, one across the way to the goal");
  cmd->add_option("output", *out, "the .yaml to write")->required();
  cmd->add_option("--size", maze->size, "side of the square arena [m]")->check(CLI::PositiveNumber);
  cmd->add_option("--traps", maze->traps, "U-shaped dead ends")->check(CLI::PositiveNumber);
  cmd->add_option("--walls", maze->walls, "straight walls")->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", maze->seed, "random seed");
  return Command{cmd, [maze, out] { return world_maze(*maze, *out); }};
});

const bool kWorldDynamic = register_command("world", "dynamic", [](CLI::App& world) {
  auto p = std::make_shared<sim::DynamicParams>();
  auto out = std::make_shared<std::string>();
  auto* cmd = world.add_subcommand(
      "dynamic",
      "generate a world with movers: a forest, maze or field (by seed mod 3) with 3-10 people "
      "and carts crossing the way to the goal");
  cmd->add_option("output", *out, "the .yaml to write")->required();
  cmd->add_option("--seed", p->seed, "random seed")->check(CLI::PositiveNumber);
  return Command{cmd, [p, out] {
                   try {
                     return world_dynamic(*p, *out);
                   } catch (const sim::WorldError& e) {
                     std::cerr << "gpmppi world dynamic: " << e.what() << "\n";
                     return 2;
                   }
                 }};
});

const bool kWorldField = register_command("world", "field", [](CLI::App& world) {
  auto field = std::make_shared<sim::FieldParams>();
  auto out = std::make_shared<std::string>();
  auto* cmd = world.add_subcommand(
      "field", "generate a constrained field: clusters of cells between walls, with a way through");
  cmd->add_option("output", *out, "the .yaml to write")->required();
  cmd->add_option("--seed", field->seed, "random seed");
  cmd->add_option("--fill", field->fill, "probability that a cell starts filled")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--smooth", field->smooth, "rounds of the cellular automaton")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--cells", field->cells, "cells along each side")->check(CLI::Range(1, 46));
  cmd->add_option("--cell", field->cell, "side of a cell [m]")->check(CLI::PositiveNumber);
  return Command{cmd, [field, out] {
                   try {
                     return world_field(*field, *out);
                   } catch (const sim::WorldError& e) {
                     std::cerr << "gpmppi world field: " << e.what() << "\n";
                     return 2;
                   }
                 }};
});

const bool kRender = register_command("", "render", [](CLI::App& app) {
  struct Options {
    RenderOptions render;
    std::vector<double> start, goal, costmap;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("render", "PNG top view of a world and a trajectory");
  cmd->add_option("world", o->render.world, "world file")->required();
  cmd->add_option("--output,-o", o->render.output, "PNG to write");
  cmd->add_option("--trajectory,-t", o->render.trajectory, "CSV with x, y (and mode) columns");
  cmd->add_option("--start", o->start, "x y yaw")->expected(3);
  cmd->add_option("--goal", o->goal, "x y yaw")->expected(3);
  cmd->add_option("--costmap-at", o->costmap,
                  "x y yaw: overlay the costmap of one simulated scan from there")
      ->expected(3);
  cmd->add_option("--scale", o->render.pixels_per_meter, "pixels per metre")
      ->check(CLI::Range(1.0, 200.0));
  cmd->add_option("--title", o->render.title, "caption");
  cmd->add_option("--time", o->render.time,
                  "draw the movers where they are at this time [s], and the robot then")
      ->check(CLI::NonNegativeNumber);
  return Command{cmd, [o] {
                   auto pose = [](const std::vector<double>& v) {
                     return std::array<double, 3>{v[0], v[1], v[2]};
                   };
                   if (o->start.size() == 3) o->render.start = pose(o->start);
                   if (o->goal.size() == 3) o->render.goal = pose(o->goal);
                   if (o->costmap.size() == 3) o->render.costmap_at = pose(o->costmap);
                   return render(o->render);
                 }};
});

}  // namespace

}  // namespace gpmppi::tools
