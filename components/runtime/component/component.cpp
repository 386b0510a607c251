#include "runtime/component/component.hpp"

#include <algorithm>
#include <stdexcept>

namespace gpmppi::runtime {

Mode parse_mode(const std::string& name) {
  if (name == "realtime") return Mode::kRealtime;
  if (name == "lockstep") return Mode::kLockstep;
  throw std::invalid_argument("mode (" + name + ") must be realtime or lockstep");
}

std::string topic_name(const std::map<std::string, std::string>& remap, const std::string& key,
                       const TopicKeys& topics) {
  for (const auto& [k, name] : topics) {
    if (k != key) continue;
    const auto it = remap.find(key);
    return "rt" + (it == remap.end() ? name : it->second);
  }
  throw std::invalid_argument("no topic " + key + " to name");
}

const char* to_string(Mode mode) { return mode == Mode::kLockstep ? "lockstep" : "realtime"; }

}  // namespace gpmppi::runtime
