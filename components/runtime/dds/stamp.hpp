#pragma once
// builtin_interfaces/Time <-> nanoseconds, the one conversion every component needs, and the
// wall clock in the same unit.

#include <chrono>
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

/// The wall clock's time since the epoch [ns]: a realtime stamp.
inline std::int64_t wall_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace gpmppi::runtime
