#pragma once
// The command mux in front of the base (core/cmd_mux, docs/ros2.md, Command mux):
// geometry_msgs/Twist on the navigation and teleop inputs, a latched std_msgs/Bool e-stop, the
// winner on /cmd_vel, and which input that is on rt/gpmppi/diagnostics (state: navigation, teleop,
// none or e-stop).

#include <memory>
#include <string>
#include <vector>

#include "cmd_mux/command_mux.hpp"
#include "runtime/component/component.hpp"
#include "runtime/component/params.hpp"

namespace gpmppi::cmd_mux {

struct CmdMuxComponent {
  struct Params {
    InputParams navigation{10, 0.5};  ///< the planner (remap its cmd_vel to this input)
    InputParams teleop{100, 0.5};     ///< a joystick or keyboard: over the planner
    /// Realtime: commands to the base per second (zero once every input is silent). Lockstep:
    /// one for each input command, as the sim waits for one per tick.
    double rate_hz = 30;

    template <class V>
    void visit(V& v) {
      using namespace config;
      v("navigation_priority", navigation.priority);
      v("navigation_timeout", navigation.timeout, in_above(0, 60, "s"));
      v("teleop_priority", teleop.priority);
      v("teleop_timeout", teleop.timeout, in_above(0, 60, "s"));
      v("rate_hz", rate_hz, in(1, 1000, "Hz"));
    }
    std::vector<std::string> validate() const;
  };

  /// navigation (/cmd_vel_nav), teleop (/cmd_vel_teleop), estop (/e_stop), cmd_vel (/cmd_vel).
  static const runtime::TopicKeys& topics();
  /// The component, not started.
  static runtime::ComponentPtr make(runtime::Context& context, const Params& params);
};

}  // namespace gpmppi::cmd_mux
