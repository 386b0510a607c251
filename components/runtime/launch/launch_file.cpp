#include "runtime/launch/launch_file.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace gpmppi::runtime {

namespace {

std::string join(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += (out.empty() ? "" : "\n") + l;
  return out;
}

std::string shown(const YAML::Node& node) {
  if (!node) return "";
  if (node.IsScalar()) return node.Scalar();
  std::string s = YAML::Dump(node);
  for (char& c : s) {
    if (c == '\n') c = ' ';
  }
  return s.size() > 40 ? s.substr(0, 40) + "…" : s;
}

class Parser {
 public:
  Parser(std::string path, const Registry& registry)
      : path_(std::move(path)), registry_(registry) {}

  void error(int line, const std::string& message) {
    errors_.push_back(path_ + ":" + std::to_string(line) + ": " + message);
  }
  void error(const YAML::Node& node, const std::string& key, const std::string& must) {
    error(node.Mark().line + 1, key + " (" + shown(node) + ") must be " + must);
  }

  // Refuses keys of map that are not in allowed.
  void only_keys(const YAML::Node& map, const std::string& where,
                 const std::set<std::string>& allowed) {
    for (const auto& entry : map) {
      const std::string key = entry.first.Scalar();
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& k : allowed) list += (list.empty() ? "" : ", ") + k;
        error(entry.first.Mark().line + 1, where + key + " (" + shown(entry.second) +
                                               ") must be one of the known keys: " + list);
      }
    }
  }

  LaunchFile parse(const std::string& text) {
    LaunchFile file;
    file.path = path_;
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      error(e.mark.line + 1, "not valid YAML: " + e.msg);
      throw LaunchError(errors_);
    }
    if (!root.IsMap()) {
      error(1, "the file must be a map with processes: [...]");
      throw LaunchError(errors_);
    }
    only_keys(root, "", {"domain_id", "mode", "security", "processes"});
    if (const YAML::Node& d = root["domain_id"]) {
      int id = -1;
      if (!d.IsScalar() || !YAML::convert<int>::decode(d, id) || id < 0 || id > 232) {
        error(d, "domain_id", "an integer in 0..232");
      }
      file.domain_id = id;
    }
    if (const YAML::Node& m = root["mode"]) {
      try {
        file.mode = parse_mode(m.IsScalar() ? m.Scalar() : "");
      } catch (const std::invalid_argument&) {
        error(m, "mode", "realtime or lockstep");
      }
    }
    if (const YAML::Node& sec = root["security"]) {
      if (sec.IsMap()) only_keys(sec, "security.", {"keystore"});
      const YAML::Node k = sec.IsMap() ? sec["keystore"] : YAML::Node();
      if (!k || !k.IsScalar() || k.Scalar().empty()) {
        error(sec, "security", "a map {keystore: <folder made by gpmppi security init>}");
      } else {
        // Whether it holds this file's enclaves is the launch's to check: security init reads
        // this file before the keystore exists.
        file.keystore =
            (std::filesystem::path(path_).parent_path() / k.Scalar()).lexically_normal().string();
      }
    }
    const YAML::Node& processes = root["processes"];
    if (!processes || !processes.IsSequence() || processes.size() == 0) {
      error(processes ? processes.Mark().line + 1 : 1,
            "processes (" + shown(processes) + ") must be a non-empty list");
      throw LaunchError(errors_);
    }
    std::set<std::string> names;
    for (std::size_t i = 0; i < processes.size(); ++i) {
      file.processes.push_back(
          parse_process(processes[i], "processes[" + std::to_string(i) + "]", names));
    }
    if (!errors_.empty()) throw LaunchError(errors_);
    return file;
  }

 private:
  ProcessEntry parse_process(const YAML::Node& node, const std::string& where,
                             std::set<std::string>& names) {
    ProcessEntry p;
    if (!node.IsMap()) {
      error(node, where, "a map with name and components");
      return p;
    }
    only_keys(node, where + ".", {"name", "restart", "max_restarts", "components"});
    const YAML::Node& name = node["name"];
    if (!name || !name.IsScalar() || name.Scalar().empty() ||
        name.Scalar().find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-") !=
            std::string::npos) {
      error(name ? name : node, where + ".name", "a name of lower-case letters, digits, _ or -");
    } else if (!names.insert(name.Scalar()).second) {
      error(name, where + ".name", "unique");
    } else {
      p.name = name.Scalar();
    }
    if (const YAML::Node& r = node["restart"]) {
      const std::string v = r.IsScalar() ? r.Scalar() : "";
      if (v == "never") {
        p.restart = Restart::kNever;
      } else if (v == "on-failure") {
        p.restart = Restart::kOnFailure;
      } else if (v == "always") {
        p.restart = Restart::kAlways;
      } else {
        error(r, where + ".restart", "never, on-failure or always");
      }
    }
    if (const YAML::Node& m = node["max_restarts"]) {
      int v = -1;
      if (!m.IsScalar() || !YAML::convert<int>::decode(m, v) || v < 0) {
        error(m, where + ".max_restarts", "an integer >= 0");
      }
      p.max_restarts = v;
    }
    const YAML::Node& components = node["components"];
    if (!components || !components.IsSequence() || components.size() == 0) {
      error(components ? components : node, where + ".components", "a non-empty list");
      return p;
    }
    for (std::size_t i = 0; i < components.size(); ++i) {
      const YAML::Node& c = components[i];
      const std::string cw = where + ".components[" + std::to_string(i) + "]";
      if (!c.IsMap()) {
        error(c, cw, "a map with type and params");
        continue;
      }
      only_keys(c, cw + ".", {"type", "params", "remap"});
      const YAML::Node& type = c["type"];
      const ComponentFactory* factory =
          type && type.IsScalar() ? registry_.find(type.Scalar()) : nullptr;
      if (factory == nullptr) {
        std::string list;
        for (const auto& t : registry_.types()) list += (list.empty() ? "" : ", ") + t;
        error(type ? type : c, cw + ".type", "a known component type: " + list);
        continue;
      }
      ComponentEntry entry{type.Scalar(), c["params"], c.Mark().line + 1, {}};
      if (const YAML::Node& remap = c["remap"]) parse_remap(remap, cw + ".remap", *factory, entry);
      const std::string base_dir = std::filesystem::path(path_).parent_path().string();
      for (const ParamError& e : factory->check(entry.params, base_dir)) error(e.line, e.message);
      p.components.push_back(std::move(entry));
    }
    return p;
  }

  // remap: {key: /ros/name}: keys the type lists in topics(), values absolute ROS topic names.
  void parse_remap(const YAML::Node& node, const std::string& where,
                   const ComponentFactory& factory, ComponentEntry& entry) {
    std::string keys;
    for (const auto& t : factory.topics) keys += (keys.empty() ? "" : ", ") + t.first;
    if (!node.IsMap()) {
      return error(node, where,
                   "a map of topic: /name" +
                       (keys.empty() ? std::string(" (") + entry.type + " has no topics to remap)"
                                     : " with topics " + keys));
    }
    for (const auto& kv : node) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
      bool known = false;
      for (const auto& t : factory.topics) known = known || t.first == key;
      if (!known) {
        error(kv.first, where + "." + key,
              keys.empty() ? "absent: " + entry.type + " has no topics to remap"
                           : "one of " + entry.type + "'s topics: " + keys);
        continue;
      }
      const std::string name = kv.second.IsScalar() ? kv.second.Scalar() : "";
      if (name.size() < 2 || name[0] != '/' || name.find_first_of(" \t#") != std::string::npos) {
        error(kv.second, where + "." + key, "an absolute ROS topic name such as /velodyne_points");
        continue;
      }
      entry.remap[key] = name;
    }
  }

  std::string path_;
  const Registry& registry_;
  std::vector<std::string> errors_;
};

}  // namespace

LaunchError::LaunchError(std::vector<std::string> lines)
    : std::runtime_error(join(lines)), lines_(std::move(lines)) {}

LaunchFile parse_launch_file(const std::string& text, const std::string& path,
                             const Registry& registry) {
  return Parser(path, registry).parse(text);
}

LaunchFile load_launch_file(const std::string& path, const Registry& registry) {
  std::ifstream in(path);
  if (!in) throw LaunchError({path + ": cannot open the launch file"});
  std::stringstream text;
  text << in.rdbuf();
  return parse_launch_file(text.str(), path, registry);
}

}  // namespace gpmppi::runtime
