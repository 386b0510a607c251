#include "component.hpp"

#include <stdexcept>

namespace gpmppi::runtime {

Mode parse_mode(const std::string& name) {
  if (name == "realtime") return Mode::kRealtime;
  if (name == "lockstep") return Mode::kLockstep;
  throw std::invalid_argument("mode (" + name + ") must be realtime or lockstep");
}

const char* to_string(Mode mode) { return mode == Mode::kLockstep ? "lockstep" : "realtime"; }

}  // namespace gpmppi::runtime
