#include "mppi/guidance.hpp"

#include <gtest/gtest.h>

namespace gpmppi::mppi {
namespace {

const Target kGoal{10, 0, 0};
const Target kSub{2, 3, 1};

TEST(Guidance, MppiAlwaysTheGoal) {
  Guidance g(Controller::kMppi, {});
  EXPECT_EQ(g.choose(0, 0, kGoal, kSub, 0.0).x, 10);
  EXPECT_EQ(g.mode(), Mode::kDirect);
}

TEST(Guidance, SimpleModeAlwaysTheSubgoalWhenThereIsOne) {
  Guidance g(Controller::kGpMppiSm, {});
  EXPECT_EQ(g.choose(0, 0, kGoal, kSub, 1.2).x, 2);
  EXPECT_EQ(g.mode(), Mode::kSimple);
  EXPECT_EQ(g.choose(0, 0, kGoal, std::nullopt, 1.2).x, 10);
  EXPECT_EQ(g.mode(), Mode::kDirect);
}

TEST(Guidance, RecoveryModeWhileSlowAndFarFromTheGoal) {
  Guidance g(Controller::kGpMppiRm, {});
  EXPECT_EQ(g.choose(0, 0, kGoal, kSub, 0.8).x, 10);  // fast: the goal
  EXPECT_EQ(g.choose(0, 0, kGoal, kSub, 0.5).x, 2);   // under u_th = 0.55: the subgoal
  EXPECT_EQ(g.mode(), Mode::kRecovery);
  EXPECT_EQ(g.choose(9.5, 0, kGoal, kSub, 0.1).x, 10);        // within 1 m of the goal
  EXPECT_EQ(g.choose(0, 0, kGoal, std::nullopt, 0.1).x, 10);  // no subgoal
}

TEST(Guidance, HysteresisHoldsRecoveryForSomeCycles) {
  GuidanceParams p;
  p.hysteresis = 3;
  Guidance g(Controller::kGpMppiRm, p);
  g.choose(0, 0, kGoal, kSub, 0.1);
  EXPECT_EQ(g.choose(0, 0, kGoal, kSub, 1.0).x, 2);  // fast again, but held
  EXPECT_EQ(g.choose(0, 0, kGoal, kSub, 1.0).x, 2);
  EXPECT_EQ(g.choose(0, 0, kGoal, kSub, 1.0).x, 10);  // released after 3 cycles
}

}  // namespace
}  // namespace gpmppi::mppi
