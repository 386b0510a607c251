#include "runtime/component/schedule.hpp"

#include <gtest/gtest.h>

namespace gpmppi::runtime {
namespace {

using namespace std::chrono_literals;
using TimePoint = std::chrono::steady_clock::time_point;

TEST(Schedule, OnTimeTheDeadlinesKeepTheirPeriod) {
  TimePoint next{};
  EXPECT_EQ(advance(next, 10ms, TimePoint{} + 1ms), 0u);
  EXPECT_EQ(next, TimePoint{} + 10ms);
  // A cycle that ran late, but less than a period: the next deadline is kept, so that the
  // rate holds on average.
  EXPECT_EQ(advance(next, 10ms, TimePoint{} + 25ms), 0u);
  EXPECT_EQ(next, TimePoint{} + 20ms);
}

TEST(Schedule, AfterAStallTheMissedCyclesAreDroppedNotCaughtUp) {
  TimePoint next{};
  // Stopped for a second at a 30 ms period: about 33 cycles missed.
  EXPECT_EQ(advance(next, 30ms, TimePoint{} + 1s), 32u);
  EXPECT_EQ(next, TimePoint{} + 1s + 30ms);
  EXPECT_EQ(advance(next, 30ms, TimePoint{} + 1s + 31ms), 0u);
  EXPECT_EQ(next, TimePoint{} + 1s + 60ms);
}

}  // namespace
}  // namespace gpmppi::runtime
