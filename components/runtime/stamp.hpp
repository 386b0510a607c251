#pragma once
// builtin_interfaces/Time <-> nanoseconds, the one conversion every component needs.

#include <cstdint>

#include "builtin_interfaces/msg/Time.h"

namespace gpmppi::runtime {

inline std::int64_t to_ns(const builtin_interfaces::msg::Time& t) {
  return std::int64_t{t.sec()} * 1'000'000'000 + t.nanosec();
}

inline void to_stamp(std::int64_t ns, builtin_interfaces::msg::Time& out) {
  out.sec(static_cast<std::int32_t>(ns / 1'000'000'000));
  out.nanosec(static_cast<std::uint32_t>(ns % 1'000'000'000));
}

}  // namespace gpmppi::runtime
