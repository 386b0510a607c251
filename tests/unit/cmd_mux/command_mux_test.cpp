#include "cmd_mux/command_mux.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gpmppi::cmd_mux {
namespace {

CommandMux teleop_over_navigation() {
  return CommandMux({{"navigation", {10, 0.5}}, {"teleop", {100, 0.5}}});
}

TEST(CommandMux, TheHighestPriorityInputHeardWithinItsTimeoutWins) {
  CommandMux mux = teleop_over_navigation();
  EXPECT_EQ(mux.output(0).v, 0);  // nothing heard yet
  EXPECT_FALSE(mux.active());
  mux.command(0, {1.0, 0.1}, 0.0);
  EXPECT_EQ(mux.output(0.1).v, 1.0);
  EXPECT_EQ(mux.active(), 0u);
  mux.command(1, {0.2, -0.5}, 0.2);  // teleop takes over
  mux.command(0, {1.0, 0.1}, 0.3);
  EXPECT_EQ(mux.output(0.3).omega, -0.5);
  EXPECT_EQ(mux.active(), 1u);
  mux.command(0, {1.1, 0.0}, 0.7);
  EXPECT_EQ(mux.output(0.7).omega, -0.5);  // teleop 0.5 s old: still heard
  EXPECT_EQ(mux.output(0.71).v, 1.1);      // silent: navigation again
  EXPECT_EQ(mux.output(1.3).v, 0.0);       // both silent: zero
  EXPECT_FALSE(mux.active());
  EXPECT_EQ(mux.switches(), 4u);  // navigation, teleop, navigation, none
}

TEST(CommandMux, TheEstopHoldsZeroUntilReleased) {
  CommandMux mux = teleop_over_navigation();
  mux.command(1, {0.5, 0.5}, 0.0);
  mux.set_estop(true);
  EXPECT_EQ(mux.output(0.1).v, 0);
  EXPECT_EQ(mux.output(0.1).omega, 0);
  EXPECT_FALSE(mux.active());
  EXPECT_TRUE(mux.estop());
  mux.set_estop(false);
  EXPECT_EQ(mux.output(0.2).v, 0.5);
}

TEST(CommandMux, ANonFiniteCommandIsNotTaken) {
  CommandMux mux = teleop_over_navigation();
  mux.command(0, {0.3, 0}, 0.0);
  EXPECT_FALSE(mux.command(1, {NAN, 0}, 0.1));
  EXPECT_FALSE(mux.command(1, {0, INFINITY}, 0.1));
  EXPECT_FALSE(mux.command(2, {0, 0}, 0.1));  // no such input
  EXPECT_EQ(mux.output(0.1).v, 0.3);
}

}  // namespace
}  // namespace gpmppi::cmd_mux
