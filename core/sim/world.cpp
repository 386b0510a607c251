#include "sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace gpmppi::sim {

namespace {

class Checker {
 public:
  void finite(const std::string& element, const char* field, double v) {
    if (!std::isfinite(v)) add(element, field, v, "finite");
  }
  void positive(const std::string& element, const char* field, double v) {
    if (!(std::isfinite(v) && v > 0)) add(element, field, v, "> 0");
  }
  /// Every shape has a centre.
  void centre(const std::string& element, double x, double y, double z) {
    finite(element, "x", x);
    finite(element, "y", y);
    finite(element, "z", z);
  }
  std::vector<std::string> take() { return std::move(out_); }
  void add(const std::string& element, const char* field, double v, const char* must) {
    std::ostringstream s;
    s << element << "." << field << " (" << v << ") must be " << must;
    out_.push_back(s.str());
  }

 private:
  std::vector<std::string> out_;
};

}  // namespace

std::vector<std::string> validate(const World& world) {
  Checker c;
  for (const Box& b : world.boxes) {
    const std::string e = "box " + b.name;
    c.centre(e, b.x, b.y, b.z);
    c.finite(e, "yaw", b.yaw);
    c.positive(e, "size_x", b.sx);
    c.positive(e, "size_y", b.sy);
    c.positive(e, "size_z", b.sz);
  }
  for (const Cylinder& k : world.cylinders) {
    const std::string e = "cylinder " + k.name;
    c.centre(e, k.x, k.y, k.z);
    c.positive(e, "radius", k.radius);
    c.positive(e, "length", k.length);
  }
  for (const Sphere& s : world.spheres) {
    const std::string e = "sphere " + s.name;
    c.centre(e, s.x, s.y, s.z);
    c.positive(e, "radius", s.radius);
  }
  for (const Mover& m : world.movers) {
    const std::string e = "mover " + m.name;
    if (m.radius > 0) {
      c.positive(e, "radius", m.radius);
    } else {
      c.positive(e, "size_x", m.sx);
      c.positive(e, "size_y", m.sy);
    }
    c.positive(e, "height", m.height);
    c.positive(e, "speed", m.motion.speed);
    for (const auto& p : m.motion.points) {
      c.finite(e, "point x", p[0]);
      c.finite(e, "point y", p[1]);
    }
    const std::size_t n = m.motion.points.size();
    const bool two = m.motion.kind != Motion::Kind::kLoop;
    if (two ? n != 2 : n < 2) {
      c.add(e, "points", static_cast<double>(n), two ? "2" : ">= 2");
    }
  }
  return c.take();
}

double distance_to_rect(double px, double py, double hx, double hy) {
  const double dx = std::max(std::abs(px) - hx, 0.0), dy = std::max(std::abs(py) - hy, 0.0);
  return std::hypot(dx, dy);
}

Bounds bounds(const World& world) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Bounds b{kInf, kInf, -kInf, -kInf};
  auto grow = [&](double x0, double y0, double x1, double y1) {
    b.min_x = std::min(b.min_x, x0);
    b.min_y = std::min(b.min_y, y0);
    b.max_x = std::max(b.max_x, x1);
    b.max_y = std::max(b.max_y, y1);
  };
  for (const Box& o : world.boxes) {
    const double ex = 0.5 * (std::abs(std::cos(o.yaw)) * o.sx + std::abs(std::sin(o.yaw)) * o.sy);
    const double ey = 0.5 * (std::abs(std::sin(o.yaw)) * o.sx + std::abs(std::cos(o.yaw)) * o.sy);
    grow(o.x - ex, o.y - ey, o.x + ex, o.y + ey);
  }
  for (const Cylinder& o : world.cylinders) {
    grow(o.x - o.radius, o.y - o.radius, o.x + o.radius, o.y + o.radius);
  }
  for (const Sphere& o : world.spheres) {
    grow(o.x - o.radius, o.y - o.radius, o.x + o.radius, o.y + o.radius);
  }
  for (const Mover& m : world.movers) {
    const double r = m.radius > 0 ? m.radius : 0.5 * std::hypot(m.sx, m.sy);
    for (const auto& p : m.motion.points) grow(p[0] - r, p[1] - r, p[0] + r, p[1] + r);
  }
  if (world.size() == 0 && world.movers.empty()) b = {0, 0, 0, 0};
  return b;
}

}  // namespace gpmppi::sim
