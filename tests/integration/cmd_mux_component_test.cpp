// The command mux over DDS, as a robot would use it: the planner's commands on /cmd_vel_nav reach
// /cmd_vel until teleop speaks, a latched e-stop holds the base at zero, and the diagnostics say
// which input drives.
#include "cmd_mux/cmd_mux_component.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstring>

#include "process.hpp"
#include "runtime/dds/reader.hpp"
#include "runtime/dds/writer.hpp"

namespace gpmppi::cmd_mux {
namespace {

namespace rt = gpmppi::runtime;
using namespace std::chrono_literals;
using geometry_msgs::msg::Twist;

Twist twist(double v) {
  Twist t;
  t.linear().x(v);
  return t;
}

TEST(CmdMuxComponent, TeleopOverridesTheNavigationAndTheEstopHoldsZero) {
  rt::RuntimeOptions o;
  o.domain_id = 196;
  o.name = "mux";
  rt::Runtime runtime(o);
  rt::Writer<Twist> navigation(runtime, {"rt/cmd_vel_nav", rt::QosProfile::kCommand});
  rt::Writer<Twist> teleop(runtime, {"rt/cmd_vel_teleop", rt::QosProfile::kCommand});
  rt::Writer<std_msgs::msg::Bool> estop(runtime, {"rt/e_stop", rt::QosProfile::kLatched});
  rt::Reader<Twist> base(runtime, rt::topics::kCmdVel);
  rt::Reader<gpmppi_msgs::msg::Diagnostics> diagnostics(runtime, rt::topics::kDiagnostics);
  rt::Context context{runtime, rt::Mode::kRealtime, "test", ""};
  CmdMuxComponent::Params p;
  auto mux = CmdMuxComponent::make(context, p);
  ::testing::internal::CaptureStderr();
  mux->start();
  ASSERT_TRUE(navigation.wait_for_readers(1, 10s));
  ASSERT_TRUE(teleop.wait_for_readers(1, 10s));
  ASSERT_TRUE(base.wait_for_writers(1, 10s));
  // Keeps publishing v on an input, as a planner or joystick does, until the base gets want.
  const auto drives = [&](rt::Writer<Twist>& input, double v, double want) {
    return testing::eventually(
        [&] {
          input.write(twist(v));
          double got = -1;
          base.take([&](const Twist& m, const rt::SampleMeta&) { got = m.linear().x(); });
          std::this_thread::sleep_for(20ms);
          return got == want;
        },
        10s);
  };
  float cycle_ms_max = 0;  // the mux's own time per command (it said 0 before it measured)
  const auto state_is = [&](const std::string& want) {
    return testing::eventually(
        [&] {
          std::string state;
          diagnostics.take([&](const gpmppi_msgs::msg::Diagnostics& d, const rt::SampleMeta&) {
            state = reinterpret_cast<const char*>(d.state().data());
            cycle_ms_max = std::max(cycle_ms_max, d.cycle_ms_max());
          });
          return state == want;
        },
        10s);
  };
  EXPECT_TRUE(drives(navigation, 1.0, 1.0));
  EXPECT_TRUE(state_is("navigation"));
  EXPECT_TRUE(drives(teleop, 0.2, 0.2));  // teleop's priority is higher
  EXPECT_TRUE(state_is("teleop"));
  std_msgs::msg::Bool on;
  on.data(true);
  estop.write(on);
  EXPECT_TRUE(drives(teleop, 0.2, 0.0));
  EXPECT_TRUE(state_is("e-stop"));
  // Nobody speaks once the e-stop is released: zero, "none".
  std_msgs::msg::Bool off;
  estop.write(off);
  EXPECT_TRUE(state_is("none"));
  mux->stop();
  EXPECT_GT(cycle_ms_max, 0.0f);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("cmd_mux: navigation -> teleop"), std::string::npos) << err;
  EXPECT_NE(err.find("cmd_mux: teleop -> e-stop"), std::string::npos) << err;
}

TEST(CmdMuxComponent, AnInputsParamsAreFlatKeysNamedAfterIt) {
  CmdMuxComponent::Params p;
  EXPECT_TRUE(rt::parse_params(YAML::Load("teleop_priority: 5\n"), "cmd_mux", p).empty());
  EXPECT_EQ(p.teleop.priority, 5);
  EXPECT_EQ(p.navigation.priority, 10);
  const auto errors = rt::parse_params(YAML::Load("teleop_timeout: 0\n"), "cmd_mux", p);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].message, "cmd_mux.teleop_timeout (0) must be in (0, 60]");
}

}  // namespace
}  // namespace gpmppi::cmd_mux
