#include "sim/world_file.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <set>
#include <type_traits>

#include "sim/world_loaders.hpp"

namespace gpmppi::sim {

namespace {

class YamlWorldReader {
 public:
  explicit YamlWorldReader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& what) const {
    throw WorldError(path_ + ":" + std::to_string(node.Mark().line + 1) + ": " + what);
  }

  double number(const YAML::Node& map, const char* key, const std::string& element,
                bool required = true, double fallback = 0) const {
    const YAML::Node& v = map[key];
    if (!v) {
      if (required) fail(map, element + "." + key + " is missing");
      return fallback;
    }
    return scalar(v, element + "." + key);
  }

  void only(const YAML::Node& map, const std::string& element, std::set<std::string> keys) const {
    for (const auto& e : map) {
      if (!keys.count(e.first.Scalar())) {
        fail(e.first, element + "." + e.first.Scalar() + " is not a field of this shape");
      }
    }
  }

  World read() {
    if (!std::filesystem::exists(path_)) throw WorldError(path_ + ": no such world file");
    YAML::Node root;
    try {
      root = YAML::LoadFile(path_);
    } catch (const YAML::Exception& e) {
      throw WorldError(path_ + ":" + std::to_string(e.mark.line + 1) +
                       ": not valid YAML: " + e.msg);
    }
    if (!root.IsMap()) throw WorldError(path_ + ": a world file is a map of name and shape lists");
    World w;
    for (const auto& entry : root) {
      const std::string key = entry.first.Scalar();
      const YAML::Node& list = entry.second;
      if (key == "name") {
        w.name = list.Scalar();
        continue;
      }
      if (key != "boxes" && key != "cylinders" && key != "spheres" && key != "movers") {
        fail(entry.first,
             "unknown shape (" + key + "): must be boxes, cylinders, spheres or movers");
      }
      if (!list.IsSequence()) fail(list, key + " must be a list");
      if (key == "movers") {
        for (std::size_t i = 0; i < list.size(); ++i) w.movers.push_back(mover(list[i], i));
        continue;
      }
      for (std::size_t i = 0; i < list.size(); ++i) {
        const YAML::Node& o = list[i];
        const std::string name =
            o["name"] ? o["name"].Scalar() : key + "[" + std::to_string(i) + "]";
        const std::string element = key + "[" + std::to_string(i) + "] (" + name + ")";
        if (!o.IsMap()) fail(o, element + " must be a map");
        if (key == "boxes") {
          only(o, element, {"name", "x", "y", "z", "yaw", "size"});
          const YAML::Node& size = o["size"];
          if (!size || !size.IsSequence() || size.size() != 3) {
            fail(o, element + ".size must be [x, y, z]");
          }
          const double sx = scalar(size[0], element + ".size[0]"),
                       sy = scalar(size[1], element + ".size[1]"),
                       sz = scalar(size[2], element + ".size[2]");
          Box b{name,
                number(o, "x", element),
                number(o, "y", element),
                number(o, "z", element, false, sz / 2),
                number(o, "yaw", element, false),
                sx,
                sy,
                sz};
          checked(o, b, w.boxes);
        } else if (key == "cylinders") {
          only(o, element, {"name", "x", "y", "z", "radius", "length"});
          const double length = number(o, "length", element);
          Cylinder c{name,
                     number(o, "x", element),
                     number(o, "y", element),
                     number(o, "z", element, false, length / 2),
                     number(o, "radius", element),
                     length};
          checked(o, c, w.cylinders);
        } else {
          only(o, element, {"name", "x", "y", "z", "radius"});
          const double radius = number(o, "radius", element);
          Sphere s{name, number(o, "x", element), number(o, "y", element),
                   number(o, "z", element, false, radius), radius};
          checked(o, s, w.spheres);
        }
      }
    }
    return w;
  }

 private:
  // A mover: {name, radius | size: [x, y], height, motion: segment | loop | walk, points, speed,
  // seed}.
  Mover mover(const YAML::Node& o, std::size_t i) const {
    const std::string name = o["name"] ? o["name"].Scalar() : "movers[" + std::to_string(i) + "]";
    const std::string element = "movers[" + std::to_string(i) + "] (" + name + ")";
    if (!o.IsMap()) fail(o, element + " must be a map");
    only(o, element, {"name", "radius", "size", "height", "motion", "points", "speed", "seed"});
    Mover m;
    m.name = name;
    if (o["size"]) {
      const YAML::Node& size = o["size"];
      if (!size.IsSequence() || size.size() != 2 || o["radius"]) {
        fail(o, element + ": a box mover has size: [x, y] and no radius");
      }
      m.sx = scalar(size[0], element + ".size[0]");
      m.sy = scalar(size[1], element + ".size[1]");
    } else {
      m.radius = number(o, "radius", element);
    }
    m.height = number(o, "height", element, false, m.height);
    const std::string kind = o["motion"] ? o["motion"].Scalar() : "";
    if (kind == "segment") {
      m.motion.kind = Motion::Kind::kSegment;
    } else if (kind == "loop") {
      m.motion.kind = Motion::Kind::kLoop;
    } else if (kind == "walk") {
      m.motion.kind = Motion::Kind::kWalk;
    } else {
      fail(o, element + ".motion (" + kind + ") must be segment, loop or walk");
    }
    const YAML::Node& points = o["points"];
    if (!points || !points.IsSequence()) fail(o, element + ".points must be a list of [x, y]");
    for (std::size_t k = 0; k < points.size(); ++k) {
      const std::string at = element + ".points[" + std::to_string(k) + "]";
      if (!points[k].IsSequence() || points[k].size() != 2) fail(points[k], at + " must be [x, y]");
      m.motion.points.push_back({scalar(points[k][0], at), scalar(points[k][1], at)});
    }
    m.motion.speed = number(o, "speed", element);
    m.motion.seed = static_cast<std::uint64_t>(number(o, "seed", element, false, 1));
    World one;
    one.movers.push_back(m);
    if (const auto problems = validate(one); !problems.empty()) fail(o, problems.front());
    return m;
  }

