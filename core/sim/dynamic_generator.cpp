#include "sim/dynamic_generator.hpp"

#include <algorithm>
#include <cmath>

#include "sim/field_generator.hpp"
#include "sim/movers.hpp"
#include "sim/random.hpp"
#include "sim/scene.hpp"

namespace gpmppi::sim {

namespace {

// The base world of seed: a sparse forest, a maze or a field, as the benches make them.
DynamicWorld base_world(std::uint64_t seed) {
  DynamicWorld d;
  switch (seed % 3) {
    case 0: {
      const double h = 20, density = 0.05 + 0.1 * uniform(seed, 1, 0);
      d.world = generate_forest({-h, -h, h, h, density, 0.1, 0.3, 3.0, seed});
      const auto e = pick_endpoints(d.world, {-h, -h, h, h}, {}, seed);
      if (!e)
        throw WorldError("dynamic world: no start and goal in the forest of seed " +
                         std::to_string(seed));
      d.ends = *e;
      d.base = "forest";
      break;
    }
    case 1: {
      MazeParams p;
      p.seed = seed;
      Maze m = generate_maze(p);
      d.world = std::move(m.world);
      d.ends = m.ends;
      d.base = "maze";
      break;
    }
    default: {
      FieldParams p;
      p.fill = 0.10 + 0.05 * static_cast<double>(seed / 3 % 4);
      p.seed = seed;
      Field f = generate_field(p);
      d.world = std::move(f.world);
      d.ends = f.ends;
      d.base = "field";
    }
  }
  return d;
}

double distance_to_segment(double px, double py, const std::array<double, 2>& a,
                           const std::array<double, 2>& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double l2 = dx * dx + dy * dy;
  const double f = l2 > 0 ? std::clamp(((px - a[0]) * dx + (py - a[1]) * dy) / l2, 0.0, 1.0) : 0;
  return std::hypot(px - a[0] - f * dx, py - a[1] - f * dy);
}

// True when a disc of radius r moves along every leg of the path without meeting a static
// obstacle (checked every 5 cm) or coming within keep_off of the start or the goal.
bool path_clear(const Scene& scene, const MoverPath& path, double r, const Endpoints& e,
                double keep_off) {
  const auto& c = path.corners();
  for (std::size_t i = 0; i + 1 < c.size(); ++i) {
    if (distance_to_segment(e.start_x, e.start_y, c[i], c[i + 1]) < keep_off + r ||
        distance_to_segment(e.goal_x, e.goal_y, c[i], c[i + 1]) < keep_off + r) {
      return false;
    }
    const double len = std::hypot(c[i + 1][0] - c[i][0], c[i + 1][1] - c[i][1]);
    const int n = std::max(1, static_cast<int>(std::ceil(len / 0.05)));
    for (int k = 0; k <= n; ++k) {
      const double f = static_cast<double>(k) / n;
      const double x = c[i][0] + f * (c[i + 1][0] - c[i][0]);
      const double y = c[i][1] + f * (c[i + 1][1] - c[i][1]);
      if (scene.overlaps_rect(x, y, 0, r, r, 0.05, 2.0)) return false;
    }
  }
  return true;
}

}  // namespace

DynamicWorld generate_dynamic(const DynamicParams& params) {
  const std::uint64_t seed = params.seed;
  DynamicWorld d = base_world(seed);
  const Scene scene(d.world);
  const Endpoints& e = d.ends;
  const double ux = e.goal_x - e.start_x, uy = e.goal_y - e.start_y;
  const double way = std::hypot(ux, uy);
  const double nx = -uy / way, ny = ux / way;  // across the way
  const int wanted =
      params.min_movers +
      static_cast<int>(uniform(seed, 2, 0) * (params.max_movers - params.min_movers + 1));
  std::uint64_t draw = 0;
  for (int attempts = 0; static_cast<int>(d.world.movers.size()) < wanted && attempts < 400;
       ++attempts) {
    const auto u = [&] { return uniform(seed, 3, draw++); };
    Mover m;
    m.name = "mover" + std::to_string(d.world.movers.size());
    if (u() < 0.7) {  // a person
      m.radius = 0.2 + 0.1 * u();
      m.height = 1.7;
    } else {  // a cart
      m.sx = 0.8 + 0.4 * u();
      m.sy = 0.5 + 0.2 * u();
      m.height = 1.0;
    }
    m.motion.speed = params.min_speed + (params.max_speed - params.min_speed) * u();
    // Where it crosses the way, and how far it goes to each side.
    const double f = 0.2 + 0.65 * u();
    const double cx = e.start_x + f * ux, cy = e.start_y + f * uy;
    const double reach = 2.0 + 3.0 * u();
    const double tilt = (u() - 0.5) * 0.8;  // up to 23 degrees off square across
    const double ax = std::cos(tilt) * nx - std::sin(tilt) * ny;
    const double ay = std::sin(tilt) * nx + std::cos(tilt) * ny;
    const double r = m.radius > 0 ? m.radius : 0.5 * std::hypot(m.sx, m.sy);
    // Across the way up to reach to each side, short of the first obstacle (walls, cells).
    const auto free_to = [&](double sign) {
      double e = 0;
      while (e < reach && !scene.overlaps_rect(cx + sign * (e + 0.05) * ax,
                                               cy + sign * (e + 0.05) * ay, 0, r, r, 0.05, 2.0)) {
        e += 0.05;
      }
      return e;
    };
    const double lo = free_to(-1), hi = free_to(1);
    if (lo + hi < 1.0) continue;  // no room to cross here
    const double kind = u();
    if (kind < 0.5) {
      m.motion.kind = Motion::Kind::kSegment;
      m.motion.points = {{cx - lo * ax, cy - lo * ay}, {cx + hi * ax, cy + hi * ay}};
    } else if (kind < 0.8) {
      const double w = 0.3 + 0.7 * u();  // half its extent along the way
      const double bx = ux / way * w, by = uy / way * w;
      m.motion.kind = Motion::Kind::kLoop;
      m.motion.points = {{cx - lo * ax - bx, cy - lo * ay - by},
                         {cx + hi * ax - bx, cy + hi * ay - by},
                         {cx + hi * ax + bx, cy + hi * ay + by},
                         {cx - lo * ax + bx, cy - lo * ay + by}};
    } else {
      const double half = 0.5 * std::min(lo, hi) + 0.5;
      m.motion.kind = Motion::Kind::kWalk;
      m.motion.points = {{cx - half, cy - half}, {cx + half, cy + half}};
      m.motion.seed = seed * 1000 + draw;
    }
    if (u() < 0.5) std::reverse(m.motion.points.begin(), m.motion.points.end());  // which way
    if (path_clear(scene, MoverPath(m.motion), r, e, params.keep_off)) {
      d.world.movers.push_back(std::move(m));
    }
  }
  if (static_cast<int>(d.world.movers.size()) < params.min_movers) {
    throw WorldError("dynamic world of seed " + std::to_string(seed) + ": only " +
                     std::to_string(d.world.movers.size()) + " movers found a clear path");
  }
  d.world.name = "dynamic_" + d.base + "_" + std::to_string(seed);
  return d;
}

}  // namespace gpmppi::sim
