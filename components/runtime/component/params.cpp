#include "runtime/component/params.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <stdexcept>

namespace gpmppi::runtime {

std::string format_value(const Pose2D& value) {
  return "[" + format_value(value.x) + ", " + format_value(value.y) + ", " +
         format_value(value.yaw) + "]";
}

ParamReader::ParamReader(const YAML::Node& map, std::string component)
    : map_(map), component_(std::move(component)) {
  if (map_ && !map_.IsNull() && !map_.IsMap()) {
    errors_.push_back({map_.Mark().line + 1, component_ + ".params must be a map of name: value"});
    map_ = YAML::Node();
  }
}

std::optional<YAML::Node> ParamReader::find(const char* key) {
  // The core structs' keys share the component's map: one of them may not reuse another's.
  if (!known_.insert(key).second) {
    throw std::logic_error(component_ + "." + key + " is declared by two of its params structs");
  }
  if (!map_ || !map_.IsMap()) return std::nullopt;
  const YAML::Node& map = map_;  // const indexing never inserts
  YAML::Node value = map[key];
  if (!value) return std::nullopt;
  lines_[key] = value.Mark().line + 1;
  return value;
}

void ParamReader::error(const YAML::Node& node, const char* key, const std::string& must) {
  std::string shown = node.IsScalar() ? node.Scalar() : YAML::Dump(node);
  for (char& c : shown) {
    if (c == '\n') c = ' ';
  }
  errors_.push_back(
      {node.Mark().line + 1, component_ + "." + key + " (" + shown + ") must be " + must});
}

void ParamReader::operator()(const char* key, double& field, const config::Field&) {
  const std::optional<YAML::Node> node = find(key);
  if (!node) return;
  double value = 0;
  if (!node->IsScalar() || !YAML::convert<double>::decode(*node, value) || !std::isfinite(value)) {
    error(*node, key, "a finite number");
    return;
  }
  field = value;
}

void ParamReader::operator()(const char* key, int& field, const config::Field&) {
  const std::optional<YAML::Node> node = find(key);
  if (!node) return;
  long long value = 0;
  if (!node->IsScalar() || !YAML::convert<long long>::decode(*node, value) || value < INT32_MIN ||
      value > INT32_MAX) {
    error(*node, key, "an integer");
    return;
  }
  field = static_cast<int>(value);
}

void ParamReader::operator()(const char* key, bool& field, const config::Field&) {
  const std::optional<YAML::Node> node = find(key);
  if (!node) return;
  bool value = false;
  if (!node->IsScalar() || !YAML::convert<bool>::decode(*node, value)) {
    error(*node, key, "true or false");
    return;
  }
  field = value;
}

void ParamReader::operator()(const char* key, std::string& field, const config::Field&) {
  const std::optional<YAML::Node> node = find(key);
  if (!node) return;
  if (!node->IsScalar()) {
    error(*node, key, "a string");
    return;
  }
  field = node->Scalar();
}

std::optional<std::size_t> ParamReader::choice(const char* key, const config::Field& f) {
  const std::optional<YAML::Node> node = find(key);
  if (!node) return std::nullopt;
  const std::vector<std::string>& names = f.range.names;
  if (node->IsScalar()) {
    const auto it = std::find(names.begin(), names.end(), node->Scalar());
    if (it != names.end()) return static_cast<std::size_t>(it - names.begin());
  }
  error(*node, key, config::one_of(names));
  return std::nullopt;
}

void ParamReader::operator()(const char* key, Pose2D& field, const config::Field&) {
  const std::optional<YAML::Node> node = find(key);
  if (!node) return;
  const char* must = "[x, y, yaw] in m, m and rad (or deg, as 60deg)";
  if (!node->IsSequence() || node->size() != 3) {
    error(*node, key, must);
    return;
  }
  double v[3];
  for (std::size_t i = 0; i < 3; ++i) {
    const YAML::Node& e = (*node)[i];
    std::string text = e.IsScalar() ? e.Scalar() : "";
    double scale = 1;
    if (i == 2 && text.size() > 3 && text.compare(text.size() - 3, 3, "deg") == 0) {
      text.resize(text.size() - 3);
      scale = M_PI / 180.0;
    }
    char* rest = nullptr;
    v[i] = std::strtod(text.c_str(), &rest);
    if (text.empty() || *rest != '\0' || !std::isfinite(v[i])) {
      error(*node, key, must);
      return;
    }
    v[i] *= scale;
  }
  field = {v[0], v[1], v[2]};
}

std::vector<ParamError> ParamReader::finish() {
  if (map_ && map_.IsMap()) {
    for (const auto& entry : map_) {
      if (entry.first.IsScalar() && known_.count(entry.first.Scalar())) continue;
      std::string known;
      for (const auto& k : known_) known += (known.empty() ? "" : ", ") + k;
      const std::string value = entry.second.IsScalar() ? entry.second.Scalar() : "…";
      if (entry.first.IsScalar()) {
        errors_.push_back(
            {entry.first.Mark().line + 1, component_ + "." + entry.first.Scalar() + " (" + value +
                                              ") must be one of the known parameters: " + known});
      } else {
        // A complex key ({? [a, b] : 1}): shown as written, since it names no parameter.
        YAML::Emitter key;
        key << YAML::Flow << entry.first;
        errors_.push_back(
            {entry.first.Mark().line + 1, component_ + ": the key " + key.c_str() + " (" + value +
                                              ") must be a parameter name, one of: " + known});
      }
    }
  }
  return std::move(errors_);
}

int ParamReader::line_of(const std::string& key) const {
  if (auto it = lines_.find(key); it != lines_.end()) return it->second;
  return map_ ? map_.Mark().line + 1 : 0;
}

void ParamPrinter::line(const char* key, const std::string& value, const config::Field& f,
                        bool integer) {
  std::string text = std::string("  ") + key + ": " + value;
  std::string note = f.unit.empty() ? "" : "[" + std::string(f.unit) + "]";
  if (const std::string range = f.range_text(integer); !range.empty()) {
    note += (note.empty() ? "" : " ") + range;
  }
  if (!note.empty()) {
    // A column for the notes, so that a long list reads as a table.
    constexpr std::size_t kNoteColumn = 36;
    text.resize(std::max(text.size() + 2, kNoteColumn), ' ');
    text += "# " + note;
  }
  out_ << text << "\n";
}

}  // namespace gpmppi::runtime
