// The rate-limited log: the first of a kind is printed, repeats within the period only counted,
// one after the period printed with the count so far; kinds are apart.
#include "runtime/component/log.hpp"

#include <gtest/gtest.h>

namespace gpmppi::runtime {
namespace {

TEST(Log, PrintsTheFirstOfAKindThenOncePerPeriodWithTheCount) {
  Log log("probe", std::chrono::hours(1));
  Log every("every", std::chrono::steady_clock::duration::zero());
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(log("a", "refused a", "; tail"), 1u);
  EXPECT_EQ(log("a", "refused a", "; tail"), 2u);  // within the period: counted only
  EXPECT_EQ(log("b", "refused b"), 1u);            // another kind: printed
  every("x", "dropped x");
  every("x", "dropped x");  // the period has passed: printed with the count
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(err,
            "probe: refused a (1 so far); tail\n"
            "probe: refused b (1 so far)\n"
            "every: dropped x (1 so far)\n"
            "every: dropped x (2 so far)\n");
  EXPECT_EQ(log.total(), 3u);
}

}  // namespace
}  // namespace gpmppi::runtime
