#pragma once
// What a component reports on rt/gpmppi/diagnostics, counted, paced and written the same way by
// every component that reports (docs/design.md, Topics: 1 Hz).

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

#include "gpmppi_msgs/msg/Diagnostics.h"
#include "runtime/dds/stamp.hpp"
#include "runtime/dds/topics.hpp"
#include "runtime/dds/writer.hpp"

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

/// A component's Diagnostics: the loop counts into stats and hands every cycle's stamp to tick(),
/// which publishes once per second of those stamps (sim time in lockstep, wall time in realtime)
/// and whenever the state changes.
class Report {
 public:
  Report(Runtime& runtime, std::string name)
      : writer_(runtime, topics::kDiagnostics), name_(std::move(name)) {}

  /// Publishes when a second of stamps has passed since the last report (the first one at once)
  /// or the state is not the last report's.
  void tick(std::int64_t stamp_ns, std::string_view state = {}) {
    if (stamp_ns >= next_ns_ || state != state_) publish(stamp_ns, state);
  }
  /// Publishes now: the last report, at the end of a run.
  void publish(std::int64_t stamp_ns, std::string_view state = {}) {
    writer_.publish([&](gpmppi_msgs::msg::Diagnostics& d) {
      to_stamp(stamp_ns, d.stamp());
      copy_text(name_, d.name());  // at most 32 bytes of each are kept
      copy_text(state, d.state());
      d.cycles(static_cast<std::uint32_t>(stats.cycles));
      d.dropped(static_cast<std::uint32_t>(stats.dropped));
      d.rejected(static_cast<std::uint32_t>(stats.rejected));
      d.cycle_ms_mean(static_cast<float>(stats.cycles ? stats.ms_sum / stats.cycles : 0.0));
      d.cycle_ms_max(static_cast<float>(stats.ms_max));
    });
    next_ns_ = stamp_ns + kPeriodNs;
    state_ = state;
  }

  CycleStats stats;

 private:
  template <class Array>
  static void copy_text(std::string_view text, Array& out) {
    out.fill(0);
    std::copy_n(text.begin(), std::min(text.size(), out.size()), out.begin());
  }

  static constexpr std::int64_t kPeriodNs = 1'000'000'000;
  Writer<gpmppi_msgs::msg::Diagnostics> writer_;
  std::string name_, state_;
  std::int64_t next_ns_ = std::numeric_limits<std::int64_t>::min();
};

}  // namespace gpmppi::runtime
