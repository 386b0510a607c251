#pragma once
// Reading component params from YAML and reporting violations (docs/conventions.md 4).
//
// A params struct lists its fields once, in a visit() member:
//   template <class V> void visit(V& v) { v("rate_hz", rate_hz); v("points", points); }
// ParamReader fills the struct from a YAML map and refuses unknown keys and ill-typed values;
// validate() then checks ranges with Violations. Every message reads
//   "<component>.<field> (<value>) must be …"

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace gpmppi::runtime {

/// A planar pose parameter, written [x, y, yaw] in metres and radians, or with a unit on the
/// angle: [-5, -8, 60deg].
struct Pose2D {
  double x = 0, y = 0, yaw = 0;
};

/// One problem found in a launch or params file; line is 1-based, 0 when unknown.
struct ParamError {
  int line = 0;
  std::string message;
};

/// Formats a value the way error messages show it.
std::string format_value(double value);
std::string format_value(std::int64_t value);
inline std::string format_value(int value) { return format_value(std::int64_t{value}); }
inline std::string format_value(bool value) { return value ? "true" : "false"; }
inline std::string format_value(const std::string& value) { return value; }
std::string format_value(const Pose2D& value);

/// Collects range violations for validate().
class Violations {
 public:
  explicit Violations(std::string component) : component_(std::move(component)) {}
  template <class V>
  void require(bool ok, std::string_view field, const V& value, std::string_view must) {
    if (!ok) {
      messages_.push_back(component_ + "." + std::string(field) + " (" + format_value(value) +
                          ") must be " + std::string(must));
    }
  }
  std::vector<std::string> take() { return std::move(messages_); }

 private:
  std::string component_;
  std::vector<std::string> messages_;
};

/// Fills a params struct from a YAML map. Missing keys keep their in-class defaults.
class ParamReader {
 public:
  ParamReader(const YAML::Node& map, std::string component);

  void operator()(const char* key, double& field);
  void operator()(const char* key, int& field);
  void operator()(const char* key, bool& field);
  void operator()(const char* key, std::string& field);
  void operator()(const char* key, Pose2D& field);

  /// Errors so far plus one per unknown key. Call after visit().
  std::vector<ParamError> finish();
  /// Line of a key's value, or of the map when the key is absent (to place validate() messages).
  int line_of(const std::string& key) const;

 private:
  std::optional<YAML::Node> find(const char* key);
  void error(const YAML::Node& node, const char* key, const std::string& must);

  YAML::Node map_;
  std::string component_;
  std::set<std::string> known_;
  std::map<std::string, int> lines_;
  std::vector<ParamError> errors_;
};

/// Writes a params struct's fields (name: value) for --help and dumps.
class ParamPrinter {
 public:
  void operator()(const char* key, double field) { out_ << "  " << key << ": " << field << "\n"; }
  void operator()(const char* key, int field) { out_ << "  " << key << ": " << field << "\n"; }
  void operator()(const char* key, bool field) {
    out_ << "  " << key << ": " << (field ? "true" : "false") << "\n";
  }
  void operator()(const char* key, const std::string& field) {
    out_ << "  " << key << ": " << field << "\n";
  }
  void operator()(const char* key, const Pose2D& field) {
    out_ << "  " << key << ": " << format_value(field) << "\n";
  }
  std::string str() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

/// Parses and validates params of type P from a YAML map (may be null: all defaults). Errors carry
/// the line of the offending value.
template <class P>
std::vector<ParamError> parse_params(const YAML::Node& map, const std::string& component, P& out) {
  ParamReader reader(map, component);
  out.visit(reader);
  std::vector<ParamError> errors = reader.finish();
  if (!errors.empty()) return errors;
  for (std::string& message : out.validate()) {
    // "<component>.<field> (" names the field; place the error on its line.
    const auto dot = message.find('.');
    const auto paren = message.find(" (");
    const std::string field = dot != std::string::npos && paren != std::string::npos && paren > dot
                                  ? message.substr(dot + 1, paren - dot - 1)
                                  : std::string();
    errors.push_back({reader.line_of(field), std::move(message)});
  }
  return errors;
}

}  // namespace gpmppi::runtime
