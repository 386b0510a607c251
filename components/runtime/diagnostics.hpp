#pragma once
// What every component reports on rt/gpmppi/diagnostics, counted and written the same way.

#include <algorithm>
#include <cstdint>
#include <string_view>

#include "gpmppi_msgs/msg/Diagnostics.h"
#include "runtime/stamp.hpp"

namespace gpmppi::runtime {

struct CycleStats {
  std::uint64_t cycles = 0;
  std::uint64_t dropped = 0;   ///< inputs overwritten or missing before being processed
  std::uint64_t rejected = 0;  ///< inputs refused by validation
  double ms_sum = 0, ms_max = 0;

  void add_cycle(double ms) {
    ++cycles;
    ms_sum += ms;
    ms_max = std::max(ms_max, ms);
  }
};

/// Fills a (loaned) Diagnostics sample for the component `name` in `state` (at most 32 bytes of
/// each are kept).
inline void fill_diagnostics(std::string_view name, std::int64_t stamp_ns, const CycleStats& s,
                             gpmppi_msgs::msg::Diagnostics& d, std::string_view state = {}) {
  to_stamp(stamp_ns, d.stamp());
  d.name().fill(0);
  std::copy_n(name.begin(), std::min(name.size(), d.name().size()), d.name().begin());
  d.state().fill(0);
  std::copy_n(state.begin(), std::min(state.size(), d.state().size()), d.state().begin());
  d.cycles(static_cast<std::uint32_t>(s.cycles));
  d.dropped(static_cast<std::uint32_t>(s.dropped));
  d.rejected(static_cast<std::uint32_t>(s.rejected));
  d.cycle_ms_mean(static_cast<float>(s.cycles ? s.ms_sum / s.cycles : 0.0));
  d.cycle_ms_max(static_cast<float>(s.ms_max));
}

}  // namespace gpmppi::runtime
