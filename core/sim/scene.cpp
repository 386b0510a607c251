#include "sim/scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gpmppi::sim {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

Scene::Scene(World world, double cell_size)
    : world_(std::move(world)), movers_(world_.movers), cell_(cell_size) {
  if (!(cell_ > 0)) throw WorldError("scene: cell size must be > 0");
  const Bounds b = bounds(world_);
  x0_ = std::floor(b.min_x) - cell_;
  y0_ = std::floor(b.min_y) - cell_;
  nx_ = static_cast<int>(std::ceil((b.max_x + cell_ - x0_) / cell_)) + 1;
  ny_ = static_cast<int>(std::ceil((b.max_y + cell_ - y0_) / cell_)) + 1;
  cells_.assign(static_cast<std::size_t>(nx_) * ny_, {});
  auto add = [&](std::uint32_t id, double x0, double y0, double x1, double y1) {
    const int cx0 = std::max(0, static_cast<int>(std::floor((x0 - x0_) / cell_)));
    const int cy0 = std::max(0, static_cast<int>(std::floor((y0 - y0_) / cell_)));
    const int cx1 = std::min(nx_ - 1, static_cast<int>(std::floor((x1 - x0_) / cell_)));
    const int cy1 = std::min(ny_ - 1, static_cast<int>(std::floor((y1 - y0_) / cell_)));
    for (int cy = cy0; cy <= cy1; ++cy) {
      for (int cx = cx0; cx <= cx1; ++cx)
        cells_[static_cast<std::size_t>(cy) * nx_ + cx].push_back(id);
    }
  };
  std::uint32_t id = 0;
  for (const Box& o : world_.boxes) {
    const double ex = 0.5 * (std::abs(std::cos(o.yaw)) * o.sx + std::abs(std::sin(o.yaw)) * o.sy);
    const double ey = 0.5 * (std::abs(std::sin(o.yaw)) * o.sx + std::abs(std::cos(o.yaw)) * o.sy);
    add(id++, o.x - ex, o.y - ey, o.x + ex, o.y + ey);
  }
  for (const Cylinder& o : world_.cylinders) {
    add(id++, o.x - o.radius, o.y - o.radius, o.x + o.radius, o.y + o.radius);
  }
  for (const Sphere& o : world_.spheres) {
    add(id++, o.x - o.radius, o.y - o.radius, o.x + o.radius, o.y + o.radius);
  }
  place_movers(0);
}

void Scene::place_movers(double t) {
  movers_.place(t);
  moving_boxes_.clear();
  moving_cylinders_.clear();
  moving_index_.clear();
  const auto& all = movers_.movers();
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Mover& m = all[i];
    const MoverPose& p = movers_.poses()[i];
    if (m.radius <= 0) {
      moving_boxes_.push_back({m.name, p.x, p.y, m.height / 2, p.yaw, m.sx, m.sy, m.height});
      moving_index_.push_back(static_cast<int>(i));
    }
  }
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Mover& m = all[i];
    const MoverPose& p = movers_.poses()[i];
    if (m.radius > 0) {
      moving_cylinders_.push_back({m.name, p.x, p.y, m.height / 2, m.radius, m.height});
      moving_index_.push_back(static_cast<int>(i));
    }
  }
}

Scene::Kind Scene::kind_of(std::uint32_t id, std::uint32_t& index) const {
  const auto nb = static_cast<std::uint32_t>(world_.boxes.size());
  const auto nc = static_cast<std::uint32_t>(world_.cylinders.size());
  if (id < nb) {
    index = id;
    return Kind::kBox;
  }
  if (id < nb + nc) {
    index = id - nb;
    return Kind::kCylinder;
  }
  index = id - nb - nc;
  return Kind::kSphere;
}

bool Scene::cell_of(double x, double y, int& cx, int& cy) const {
  cx = static_cast<int>(std::floor((x - x0_) / cell_));
  cy = static_cast<int>(std::floor((y - y0_) / cell_));
  return cx >= 0 && cy >= 0 && cx < nx_ && cy < ny_;
}

