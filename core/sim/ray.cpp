#include "sim/ray.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gpmppi::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Slab test on one axis; narrows [lo, hi]. False when the ray misses the slab.
bool slab(double o, double d, double min, double max, double& lo, double& hi) {
  if (d == 0) return o >= min && o <= max;
  double a = (min - o) / d;
  double b = (max - o) / d;
  if (a > b) std::swap(a, b);
  lo = std::max(lo, a);
  hi = std::min(hi, b);
  return lo <= hi;
}

// The first t >= 0 of an interval [lo, hi] on the ray.
std::optional<double> first_of(double lo, double hi) {
  if (hi < 0 || lo > hi) return std::nullopt;
  return lo >= 0 ? lo : hi;
}

}  // namespace

std::optional<double> intersect(const Ray& ray, const Box& box) {
  // Into the box frame: translate, then turn by -yaw.
  const double c = std::cos(box.yaw), s = std::sin(box.yaw);
  const double px = ray.origin.x - box.x, py = ray.origin.y - box.y;
  const double ox = c * px + s * py, oy = -s * px + c * py, oz = ray.origin.z - box.z;
  const double dx = c * ray.direction.x + s * ray.direction.y;
  const double dy = -s * ray.direction.x + c * ray.direction.y;
  double lo = -kInf, hi = kInf;
  if (!slab(ox, dx, -box.sx / 2, box.sx / 2, lo, hi)) return std::nullopt;
  if (!slab(oy, dy, -box.sy / 2, box.sy / 2, lo, hi)) return std::nullopt;
  if (!slab(oz, ray.direction.z, -box.sz / 2, box.sz / 2, lo, hi)) return std::nullopt;
  return first_of(lo, hi);
}

std::optional<double> intersect(const Ray& ray, const Cylinder& k) {
  double lo = -kInf, hi = kInf;
  if (!slab(ray.origin.z, ray.direction.z, k.z - k.length / 2, k.z + k.length / 2, lo, hi)) {
    return std::nullopt;
  }
  const double px = ray.origin.x - k.x, py = ray.origin.y - k.y;
  const double a = ray.direction.x * ray.direction.x + ray.direction.y * ray.direction.y;
  const double b = px * ray.direction.x + py * ray.direction.y;
  const double c = px * px + py * py - k.radius * k.radius;
  if (a == 0) {
    if (c > 0) return std::nullopt;  // vertical ray outside the circle
  } else {
    const double disc = b * b - a * c;
    if (disc < 0) return std::nullopt;
    const double root = std::sqrt(disc);
    lo = std::max(lo, (-b - root) / a);
    hi = std::min(hi, (-b + root) / a);
    if (lo > hi) return std::nullopt;
  }
  return first_of(lo, hi);
}

std::optional<double> intersect(const Ray& ray, const Sphere& sphere) {
  const double px = ray.origin.x - sphere.x, py = ray.origin.y - sphere.y,
               pz = ray.origin.z - sphere.z;
  const double b = px * ray.direction.x + py * ray.direction.y + pz * ray.direction.z;
  const double c = px * px + py * py + pz * pz - sphere.radius * sphere.radius;
  const double disc = b * b - c;
  if (disc < 0) return std::nullopt;
  const double root = std::sqrt(disc);
  return first_of(-b - root, -b + root);
}

std::optional<double> intersect_ground(const Ray& ray) {
  if (ray.direction.z >= 0 || ray.origin.z < 0) return std::nullopt;
  return -ray.origin.z / ray.direction.z;
}

std::optional<Span> span_xy(double ox, double oy, double dx, double dy, const Box& box) {
  const double c = std::cos(box.yaw), s = std::sin(box.yaw);
  const double px = ox - box.x, py = oy - box.y;
  const double bx = c * px + s * py, by = -s * px + c * py;
  const double ex = c * dx + s * dy, ey = -s * dx + c * dy;
  double lo = -kInf, hi = kInf;
  if (!slab(bx, ex, -box.sx / 2, box.sx / 2, lo, hi)) return std::nullopt;
  if (!slab(by, ey, -box.sy / 2, box.sy / 2, lo, hi)) return std::nullopt;
  if (hi < 0) return std::nullopt;
  return Span{std::max(lo, 0.0), hi};
}

std::optional<Span> span_xy(double ox, double oy, double dx, double dy, const Cylinder& k) {
  const double px = ox - k.x, py = oy - k.y;
  const double b = px * dx + py * dy;
  const double c = px * px + py * py - k.radius * k.radius;
  const double disc = b * b - c;
  if (disc < 0) return std::nullopt;
  const double root = std::sqrt(disc);
  const double hi = -b + root;
  if (hi < 0) return std::nullopt;
  return Span{std::max(-b - root, 0.0), hi};
}

std::optional<double> first_inside(const Span& span, double z0, double slope, double zmin,
                                   double zmax) {
  const double z_enter = z0 + span.enter * slope;
  if (z_enter >= zmin && z_enter <= zmax) return span.enter;
  double s;
  if (z_enter > zmax && slope < 0) {
    s = (zmax - z0) / slope;  // through the top
  } else if (z_enter < zmin && slope > 0) {
    s = (zmin - z0) / slope;  // through the bottom
  } else {
    return std::nullopt;
  }
  return s <= span.leave ? std::optional<double>(s) : std::nullopt;
}

}  // namespace gpmppi::sim
