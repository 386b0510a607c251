#include "sim/world_loaders.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <vector>

namespace gpmppi::sim {

namespace {

struct Pose {
  double x = 0, y = 0, z = 0, roll = 0, pitch = 0, yaw = 0;
};

// The pose of child given in parent's frame, in the world frame (upright frames: yaw only).
Pose compose(const Pose& parent, const Pose& child) {
  const double c = std::cos(parent.yaw), s = std::sin(parent.yaw);
  return {parent.x + c * child.x - s * child.y,
          parent.y + s * child.x + c * child.y,
          parent.z + child.z,
          0,
          0,
          parent.yaw + child.yaw};
}

std::vector<double> numbers(const char* text) {
  std::vector<double> out;
  std::istringstream in(text == nullptr ? "" : text);
  double v;
  while (in >> v) out.push_back(v);
  return out;
}

class SdfReader {
 public:
  explicit SdfReader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& element, const std::string& what) const {
    throw WorldError(path_ + ": " + element + ": " + what);
  }

  Pose pose_of(const tinyxml2::XMLElement* parent, const std::string& element) const {
    const tinyxml2::XMLElement* p = parent->FirstChildElement("pose");
    if (p == nullptr) return {};
    const auto v = numbers(p->GetText());
    if (v.size() != 6) fail(element, "pose must have 6 numbers (x y z roll pitch yaw)");
    for (double d : v) {
      if (!std::isfinite(d))
        fail(element, "pose (" + std::string(p->GetText()) + ") must be finite");
    }
    // Only upright primitives: a saved state has tilts of 1e-5 rad from settling, nothing more.
    if (std::abs(v[3]) > 1e-3 || std::abs(v[4]) > 1e-3) {
      fail(element, "pose roll and pitch must be 0 (upright primitives only)");
    }
    return {v[0], v[1], v[2], 0, 0, v[5]};
  }

  World read() {
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(path_.c_str()) != tinyxml2::XML_SUCCESS) {
      throw WorldError(path_ + ": cannot read the SDF file: " + doc.ErrorStr());
    }
    const tinyxml2::XMLElement* sdf = doc.FirstChildElement("sdf");
    const tinyxml2::XMLElement* world = sdf ? sdf->FirstChildElement("world") : nullptr;
    if (world == nullptr) throw WorldError(path_ + ": no <sdf><world> element");
    World out;
    out.name = world->Attribute("name") ? world->Attribute("name") : "";

    // Link poses in the world frame from a saved state, by "model/link".
    std::map<std::string, Pose> state_links;
    for (auto* state = world->FirstChildElement("state"); state;
         state = state->NextSiblingElement("state")) {
      for (auto* m = state->FirstChildElement("model"); m; m = m->NextSiblingElement("model")) {
        const std::string model = m->Attribute("name") ? m->Attribute("name") : "";
        for (auto* l = m->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
          const std::string link = l->Attribute("name") ? l->Attribute("name") : "";
          state_links[model + "/" + link] = pose_of(l, "state model " + model + " link " + link);
        }
      }
    }

    for (auto* m = world->FirstChildElement("model"); m; m = m->NextSiblingElement("model")) {
      const std::string model = m->Attribute("name") ? m->Attribute("name") : "";
      const std::string where = "model " + model;
      const Pose model_pose = pose_of(m, where);
      for (auto* l = m->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
        const std::string link = l->Attribute("name") ? l->Attribute("name") : "";
        const auto saved = state_links.find(model + "/" + link);
        const Pose link_pose = saved != state_links.end()
                                   ? saved->second
                                   : compose(model_pose, pose_of(l, where + " link " + link));
        int index = 0;
        for (auto* c = l->FirstChildElement("collision"); c;
             c = c->NextSiblingElement("collision"), ++index) {
          std::string name = model;
          if (index > 0) name.append("#").append(std::to_string(index));
          add_collision(out, c, compose(link_pose, pose_of(c, where + " collision")), name, where);
        }
      }
    }
    return out;
  }

 private:
  void add_collision(World& out, const tinyxml2::XMLElement* collision, const Pose& pose,
                     const std::string& name, const std::string& where) const {
    const tinyxml2::XMLElement* geometry = collision->FirstChildElement("geometry");
    if (geometry == nullptr) fail(where, "collision without <geometry>");
    const tinyxml2::XMLElement* shape = geometry->FirstChildElement();
    if (shape == nullptr) fail(where, "empty <geometry>");
    const std::string kind = shape->Name();
    auto value = [&](const char* tag, std::size_t n) {
      const tinyxml2::XMLElement* e = shape->FirstChildElement(tag);
      const auto v = numbers(e ? e->GetText() : nullptr);
      if (v.size() != n)
        fail(where, kind + " needs <" + tag + "> with " + std::to_string(n) + " numbers");
      return v;
    };
    if (kind == "plane") return;  // the ground plane is always there
    if (kind == "box") {
      const auto size = value("size", 3);
      out.boxes.push_back({name, pose.x, pose.y, pose.z, pose.yaw, size[0], size[1], size[2]});
    } else if (kind == "cylinder") {
      out.cylinders.push_back(
          {name, pose.x, pose.y, pose.z, value("radius", 1)[0], value("length", 1)[0]});
    } else if (kind == "sphere") {
      out.spheres.push_back({name, pose.x, pose.y, pose.z, value("radius", 1)[0]});
    } else {
      fail(where, "geometry <" + kind + "> must be box, cylinder, sphere or plane");
    }
  }

  std::string path_;
};

}  // namespace

World load_sdf(const std::string& path) {
  World w = SdfReader(path).read();
  const auto problems = validate(w);
  if (!problems.empty()) throw WorldError(path + ": " + problems.front());
  return w;
}

World load_tree_table(const std::string& path, double trunk_height) {
  std::ifstream in(path);
  if (!in) throw WorldError(path + ": cannot open the tree table");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::istringstream h(line);
    std::string col;
    while (std::getline(h, col, ',')) header.push_back(col);
  }
  auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    throw WorldError(path + ": line 1: no column " + name);
  };
  const std::size_t c_name = column("name"), c_x = column("trunk_cx_at_0.5m"),
                    c_y = column("trunk_cy_at_0.5m"), c_r = column("trunk_radius_at_0.5m");
  World w;
  w.name = "trees";
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::istringstream row(line);
    std::string cell;
    while (std::getline(row, cell, ',')) cells.push_back(cell);
    const std::size_t need = std::max({c_name, c_x, c_y, c_r}) + 1;
    if (cells.size() < need) {
      throw WorldError(path + ": line " + std::to_string(number) + ": too few columns");
    }
    Cylinder k;
    k.name = cells[c_name];
    try {
      k.x = std::stod(cells[c_x]);
      k.y = std::stod(cells[c_y]);
      k.radius = std::stod(cells[c_r]);
    } catch (const std::exception&) {
      throw WorldError(path + ": line " + std::to_string(number) + " (" + k.name +
                       "): trunk centre and radius must be numbers");
    }
    k.length = trunk_height;
    k.z = trunk_height / 2;
    w.cylinders.push_back(k);
  }
  const auto problems = validate(w);
  if (!problems.empty()) throw WorldError(path + ": " + problems.front());
  return w;
}

}  // namespace gpmppi::sim