double Scene::cast(const Ray& ray, double max_range) const {
  double best = kInf;
  if (auto g = intersect_ground(ray)) best = *g;
  for (const Box& o : world_.boxes) {
    if (auto t = intersect(ray, o)) best = std::min(best, *t);
  }
  for (const Cylinder& o : world_.cylinders) {
    if (auto t = intersect(ray, o)) best = std::min(best, *t);
  }
  for (const Sphere& o : world_.spheres) {
    if (auto t = intersect(ray, o)) best = std::min(best, *t);
  }
  for (const Box& o : moving_boxes_) {
    if (auto t = intersect(ray, o)) best = std::min(best, *t);
  }
  for (const Cylinder& o : moving_cylinders_) {
    if (auto t = intersect(ray, o)) best = std::min(best, *t);
  }
  return best <= max_range ? best : kInf;
}

// A column's beams in the plane of its azimuth: beam b rises slopes[b] per metre of horizontal
// distance, and s[b] is its nearest hit so far [m], up to max_s[b].
struct Scene::Column {
  const Vec3& origin;
  double dx, dy;
  const double* slopes;
  const double* max_s;
  int beams;
  double* s;

  // The farthest horizontal distance a beam still needs.
  double reach() const {
    double r = 0;
    for (int b = 0; b < beams; ++b) r = std::max(r, std::isinf(s[b]) ? max_s[b] : s[b]);
    return r;
  }
};

// Where the column enters the grid within reach (the origin may lie outside it); none: never.
std::optional<double> Scene::enter_grid(const Vec3& origin, double dx, double dy,
                                        double reach) const {
  double lo = 0, hi = reach;
  const double gx1 = x0_ + nx_ * cell_, gy1 = y0_ + ny_ * cell_;
  auto clip = [&](double o, double d, double mn, double mx) {
    if (d == 0) return o >= mn && o <= mx;
    double a = (mn - o) / d, c = (mx - o) / d;
    if (a > c) std::swap(a, c);
    lo = std::max(lo, a);
    hi = std::min(hi, c);
    return lo <= hi;
  };
  if (!clip(origin.x, dx, x0_, gx1) || !clip(origin.y, dy, y0_, gy1)) return std::nullopt;
  return lo;
}

// Shortens the column's beams to their hits on object id.
void Scene::hit_object(std::uint32_t id, const Column& c) const {
  std::uint32_t i = 0;
  const Kind kind = kind_of(id, i);
  if (kind == Kind::kSphere) {
    const Sphere& o = world_.spheres[i];
    for (int b = 0; b < c.beams; ++b) {
      const double cos_b = 1.0 / std::sqrt(1 + c.slopes[b] * c.slopes[b]);
      const Ray ray{c.origin, {cos_b * c.dx, cos_b * c.dy, cos_b * c.slopes[b]}};
      if (auto t = intersect(ray, o); t && *t * cos_b < c.s[b] && *t * cos_b <= c.max_s[b]) {
        c.s[b] = *t * cos_b;
      }
    }
    return;
  }
  std::optional<Span> span;
  double zmin, zmax;
  if (kind == Kind::kBox) {
    const Box& o = world_.boxes[i];
    span = span_xy(c.origin.x, c.origin.y, c.dx, c.dy, o);
    zmin = o.z - o.sz / 2;
    zmax = o.z + o.sz / 2;
  } else {
    const Cylinder& o = world_.cylinders[i];
    span = span_xy(c.origin.x, c.origin.y, c.dx, c.dy, o);
    zmin = o.z - o.length / 2;
    zmax = o.z + o.length / 2;
  }
  hit_extrusion(span, zmin, zmax, c);
}

