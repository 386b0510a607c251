#pragma once
// Range checks for params structs (docs/conventions.md 4): validate() collects every violation,
// each worded "<struct>.<field> (<value>) must be …". No YAML here: components read the values
// (components/runtime/params.hpp) through the same visit() the structs define.

#include <cstdint>
#include <iomanip>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace gpmppi::config {

/// A value the way messages show it.
inline std::string format_value(double value) {
  std::ostringstream out;
  out << std::setprecision(10) << value;
  return out.str();
}
inline std::string format_value(std::int64_t value) { return std::to_string(value); }
inline std::string format_value(int value) { return std::to_string(value); }
inline std::string format_value(bool value) { return value ? "true" : "false"; }
inline std::string format_value(const std::string& value) { return value; }

/// "a, b, c or d": the allowed names in a message, from the list that defines them.
inline std::string one_of(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    out += (i == 0 ? "" : (i + 1 == names.size() ? " or " : ", ")) + names[i];
  }
  return out;
}

class Violations {
 public:
  /// prefix: the struct's name in messages ("mppi", "planner").
  explicit Violations(std::string prefix) : prefix_(std::move(prefix)) {}
  template <class V>
  void require(bool ok, std::string_view field, const V& value, std::string_view must) {
    if (!ok) {
      messages_.push_back(prefix_ + "." + std::string(field) + " (" + format_value(value) +
                          ") must be " + std::string(must));
    }
  }
  /// Adds the messages of a struct whose keys are mapped flat into this one's: "episode.time_limit
  /// (…) …" becomes "sim.time_limit (…) …".
  void flat(const std::vector<std::string>& messages) {
    for (const auto& m : messages) messages_.push_back(prefix_ + m.substr(m.find('.')));
  }
  std::vector<std::string> take() { return std::move(messages_); }

 private:
  std::string prefix_;
  std::vector<std::string> messages_;
};

}  // namespace gpmppi::config
