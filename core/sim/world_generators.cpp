#include "sim/world_generators.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <random>
#include <string>
#include <vector>

#include "sim/scene.hpp"

namespace gpmppi::sim {

World generate_forest(const ForestParams& p) {
  if (!(p.max_x > p.min_x && p.max_y > p.min_y && p.density > 0 && p.min_radius > 0 &&
        p.max_radius >= p.min_radius && p.trunk_height > 0)) {
    throw WorldError("forest: area, density, radii and height must be positive and ordered");
  }
  std::mt19937_64 rng(p.seed);
  std::uniform_real_distribution<double> ux(p.min_x, p.max_x), uy(p.min_y, p.max_y),
      ur(p.min_radius, p.max_radius);
  const auto target =
      static_cast<std::size_t>(std::llround(p.density * (p.max_x - p.min_x) * (p.max_y - p.min_y)));
  World w;
  w.name = "forest";
  std::size_t attempts = 0;
  while (w.cylinders.size() < target && attempts++ < target * 100) {
    Cylinder k{"tree" + std::to_string(w.cylinders.size()),
               ux(rng),
               uy(rng),
               p.trunk_height / 2,
               ur(rng),
               p.trunk_height};
    bool free = true;
    for (const Cylinder& o : w.cylinders) {
      if (std::hypot(o.x - k.x, o.y - k.y) < o.radius + k.radius + 0.05) {
        free = false;
        break;
      }
    }
    if (free) w.cylinders.push_back(k);
  }
  return w;
}

namespace {

constexpr double kCell = 0.1;  // [m] of the drivability grid
constexpr double kGap = 1.5;   // [m] at least between a maze's traps and walls

// Cells of the area within clearance of an obstacle (any height from the ground to 1 m).
struct Grid {
  double x0 = 0, y0 = 0;
  int nx = 0, ny = 0;
  std::vector<std::uint8_t> blocked;
  bool cell(double x, double y, int& i, int& j) const {
    i = static_cast<int>(std::floor((x - x0) / kCell));
    j = static_cast<int>(std::floor((y - y0) / kCell));
    return i >= 0 && j >= 0 && i < nx && j < ny;
  }
};

Grid blocked_grid(const Scene& scene, const Bounds& area, double clearance) {
  Grid g;
  g.x0 = area.min_x;
  g.y0 = area.min_y;
  g.nx = static_cast<int>(std::ceil((area.max_x - area.min_x) / kCell));
  g.ny = static_cast<int>(std::ceil((area.max_y - area.min_y) / kCell));
  std::vector<std::uint8_t> solid(static_cast<std::size_t>(g.nx) * g.ny, 0);
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      solid[static_cast<std::size_t>(j) * g.nx + i] =
          scene.occupied(g.x0 + (i + 0.5) * kCell, g.y0 + (j + 0.5) * kCell, 0.0, 1.0);
    }
  }
  const int r = static_cast<int>(std::ceil(clearance / kCell));
  std::vector<std::pair<int, int>> disc;
  for (int dj = -r; dj <= r; ++dj) {
    for (int di = -r; di <= r; ++di) {
      if (std::hypot(di, dj) * kCell <= clearance + kCell / 2) disc.push_back({di, dj});
    }
  }
  g.blocked.assign(solid.size(), 0);
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      if (!solid[static_cast<std::size_t>(j) * g.nx + i]) continue;
      for (const auto& [di, dj] : disc) {
        const int a = i + di, b = j + dj;
        if (a >= 0 && b >= 0 && a < g.nx && b < g.ny) {
          g.blocked[static_cast<std::size_t>(b) * g.nx + a] = 1;
        }
      }
    }
  }
  return g;
}