// Shortens the column's beams to their hits on a vertical extrusion that the column's plane
// crosses over span (none: it misses), between heights zmin and zmax.
void Scene::hit_extrusion(const std::optional<Span>& span, double zmin, double zmax,
                          const Column& c) {
  if (!span) return;
  for (int b = 0; b < c.beams; ++b) {
    if (span->enter >= c.s[b]) continue;
    if (auto hit = first_inside(*span, c.origin.z, c.slopes[b], zmin, zmax);
        hit && *hit < c.s[b] && *hit <= c.max_s[b]) {
      c.s[b] = *hit;
    }
  }
}

void Scene::cast_column(const Vec3& origin, double azimuth, const double* slopes,
                        const double* max_s, int beams, double* s, Scratch& scratch) const {
  const double dx = std::cos(azimuth), dy = std::sin(azimuth);
  const Column column{origin, dx, dy, slopes, max_s, beams, s};
  for (int b = 0; b < beams; ++b) {
    s[b] = slopes[b] < 0 && origin.z >= 0 ? -origin.z / slopes[b] : kInf;  // the ground
    if (s[b] > max_s[b]) s[b] = kInf;
  }
  for (const Box& o : moving_boxes_) {
    hit_extrusion(span_xy(origin.x, origin.y, dx, dy, o), 0, o.sz, column);
  }
  for (const Cylinder& o : moving_cylinders_) {
    hit_extrusion(span_xy(origin.x, origin.y, dx, dy, o), 0, o.length, column);
  }
  double reach = column.reach();
  if (scratch.visited.size() != world_.size()) scratch.visited.assign(world_.size(), 0);
  if (++scratch.stamp == 0) {
    std::fill(scratch.visited.begin(), scratch.visited.end(), 0);
    scratch.stamp = 1;
  }

  const std::optional<double> s_enter = enter_grid(origin, dx, dy, reach);
  if (!s_enter) return;
  const double px = origin.x + *s_enter * dx, py = origin.y + *s_enter * dy;
  int cx = std::clamp(static_cast<int>(std::floor((px - x0_) / cell_)), 0, nx_ - 1);
  int cy = std::clamp(static_cast<int>(std::floor((py - y0_) / cell_)), 0, ny_ - 1);
  const int step_x = dx > 0 ? 1 : -1, step_y = dy > 0 ? 1 : -1;
  const double delta_x = dx != 0 ? cell_ / std::abs(dx) : kInf;
  const double delta_y = dy != 0 ? cell_ / std::abs(dy) : kInf;
  double next_x = dx != 0 ? ((x0_ + (cx + (dx > 0)) * cell_) - origin.x) / dx : kInf;
  double next_y = dy != 0 ? ((y0_ + (cy + (dy > 0)) * cell_) - origin.y) / dy : kInf;
  double cell_start = *s_enter;

  while (cell_start <= reach) {
    for (std::uint32_t id : cell(cx, cy)) {
      if (scratch.visited[id] == scratch.stamp) continue;
      scratch.visited[id] = scratch.stamp;
      hit_object(id, column);
    }
    // Done when every beam has a hit nearer than where the next cell starts.
    const double cell_end = std::min(next_x, next_y);
    reach = column.reach();
    if (cell_end > reach) break;
    if (next_x < next_y) {
      cx += step_x;
      cell_start = next_x;
      next_x += delta_x;
    } else {
      cy += step_y;
      cell_start = next_y;
      next_y += delta_y;
    }
    if (cx < 0 || cy < 0 || cx >= nx_ || cy >= ny_) break;
  }
}

bool Scene::occupied(double x, double y, double z0, double z1) const {
  return overlaps_rect(x, y, 0, 0, 0, z0, z1);  // a point is a rectangle of no size
}

