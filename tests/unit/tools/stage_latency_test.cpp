#include "bench/stage_latency.hpp"

#include <gtest/gtest.h>

namespace gpmppi::tools {
namespace {

constexpr std::int64_t kMs = 1'000'000;

// The costmap republishes its window at 30 Hz with the last scan's stamp: the latency is the
// first copy's, not the last's.
TEST(StageLatency, AScanIsTimedToTheFirstOutputCarryingItsStamp) {
  Arrivals seen;
  for (int scan = 0; scan < 3; ++scan) {
    const std::int64_t stamp = scan * 100 * kMs, at = stamp + 1 * kMs;
    Arrivals::note(seen.cloud, stamp, at);
    for (int copy = 0; copy < 3; ++copy)
      Arrivals::note(seen.costmap, stamp, at + (10 + 33 * copy) * kMs);
    Arrivals::note(seen.subgoal, stamp, at + 20 * kMs);
    seen.plan.push_back(at + 25 * kMs);
    seen.plan.push_back(at + 58 * kMs);
  }
  const StageLatencies l = stage_latencies(seen);
  ASSERT_EQ(l.to_costmap.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(l.to_costmap[i], 10.0);
    EXPECT_DOUBLE_EQ(l.to_subgoal[i], 20.0);
    EXPECT_DOUBLE_EQ(l.to_command[i], 25.0);
  }
  EXPECT_EQ(l.scans_without, 0);
}

TEST(StageLatency, AScanWithoutItsSubgoalIsCountedAndNotTimed) {
  Arrivals seen;
  Arrivals::note(seen.cloud, 0, 0);
  Arrivals::note(seen.costmap, 0, 5 * kMs);
  const StageLatencies l = stage_latencies(seen);
  EXPECT_TRUE(l.to_costmap.empty());
  EXPECT_EQ(l.scans_without, 1);
}

}  // namespace
}  // namespace gpmppi::tools