bool connected(const Grid& g, double x0, double y0, double x1, double y1) {
  int i0, j0, i1, j1;
  if (!g.cell(x0, y0, i0, j0) || !g.cell(x1, y1, i1, j1)) return false;
  auto at = [&](int i, int j) { return static_cast<std::size_t>(j) * g.nx + i; };
  if (g.blocked[at(i0, j0)] || g.blocked[at(i1, j1)]) return false;
  std::vector<std::uint8_t> seen(g.blocked.size(), 0);
  std::deque<std::pair<int, int>> open{{i0, j0}};
  seen[at(i0, j0)] = 1;
  while (!open.empty()) {
    const auto [i, j] = open.front();
    open.pop_front();
    if (i == i1 && j == j1) return true;
    const int next[4][2] = {{i + 1, j}, {i - 1, j}, {i, j + 1}, {i, j - 1}};
    for (const auto& n : next) {
      if (n[0] < 0 || n[1] < 0 || n[0] >= g.nx || n[1] >= g.ny) continue;
      const std::size_t k = at(n[0], n[1]);
      if (seen[k] || g.blocked[k]) continue;
      seen[k] = 1;
      open.push_back({n[0], n[1]});
    }
  }
  return false;
}

// Nothing within clearance of (x, y), probed every 5 cm: finer than the thinnest trunk.
bool clear_of(const Scene& scene, double x, double y, double clearance) {
  constexpr double kProbe = 0.05;
  for (double dy = -clearance; dy <= clearance; dy += kProbe) {
    for (double dx = -clearance; dx <= clearance; dx += kProbe) {
      if (std::hypot(dx, dy) <= clearance && scene.occupied(x + dx, y + dy, 0.0, 1.0)) {
        return false;
      }
    }
  }
  return true;
}

std::optional<Endpoints> pick(const Scene& scene, const Bounds& area, const EndpointRules& rules,
                              std::mt19937_64& rng) {
  const Grid grid = blocked_grid(scene, area, rules.drive_clearance);
  std::uniform_real_distribution<double> ux(area.min_x + rules.margin, area.max_x - rules.margin),
      uy(area.min_y + rules.margin, area.max_y - rules.margin);
  for (int attempt = 0; attempt < 200; ++attempt) {
    const double sx = ux(rng), sy = uy(rng), gx = ux(rng), gy = uy(rng);
    const double d = std::hypot(gx - sx, gy - sy);
    if (d < rules.min_distance || d > rules.max_distance) continue;
    if (!clear_of(scene, sx, sy, rules.clearance) || !clear_of(scene, gx, gy, rules.clearance)) {
      continue;
    }
    if (!connected(grid, sx, sy, gx, gy)) continue;
    const double yaw = std::atan2(gy - sy, gx - sx);
    return Endpoints{sx, sy, yaw, gx, gy, yaw};
  }
  return std::nullopt;
}

Box wall(const std::string& name, double x, double y, double yaw, double length,
         const MazeParams& p) {
  return {name, x, y, p.wall_height / 2, yaw, length, p.wall_thickness, p.wall_height};
}

// The three walls of a U whose open side faces `facing` [rad], its back's centre at (x, y).
void add_trap(World& w, double x, double y, double facing, double width, double depth,
              const MazeParams& p) {
  const double cx = std::cos(facing), cy = std::sin(facing);  // toward the opening
  const double px = -cy, py = cx;                             // across it
  const std::string n = "trap" + std::to_string(w.boxes.size());
  w.boxes.push_back(wall(n + "_back", x, y, facing + M_PI / 2, width, p));
  for (double side : {-1.0, 1.0}) {
    w.boxes.push_back(wall(n + (side < 0 ? "_right" : "_left"),
                           x + side * width / 2 * px + depth / 2 * cx,
                           y + side * width / 2 * py + depth / 2 * cy, facing, depth, p));
  }
}

}  // namespace

bool drivable(const World& world, const Bounds& area, double x0, double y0, double x1, double y1,
              double clearance) {
  const Scene scene(world);
  return connected(blocked_grid(scene, area, clearance), x0, y0, x1, y1);
}

std::optional<Endpoints> pick_endpoints(const World& world, const Bounds& area,
                                        const EndpointRules& rules, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  return pick(Scene(world), area, rules, rng);
}

