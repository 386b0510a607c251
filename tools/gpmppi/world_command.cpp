#include "world_command.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "bench_scenes.hpp"
#include "costmap/local_costmap.hpp"
#include "render/map_image.hpp"
#include "sim/lidar.hpp"
#include "sim/world_file.hpp"

namespace gpmppi::tools {

int world_info(const std::string& path) {
  try {
    const sim::World w = sim::load_world(path);
    const sim::Bounds b = sim::bounds(w);
    std::printf(
        "%s\n  name: %s\n  boxes: %zu\n  cylinders: %zu\n  spheres: %zu\n"
        "  bounds: x [%.2f, %.2f], y [%.2f, %.2f] m\n",
        path.c_str(), w.name.c_str(), w.boxes.size(), w.cylinders.size(), w.spheres.size(), b.min_x,
        b.max_x, b.min_y, b.max_y);
    return 0;
  } catch (const sim::WorldError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}

int world_convert(const std::string& in, const std::string& out) {
  try {
    sim::save_world_yaml(sim::load_world(in), out);
    std::cout << "wrote " << out << "\n";
    return 0;
  } catch (const sim::WorldError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}

int world_forest(const sim::ForestParams& params, const std::string& out) {
  try {
    sim::World w = sim::generate_forest(params);
    sim::save_world_yaml(w, out);
    std::cout << "wrote " << out << " (" << w.cylinders.size() << " trees)\n";
    return 0;
  } catch (const sim::WorldError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}

int world_maze(const sim::MazeParams& params, const std::string& out) {
  try {
    const sim::Maze m = sim::generate_maze(params);
    sim::save_world_yaml(m.world, out);
    const auto& e = m.ends;
    std::printf(
        "wrote %s (%zu walls)\n  start: [%.2f, %.2f, %.1fdeg]\n  goal: [%.2f, %.2f, %.1fdeg]\n",
        out.c_str(), m.world.boxes.size(), e.start_x, e.start_y, e.start_yaw * 180 / M_PI, e.goal_x,
        e.goal_y, e.goal_yaw * 180 / M_PI);
    return 0;
  } catch (const sim::WorldError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}

namespace {

// Reads columns x, y and (if present) mode of a CSV with a header line.
bool read_trajectory(const std::string& path, std::vector<std::array<double, 2>>& xy,
                     std::vector<int>& mode) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::istringstream h(line);
  for (std::string c; std::getline(h, c, ',');) header.push_back(c);
  int cx = -1, cy = -1, cm = -1;
  for (int i = 0; i < static_cast<int>(header.size()); ++i) {
    if (header[i] == "x") cx = i;
    if (header[i] == "y") cy = i;
    if (header[i] == "mode") cm = i;
  }
  if (cx < 0 || cy < 0) return false;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::istringstream row(line);
    for (std::string c; std::getline(row, c, ',');) v.push_back(std::strtod(c.c_str(), nullptr));
    if (static_cast<int>(v.size()) <= std::max(cx, cy)) continue;
    xy.push_back({v[cx], v[cy]});
    if (cm >= 0 && cm < static_cast<int>(v.size())) mode.push_back(static_cast<int>(v[cm]));
  }
  return true;
}

}  // namespace

int render(const RenderOptions& o) {
  try {
    const sim::World w = sim::load_world(o.world);
    render::MapImage image(render::view_of(w, 1.0, o.pixels_per_meter));
    image.draw_world(w);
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
      if (!read_trajectory(o.trajectory, xy, mode)) {
        std::cerr << o.trajectory << ": cannot read a trajectory (CSV with x and y columns)\n";
        return 2;
      }
      image.draw_path(xy, mode);
    }
    if (o.start)
      image.draw_pose((*o.start)[0], (*o.start)[1], (*o.start)[2], render::colors::kStart, "start");
    if (o.goal)
      image.draw_pose((*o.goal)[0], (*o.goal)[1], (*o.goal)[2], render::colors::kGoal, "goal");
    image.draw_title(o.title.empty() ? w.name : o.title);
    image.save_png(o.output);
    std::cout << "wrote " << o.output << "\n";
    return 0;
  } catch (const sim::WorldError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "gpmppi render: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace gpmppi::tools
