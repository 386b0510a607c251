#pragma once
// The clock of a fixed-rate realtime loop.

#include <chrono>
#include <cstdint>

namespace gpmppi::runtime {

/// The deadline after `last` for a loop of period `period`, at time `now`. A loop that fell
/// behind by more than a period (SIGSTOP, a machine that stalled) starts again from now instead
/// of running the missed cycles back to back: a resumed planner fired ~90 catch-up cycles in
/// 0.1 s and a resumed sim ~90 ticks, and the robot lurched. Returns the cycles dropped.
template <class TimePoint, class Duration>
std::uint64_t advance(TimePoint& last, Duration period, TimePoint now) {
  last += period;
  if (now - last <= period) return 0;
  const auto behind = static_cast<std::uint64_t>((now - last) / period);
  last = now + period;
  return behind;
}

}  // namespace gpmppi::runtime