  double scalar(const YAML::Node& v, const std::string& what) const {
    double d = 0;
    if (!v.IsScalar() || !YAML::convert<double>::decode(v, d)) {
      fail(v, what + " (" + (v.IsScalar() ? v.Scalar() : "…") + ") must be a number");
    }
    return d;
  }

  // Appends shape to list once validate() finds nothing wrong with it (a negative size, a NaN).
  template <class Shape>
  void checked(const YAML::Node& node, const Shape& shape, std::vector<Shape>& list) const {
    World one;
    if constexpr (std::is_same_v<Shape, Box>) one.boxes.push_back(shape);
    if constexpr (std::is_same_v<Shape, Cylinder>) one.cylinders.push_back(shape);
    if constexpr (std::is_same_v<Shape, Sphere>) one.spheres.push_back(shape);
    const auto problems = validate(one);
    if (!problems.empty()) fail(node, problems.front());
    list.push_back(shape);
  }

  std::string path_;
};

std::string extension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

}  // namespace

World load_world_yaml(const std::string& path) { return YamlWorldReader(path).read(); }

World load_world(const std::string& path) {
  if (!std::filesystem::exists(path)) throw WorldError(path + ": no such world file");
  const std::string e = extension(path);
  if (e == ".yaml" || e == ".yml") return load_world_yaml(path);
  if (e == ".world" || e == ".sdf") return load_sdf(path);
  if (e == ".csv") return load_tree_table(path);
  throw WorldError(path + ": unknown world format (use .yaml, .world, .sdf or .csv)");
}

void save_world_yaml(const World& w, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw WorldError(path + ": cannot write");
  out << std::setprecision(9);
  out << "# gpmppi world: primitives on the ground plane z = 0; poses [m, rad], sizes [m]\n";
  out << "name: " << (w.name.empty() ? "world" : w.name) << "\n";
  if (!w.boxes.empty()) {
    out << "boxes:\n";
    for (const Box& b : w.boxes) {
      out << "  - {name: " << b.name << ", x: " << b.x << ", y: " << b.y << ", z: " << b.z
          << ", yaw: " << b.yaw << ", size: [" << b.sx << ", " << b.sy << ", " << b.sz << "]}\n";
    }
  }
  if (!w.cylinders.empty()) {
    out << "cylinders:\n";
    for (const Cylinder& c : w.cylinders) {
      out << "  - {name: " << c.name << ", x: " << c.x << ", y: " << c.y << ", z: " << c.z
          << ", radius: " << c.radius << ", length: " << c.length << "}\n";
    }
  }
  if (!w.spheres.empty()) {
    out << "spheres:\n";
    for (const Sphere& s : w.spheres) {
      out << "  - {name: " << s.name << ", x: " << s.x << ", y: " << s.y << ", z: " << s.z
          << ", radius: " << s.radius << "}\n";
    }
  }
  if (!w.movers.empty()) {
    out << "movers:\n";
    static const char* kinds[] = {"segment", "loop", "walk"};
    for (const Mover& m : w.movers) {
      out << "  - {name: " << m.name << ", ";
      if (m.radius > 0) {
        out << "radius: " << m.radius;
      } else {
        out << "size: [" << m.sx << ", " << m.sy << "]";
      }
      out << ", height: " << m.height << ", motion: " << kinds[static_cast<int>(m.motion.kind)]
          << ", points: [";
      for (std::size_t k = 0; k < m.motion.points.size(); ++k) {
        out << (k ? ", " : "") << "[" << m.motion.points[k][0] << ", " << m.motion.points[k][1]
            << "]";
      }
      out << "], speed: " << m.motion.speed;
      if (m.motion.kind == Motion::Kind::kWalk) out << ", seed: " << m.motion.seed;
      out << "}\n";
    }
  }
}

}  // namespace gpmppi::sim
