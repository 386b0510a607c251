#pragma once
// Reading component params from YAML and reporting violations (docs/conventions.md 4).
//
// A params struct lists its fields once, with their units and ranges, in a visit() member:
//   template <class V> void visit(V& v) { v("rate_hz", rate_hz, config::gt(0, "Hz")); … }
// ParamReader fills the struct from a YAML map and refuses unknown keys and ill-typed values;
// validate() then checks the ranges (config::check_ranges) and the rules between fields with
// Violations. Every message reads
//   "<component>.<field> (<value>) must be …"

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "config/field.hpp"
#include "config/violations.hpp"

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

using config::format_value;
using config::Violations;
std::string format_value(const Pose2D& value);

/// A core params struct in a component's: it lists its own fields with visit().
template <class S, class V>
concept Visitable = requires(S& s, V& v) {
  s.visit(v);
};

/// Fills a params struct from a YAML map. Missing keys keep their in-class defaults.
class ParamReader {
 public:
  ParamReader(const YAML::Node& map, std::string component);

  // The field's declared range is validate()'s (config::check_ranges) to check.
  void operator()(const char* key, double& field, const config::Field& = {});
  void operator()(const char* key, int& field, const config::Field& = {});
  void operator()(const char* key, bool& field, const config::Field& = {});
  void operator()(const char* key, std::string& field, const config::Field& = {});
  void operator()(const char* key, Pose2D& field, const config::Field& = {});
  /// An enum, written as one of its names: f is config::choice() of them, in the order of its
  /// values.
  template <class E>
  requires std::is_enum_v<E>
  void operator()(const char* key, E& field, const config::Field& f) {
    if (const std::optional<std::size_t> i = choice(key, f)) field = static_cast<E>(*i);
  }
  /// A core struct whose keys are this map's (every params file is one flat map).
  template <class S>
  requires Visitable<S, ParamReader>
  void operator()(config::Flat, S& part) { part.visit(*this); }

  /// Errors so far plus one per unknown key. Call after visit().
  std::vector<ParamError> finish();
  /// Line of a key's value, or of the map when the key is absent (to place validate() messages).
  int line_of(const std::string& key) const;

 private:
  std::optional<YAML::Node> find(const char* key);
  std::optional<std::size_t> choice(const char* key, const config::Field& f);
  void error(const YAML::Node& node, const char* key, const std::string& must);

  YAML::Node map_;
  std::string component_;
  std::set<std::string> known_;
  std::map<std::string, int> lines_;
  std::vector<ParamError> errors_;
};

/// Writes a params struct's fields for --help and `gpmppi components`: "name: default", and
/// after "#" the unit and range its visit() declares.
class ParamPrinter {
 public:
  void operator()(const char* key, double field, const config::Field& f = {}) {
    line(key, format_value(field), f, false);
  }
  void operator()(const char* key, int field, const config::Field& f = {}) {
    line(key, format_value(field), f, true);
  }
  void operator()(const char* key, bool field, const config::Field& f = {}) {
    line(key, format_value(field), f, false);
  }
  void operator()(const char* key, const std::string& field, const config::Field& f = {}) {
    line(key, field, f, false);
  }
  void operator()(const char* key, const Pose2D& field, const config::Field& f = {}) {
    line(key, format_value(field), f, false);
  }
  template <class E>
  requires std::is_enum_v<E>
  void operator()(const char* key, E field, const config::Field& f) {
    line(key, f.range.names.at(static_cast<std::size_t>(field)), f, false);
  }
  template <class S>
  requires Visitable<S, ParamPrinter>
  void operator()(config::Flat, S& part) { part.visit(*this); }
  std::string str() const { return out_.str(); }

 private:
  void line(const char* key, const std::string& value, const config::Field& f, bool integer);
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
  if constexpr (requires { out.with_preset(); }) {
    // A preset chosen in the file sets the defaults; the keys the file gives still win.
    P preset = out.with_preset();
    ParamReader again(map, component);
    preset.visit(again);
    again.finish();
    out = std::move(preset);
  }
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
