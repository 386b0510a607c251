#include "mppi/guidance.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
  p.subgoal_hold = 0;
  Guidance g(Controller::kGpMppiRm, p);
  g.choose(0, 0, kGoal, kSub, 0.1);
  EXPECT_EQ(g.choose(0, 0, kGoal, kSub, 1.0).x, 2);  // fast again, but held
  EXPECT_EQ(g.choose(0, 0, kGoal, kSub, 1.0).x, 2);
  EXPECT_EQ(g.choose(0, 0, kGoal, kSub, 1.0).x, 10);  // released after 3 cycles
}

TEST(Guidance, AChosenSubgoalIsHeldUntilNearOrExpired) {
  GuidanceParams p;
  p.subgoal_hold = 3;
  p.subgoal_reached = 1.0;
  Guidance g(Controller::kGpMppiSm, p);
  const Target other{-2, 3, 0};
  EXPECT_EQ(g.choose(0, 0, kGoal, kSub, 1.0).x, 2);
  EXPECT_EQ(g.choose(0, 0, kGoal, other, 1.0).x, 2);  // the recommendation flipped: held
  EXPECT_EQ(g.choose(0, 0, kGoal, other, 1.0).x, 2);
  EXPECT_EQ(g.choose(0, 0, kGoal, other, 1.0).x, -2);  // held for 3 cycles, then the new one
  Guidance h(Controller::kGpMppiSm, p);
  h.choose(0, 0, kGoal, kSub, 1.0);
  EXPECT_EQ(h.choose(1.5, 2.5, kGoal, other, 1.0).x, -2);  // within 1 m of the held one
  // A subgoal is a direction: its yaw is the bearing from the robot.
  EXPECT_NEAR(h.choose(0, 0, kGoal, other, 1.0).yaw, std::atan2(3, -2), 1e-12);
}

TEST(Guidance, SimpleModeTakesTheGoalNearIt) {
  GuidanceParams p;
  p.sm_goal_radius = 1.5;
  Guidance g(Controller::kGpMppiSm, p);
  EXPECT_EQ(g.choose(9, 0, kGoal, kSub, 1.0).x, 10);
  EXPECT_EQ(g.mode(), Mode::kDirect);
}

TEST(Guidance, RecoveryMeasuresTheStallOnlyAfterACycleTowardTheGoal) {
  GuidanceParams p;
  p.hysteresis = 1;
  p.subgoal_hold = 1;
  Guidance g(Controller::kGpMppiRm, p);
  EXPECT_EQ(g.choose(0, 0, kGoal, kSub, 0.1).x, 2);   // slow toward the goal: RM
  EXPECT_EQ(g.choose(0, 0, kGoal, kSub, 0.1).x, 10);  // slow toward the subgoal: says nothing
  EXPECT_EQ(g.choose(0, 0, kGoal, kSub, 0.1).x, 2);   // slow toward the goal again: RM
  p.stall_on_goal_only = false;                       // the paper: any cycle counts
  Guidance paper(Controller::kGpMppiRm, p);
  paper.choose(0, 0, kGoal, kSub, 0.1);
  EXPECT_EQ(paper.choose(0, 0, kGoal, kSub, 0.1).x, 2);
}

}  // namespace
}  // namespace gpmppi::mppi
