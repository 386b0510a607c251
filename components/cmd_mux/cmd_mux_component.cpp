#include "cmd_mux/cmd_mux_component.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "runtime/component/diagnostics.hpp"
#include "runtime/component/log.hpp"
#include "runtime/component/worker_component.hpp"
#include "runtime/dds/reader.hpp"
#include "runtime/dds/writer.hpp"

namespace gpmppi::cmd_mux {

namespace rt = gpmppi::runtime;
using Clock = std::chrono::steady_clock;
using geometry_msgs::msg::Twist;

std::vector<std::string> CmdMuxComponent::Params::validate() const {
  return config::range_violations(*this, "cmd_mux");
}

const rt::TopicKeys& CmdMuxComponent::topics() {
  static const rt::TopicKeys topics{{"navigation", "/cmd_vel_nav"},
                                    {"teleop", "/cmd_vel_teleop"},
                                    {"estop", "/e_stop"},
                                    {"cmd_vel", "/cmd_vel"}};
  return topics;
}

namespace {

struct CmdMux final : rt::WorkerComponent {
  CmdMux(rt::Context& c, const CmdMuxComponent::Params& p)
      // Diagnostics' cycles: commands to the base; rejected: non-finite input commands
      : WorkerComponent(c, "cmd_mux"),
        params_(p),
        mux({{"navigation", p.navigation}, {"teleop", p.teleop}}),
        navigation(c.runtime,
                   {c.topic("navigation", CmdMuxComponent::topics()), rt::QosProfile::kCommand},
                   worker_.waker()),
        teleop(c.runtime, {c.topic("teleop", CmdMuxComponent::topics()), rt::QosProfile::kCommand},
               worker_.waker()),
        // Transient-local, so that a mux started after the e-stop was pressed still holds it.
        estop(c.runtime, {c.topic("estop", CmdMuxComponent::topics()), rt::QosProfile::kLatched},
              worker_.waker()),
        cmd(c.runtime, {c.topic("cmd_vel", CmdMuxComponent::topics()), rt::QosProfile::kCommand}) {}

  void run() override;

  double now() const { return std::chrono::duration<double>(Clock::now() - t0).count(); }
  std::string state() const {
    if (mux.estop()) return "e-stop";
    return mux.active() ? mux.inputs()[*mux.active()].name : "none";
  }
  // Writes c; the cycle it counts runs from the wake-up that took its inputs (started).
  void write(const Command& c, Clock::time_point started) {
    Twist t;
    t.linear().x(c.v);
    t.angular().z(c.omega);
    cmd.write(t);
    report().stats.add_cycle(
        std::chrono::duration<double, std::milli>(Clock::now() - started).count());
  }

  const CmdMuxComponent::Params params_;
  CommandMux mux;
  rt::Reader<Twist> navigation, teleop;
  rt::Reader<std_msgs::msg::Bool> estop;
  rt::Writer<Twist> cmd;
  Clock::time_point t0 = Clock::now();
  std::string said = "none";
  rt::Log log{"cmd_mux"};
};
}  // namespace

rt::ComponentPtr CmdMuxComponent::make(rt::Context& context, const Params& params) {
  return rt::make_component<CmdMux>(context, params);
}

void CmdMux::run() {
  const auto period = rt::to_duration(1.0 / params_.rate_hz);
  // Lockstep wakes on its inputs; the timeout only keeps the reports going without them.
  constexpr auto kIdle = std::chrono::milliseconds(200);
  auto next = Clock::now() + period;
  const auto wake_at = [&] {
    const auto idle = Clock::now() + kIdle;
    return lockstep() ? idle : std::min(next, idle);
  };
  while (worker_.wait_until(wake_at())) {
    const auto woke = Clock::now();
    bool commanded = false;
    estop.take(
        [&](const std_msgs::msg::Bool& m, const rt::SampleMeta&) { mux.set_estop(m.data()); });
    const auto take = [&](rt::Reader<Twist>& reader, std::size_t input) {
      reader.take([&](const Twist& m, const rt::SampleMeta&) {
        if (mux.command(input, {m.linear().x(), m.angular().z()}, now())) {
          commanded = true;
        } else {
          ++report().stats.rejected;
          log("input", mux.inputs()[input].name + ": a non-finite command; ignored");
        }
      });
    };
    take(navigation, 0);
    take(teleop, 1);
    const auto at = Clock::now();
    if (lockstep() ? commanded : at >= next) {
      write(mux.output(now()), woke);
      while (next <= at) next += period;
    }
    if (const std::string current = state(); current != said) {
      log.say("%s -> %s", said.c_str(), current.c_str());
      said = current;
    }
    report().tick(rt::wall_ns(), said);
  }
}

}  // namespace gpmppi::cmd_mux