namespace {

// Separating axes: two rectangles (centre, yaw, half sizes) overlap unless one of their four
// edge normals separates them.
bool rects_overlap(double x1, double y1, double yaw1, double ax1, double ay1, double x2, double y2,
                   double yaw2, double ax2, double ay2) {
  const double c1 = std::cos(yaw1), s1 = std::sin(yaw1), c2 = std::cos(yaw2), s2 = std::sin(yaw2);
  const double axes[4][2] = {{c1, s1}, {-s1, c1}, {c2, s2}, {-s2, c2}};
  const double dx = x2 - x1, dy = y2 - y1;
  for (const auto& n : axes) {
    const double r1 =
        ax1 * std::abs(c1 * n[0] + s1 * n[1]) + ay1 * std::abs(-s1 * n[0] + c1 * n[1]);
    const double r2 =
        ax2 * std::abs(c2 * n[0] + s2 * n[1]) + ay2 * std::abs(-s2 * n[0] + c2 * n[1]);
    if (std::abs(dx * n[0] + dy * n[1]) > r1 + r2) return false;
  }
  return true;
}

}  // namespace

bool Scene::overlaps_rect(double x, double y, double yaw, double half_x, double half_y, double z0,
                          double z1) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double ex = std::abs(c) * half_x + std::abs(s) * half_y;
  const double ey = std::abs(s) * half_x + std::abs(c) * half_y;
  // A circle's centre in the rectangle's frame, and whether the circle meets the rectangle.
  auto meets_circle = [&](double cx, double cy, double r) {
    const double px = c * (cx - x) + s * (cy - y), py = -s * (cx - x) + c * (cy - y);
    return distance_to_rect(px, py, half_x, half_y) <= r;
  };
  int gx0, gy0, gx1, gy1;
  cell_of(x - ex, y - ey, gx0, gy0);
  cell_of(x + ex, y + ey, gx1, gy1);
  gx0 = std::max(gx0, 0);
  gy0 = std::max(gy0, 0);
  gx1 = std::min(gx1, nx_ - 1);
  gy1 = std::min(gy1, ny_ - 1);
  for (int cy = gy0; cy <= gy1; ++cy) {
    for (int cx = gx0; cx <= gx1; ++cx) {
      for (std::uint32_t id : cell(cx, cy)) {
        std::uint32_t i = 0;
        switch (kind_of(id, i)) {
          case Kind::kBox: {
            const Box& o = world_.boxes[i];
            if (o.z + o.sz / 2 < z0 || o.z - o.sz / 2 > z1) break;
            if (rects_overlap(x, y, yaw, half_x, half_y, o.x, o.y, o.yaw, o.sx / 2, o.sy / 2)) {
              return true;
            }
            break;
          }
          case Kind::kCylinder: {
            const Cylinder& o = world_.cylinders[i];
            if (o.z + o.length / 2 < z0 || o.z - o.length / 2 > z1) break;
            if (meets_circle(o.x, o.y, o.radius)) return true;
            break;
          }
          case Kind::kSphere: {
            const Sphere& o = world_.spheres[i];
            const double z = std::clamp(o.z, z0, z1);
            const double r2 = o.radius * o.radius - (z - o.z) * (z - o.z);
            if (r2 >= 0 && meets_circle(o.x, o.y, std::sqrt(r2))) return true;
            break;
          }
        }
      }
    }
  }
  return false;
}

int Scene::mover_meeting(double x, double y, double yaw, double half_x, double half_y) const {
  std::size_t k = 0;
  for (const Box& o : moving_boxes_) {
    if (rects_overlap(x, y, yaw, half_x, half_y, o.x, o.y, o.yaw, o.sx / 2, o.sy / 2)) {
      return moving_index_[k];
    }
    ++k;
  }
  const double c = std::cos(yaw), s = std::sin(yaw);
  for (const Cylinder& o : moving_cylinders_) {
    const double px = c * (o.x - x) + s * (o.y - y), py = -s * (o.x - x) + c * (o.y - y);
    if (distance_to_rect(px, py, half_x, half_y) <= o.radius) {
      return moving_index_[k];
    }
    ++k;
  }
  return -1;
}

}  // namespace gpmppi::sim
