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
      if (key != "boxes" && key != "cylinders" && key != "spheres") {
        fail(entry.first, "unknown shape (" + key + "): must be boxes, cylinders or spheres");
      }
      if (!list.IsSequence()) fail(list, key + " must be a list");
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
}

}  // namespace gpmppi::sim