Maze generate_maze(const MazeParams& p) {
  if (!(p.size > 2 * p.rules.margin + p.rules.min_distance / std::sqrt(2.0)) || p.traps < 1 ||
      p.walls < 0 || !(p.wall_thickness > 0) || !(p.wall_height > 0)) {
    throw WorldError("maze: the arena must hold the start-goal distance; traps >= 1, walls >= 0");
  }
  std::mt19937_64 rng(p.seed);
  std::uniform_real_distribution<double> u01(0, 1);
  const double h = p.size / 2;
  const Bounds area{-h, -h, h, h};
  for (int attempt = 0; attempt < 100; ++attempt) {
    // Start and goal first, on empty ground, so that a trap can stand across their way.
    World empty;
    const auto ends = pick(Scene(empty), area, p.rules, rng);
    if (!ends) continue;
    Maze m;
    m.world.name = "maze";
    for (int k = 0; k < 4; ++k) {
      const double a = k * M_PI / 2;
      m.world.boxes.push_back(wall("arena" + std::to_string(k), h * std::cos(a), h * std::sin(a),
                                   a + M_PI / 2, p.size + p.wall_thickness, p));
    }
    // Each trap and wall keeps a disc around it clear of the others, so that none closes
    // another's way, and stays inside the arena.
    struct Disc {
      double x, y, r;
    };
    std::vector<Disc> taken{{ends->start_x, ends->start_y, p.rules.clearance + 1},
                            {ends->goal_x, ends->goal_y, p.rules.clearance + 1}};
    auto fits = [&](double x, double y, double r) {
      if (std::abs(x) + r > h - 1 || std::abs(y) + r > h - 1) return false;
      for (const Disc& d : taken) {
        if (std::hypot(x - d.x, y - d.y) < r + d.r + kGap) return false;
      }
      return true;
    };
    const double dx = ends->goal_x - ends->start_x, dy = ends->goal_y - ends->start_y;
    const double along = 0.4 + 0.2 * u01(rng);
    std::uniform_real_distribution<double> ux(-h + 2, h - 2);
    for (int k = 0, tries = 0; k < p.traps && tries < 200; ++tries) {
      const double width = 3.0 + 1.5 * u01(rng), depth = 2.0 + 1.5 * u01(rng);
      // The first across the way, open toward the start; the others anywhere.
      const double x = k == 0 ? ends->start_x + along * dx : ux(rng);
      const double y = k == 0 ? ends->start_y + along * dy : ux(rng);
      const double facing = k == 0 ? std::atan2(-dy, -dx) : 2 * M_PI * u01(rng);
      const double cx = x + depth / 2 * std::cos(facing), cy = y + depth / 2 * std::sin(facing);
      const double r = std::hypot(width / 2, depth / 2);
      if (k > 0 && !fits(cx, cy, r)) continue;
      add_trap(m.world, x, y, facing, width, depth, p);
      taken.push_back({cx, cy, r});
      ++k;
    }
    for (int k = 0, tries = 0; k < p.walls && tries < 200; ++tries) {
      const double x = ux(rng), y = ux(rng), length = 3.0 + 4.0 * u01(rng);
      if (!fits(x, y, length / 2)) continue;
      const double yaw = u01(rng) < 0.5 ? 0.0 : M_PI / 2;
      m.world.boxes.push_back(wall("wall" + std::to_string(k), x, y, yaw, length, p));
      taken.push_back({x, y, length / 2});
      ++k;
    }
    if (static_cast<int>(m.world.boxes.size()) != 4 + 3 * p.traps + p.walls) continue;
    const Scene scene(m.world);
    if (!clear_of(scene, ends->start_x, ends->start_y, p.rules.clearance) ||
        !clear_of(scene, ends->goal_x, ends->goal_y, p.rules.clearance) ||
        !connected(blocked_grid(scene, area, p.rules.drive_clearance), ends->start_x, ends->start_y,
                   ends->goal_x, ends->goal_y)) {
      continue;
    }
    m.ends = *ends;
    return m;
  }
  throw WorldError("maze: no maze with a drivable way from start to goal in 100 attempts");
}

}  // namespace gpmppi::sim
