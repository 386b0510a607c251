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

 private:
  void add(const std::string& element, const char* field, double v, const char* must) {
    std::ostringstream s;
    s << element << "." << field << " (" << v << ") must be " << must;
    out_.push_back(s.str());
  }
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
  return c.take();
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
  if (world.size() == 0) b = {0, 0, 0, 0};
  return b;
}

}  // namespace gpmppi::sim
