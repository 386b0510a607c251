#include "mppi/guidance.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gpmppi::mppi {
namespace {

const Target kGoal{10, 0, 0};
const Candidate kSub{2, 3, 1};

TEST(Guidance, MppiAlwaysTheGoal) {
  Guidance g(Controller::kMppi, {});
  EXPECT_EQ(g.choose(0, 0, kGoal, {kSub}, 0.0, false).x, 10);
  EXPECT_EQ(g.mode(), Mode::kDirect);
}

TEST(Guidance, SimpleModeAlwaysTheSubgoalWhenThereIsOne) {
  Guidance g(Controller::kGpMppiSm, {});
  EXPECT_EQ(g.choose(0, 0, kGoal, {kSub}, 1.2, false).x, 2);
  EXPECT_EQ(g.mode(), Mode::kSimple);
  EXPECT_EQ(g.choose(0, 0, kGoal, {}, 1.2, false).x, 10);
  EXPECT_EQ(g.mode(), Mode::kDirect);
}

TEST(Guidance, RecoveryModeWhileSlowAndFarFromTheGoal) {
  Guidance g(Controller::kGpMppiRm, {});
  EXPECT_EQ(g.choose(0, 0, kGoal, {kSub}, 0.8, false).x, 10);  // fast: the goal
  EXPECT_EQ(g.choose(0, 0, kGoal, {kSub}, 0.5, false).x, 2);   // under u_th = 0.55: the subgoal
  EXPECT_EQ(g.mode(), Mode::kRecovery);
  EXPECT_EQ(g.choose(9.5, 0, kGoal, {kSub}, 0.1, false).x, 10);  // within 1 m of the goal
  EXPECT_EQ(g.choose(0, 0, kGoal, {}, 0.1, false).x, 10);        // no subgoal
}

TEST(Guidance, HysteresisHoldsRecoveryForSomeCycles) {
  GuidanceParams p;
  p.hysteresis = 3;
  Guidance g(Controller::kGpMppiRm, p);
  g.choose(0, 0, kGoal, {kSub}, 0.0, false);  // the first cycle: to the goal
  g.choose(0, 0, kGoal, {kSub}, 0.1, false);
  EXPECT_EQ(g.choose(0, 0, kGoal, {kSub}, 1.0, false).x, 2);  // fast again, but held
  EXPECT_EQ(g.choose(0, 0, kGoal, {kSub}, 1.0, false).x, 2);
  EXPECT_EQ(g.choose(0, 0, kGoal, {kSub}, 1.0, false).x, 10);  // released after 3 cycles
}

TEST(Guidance, AHeldSubgoalIsKeptWhileItsCostIsWithinTheMarginOfTheBest) {
  GuidanceParams p;
  p.subgoal_margin = 5;
  p.subgoal_reached = 1.0;
  Guidance g(Controller::kGpMppiSm, p);
  const Candidate other{-2, 3, 0};
  EXPECT_EQ(g.choose(0, 0, kGoal, {kSub}, 1.0, false).x, 2);
  // Its frontier moved a little and costs 4 more than the best: kept, where it is now.
  EXPECT_EQ(g.choose(0, 0, kGoal, {other, {2.2, 3.1, 4}}, 1.0, false).x, 2.2);
  EXPECT_EQ(g.choose(0, 0, kGoal, {other, {2.2, 3.1, 6}}, 1.0, false).x, -2);  // 6 more: not
  Guidance gone(Controller::kGpMppiSm, p);
  gone.choose(0, 0, kGoal, {kSub}, 1.0, false);
  EXPECT_EQ(gone.choose(0, 0, kGoal, {other, {3.5, 3, 0.5}}, 1.0, false).x, -2);  // not a candidate
  Guidance near(Controller::kGpMppiSm, p);
  near.choose(0, 0, kGoal, {kSub}, 1.0, false);
  EXPECT_EQ(near.choose(1.5, 2.5, kGoal, {other, kSub}, 1.0, false).x, -2);  // within 1 m of it
  // A subgoal is a direction: its yaw is the bearing from the robot.
  EXPECT_NEAR(near.choose(0, 0, kGoal, {other}, 1.0, false).yaw, std::atan2(3, -2), 1e-12);
  p.subgoal_margin = 0;  // the paper: the best every cycle
  Guidance paper(Controller::kGpMppiSm, p);
  paper.choose(0, 0, kGoal, {kSub}, 1.0, false);
  EXPECT_EQ(paper.choose(0, 0, kGoal, {other, {2.2, 3.1, 0.5}}, 1.0, false).x, -2);
}

TEST(Guidance, ACandidateWhereTheRobotHasBeenCostsMore) {
  GuidanceParams p;
  p.subgoal_margin = 0;
  p.visited_cost = 25;
  p.visited_radius = 1.0;
  const Candidate back{-2, 3, 0};  // where the robot comes from
  const Candidate ahead{2, 3, 10};
  Guidance g(Controller::kGpMppiSm, p);
  for (int k = 0; k <= 10; ++k) g.choose(-2 + 0.2 * k, 3 - 0.3 * k, kGoal, {ahead}, 1.0, false);
  EXPECT_EQ(g.choose(0, 0, kGoal, {back, ahead}, 1.0, false).x, 2);
  p.visited_cost = 0;  // the paper: J_gp alone
  Guidance paper(Controller::kGpMppiSm, p);
  for (int k = 0; k <= 10; ++k) paper.choose(-2 + 0.2 * k, 3 - 0.3 * k, kGoal, {ahead}, 1.0, false);
  EXPECT_EQ(paper.choose(0, 0, kGoal, {back, ahead}, 1.0, false).x, -2);
}

TEST(Guidance, SimpleModeTakesTheGoalNearIt) {
  GuidanceParams p;
  p.sm_goal_radius = 1.5;
  Guidance g(Controller::kGpMppiSm, p);
  EXPECT_EQ(g.choose(9, 0, kGoal, {kSub}, 1.0, false).x, 10);
  EXPECT_EQ(g.mode(), Mode::kDirect);
}

TEST(Guidance, RecoveryMeasuresTheStallOnlyAfterACycleTowardTheGoal) {
  GuidanceParams p;
  p.hysteresis = 1;
  Guidance g(Controller::kGpMppiRm, p);
  // The first cycle has no cycle toward the goal before it: the robot at rest is no stall.
  EXPECT_EQ(g.choose(0, 0, kGoal, {kSub}, 0.0, false).x, 10);
  EXPECT_EQ(g.choose(0, 0, kGoal, {kSub}, 0.1, false).x, 2);  // slow toward the goal: RM
  EXPECT_EQ(g.choose(0, 0, kGoal, {kSub}, 0.1, false).x,
            10);  // slow toward the subgoal: says nothing
  EXPECT_EQ(g.choose(0, 0, kGoal, {kSub}, 0.1, false).x, 2);  // slow toward the goal again: RM
  p.stall_on_goal_only = false;                               // the paper: any cycle counts
  Guidance paper(Controller::kGpMppiRm, p);
  EXPECT_EQ(paper.choose(0, 0, kGoal, {kSub}, 0.0, false).x, 2);  // from the first cycle
  EXPECT_EQ(paper.choose(0, 0, kGoal, {kSub}, 0.1, false).x, 2);
}

TEST(Guidance, ASubgoalTheRobotGetsNoCloserToIsGivenUpForTheNextCandidate) {
  GuidanceParams p;
  p.subgoal_stall = 5;
  p.subgoal_progress = 0.25;
  p.subgoal_ban = 20;
  p.subgoal_ban_radius = 1.0;
  Guidance g(Controller::kGpMppiSm, p);
  const Candidate next{-2, 3, 5};
  const std::vector<Candidate> both{kSub, next};
  // Creeping toward it, 0.1 m a cycle: progress, kept.
  for (int k = 0; k < 10; ++k)
    EXPECT_EQ(g.choose(0.06 * k, 0.08 * k, kGoal, both, 1.0, false).x, 2);
  // Standing still: given up after 5 cycles, and the next candidate taken.
  int cycles = 0;
  while (g.choose(0.54, 0.72, kGoal, both, 1.0, false).x == 2) ASSERT_LT(++cycles, 10);
  EXPECT_EQ(cycles, 4);
  // A recommendation near the given-up one is passed over while the ban lasts.
  const Candidate near_it{2.3, 3.2, 0};
  EXPECT_EQ(g.choose(0.54, 0.72, kGoal, {near_it, next}, 1.0, false).x, -2);
  p.subgoal_stall = 0;  // off, as the paper: held however long the robot stands
  Guidance paper(Controller::kGpMppiSm, p);
  for (int k = 0; k < 50; ++k) EXPECT_EQ(paper.choose(0, 0, kGoal, both, 1.0, false).x, 2);
}

TEST(Guidance, ABanEndsAfterItsCycles) {
  GuidanceParams p;
  p.subgoal_stall = 3;
  p.subgoal_ban = 10;
  Guidance g(Controller::kGpMppiSm, p);
  const Candidate next{-2, 3, 10};  // more than subgoal_margin above kSub: not kept over it
  int k = 0;
  while (g.choose(0, 0, kGoal, {kSub, next}, 1.0, false).x == 2) ASSERT_LT(++k, 10);
  EXPECT_EQ(k, 3);
  // Driving toward the next one, 0.3 m a cycle: it is kept until the ban on kSub ends.
  const double ux = -2 / std::hypot(2, 3), uy = 3 / std::hypot(2, 3);
  int banned_for = 0;
  while (g.choose(0.3 * (banned_for + 1) * ux, 0.3 * (banned_for + 1) * uy, kGoal, {kSub, next},
                  1.0, false)
             .x == -2) {
    ASSERT_LT(++banned_for, 20);
  }
  EXPECT_EQ(banned_for, 9);
}

TEST(Guidance, RecoveryGivesUpASubgoalEvenWhileItsEngagementsToggle) {
  GuidanceParams p;
  p.hysteresis = 2;
  p.subgoal_reached = 5;  // within it: each engagement ends after the hysteresis
  p.subgoal_stall = 5;
  Guidance g(Controller::kGpMppiRm, p);
  const Candidate next{-2, 3, 5};
  int k = 0;
  while (g.choose(0, 0, kGoal, {kSub, next}, 0.1, false).x != -2) ASSERT_LT(++k, 30);
  EXPECT_GT(k, 5);  // the cycles toward the goal in between do not count
}

TEST(Guidance, RecoveryEngagesWhenThePlanToTheGoalGoesThroughAnObstacle) {
  Guidance g(Controller::kGpMppiRm, {});
  EXPECT_EQ(g.choose(0, 0, kGoal, {kSub}, 1.2, false).x, 10);  // fast and free: the goal
  EXPECT_EQ(g.choose(0, 0, kGoal, {kSub}, 1.2, true).x, 2);    // fast into a wall: RM
  GuidanceParams p;
  p.engage_on_blocked_plan = false;  // the paper: mu_u alone
  Guidance paper(Controller::kGpMppiRm, p);
  EXPECT_EQ(paper.choose(0, 0, kGoal, {kSub}, 1.2, true).x, 10);
}

}  // namespace
}  // namespace gpmppi::mppi
