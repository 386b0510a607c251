#pragma once
// What goes to the base when several sources command it (as twist_mux does): each input has a
// priority and a time-out; the newest command of the highest-priority input heard within its
// time-out wins, and a latched e-stop overrides them all with zero.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gpmppi::cmd_mux {

struct InputParams {
  int priority = 0;      ///< the higher wins
  double timeout = 0.5;  ///< an input is silent once its last command is this old [s]
};

struct Command {
  double v = 0, omega = 0;  ///< [m/s], [rad/s]
};

class CommandMux {
 public:
  struct Input {
    std::string name;
    InputParams params;
  };
  explicit CommandMux(std::vector<Input> inputs);

  /// A command on input i at time t [s, any monotonic clock]. False (and not taken) for a
  /// non-finite command.
  bool command(std::size_t i, const Command& c, double t);
  void set_estop(bool on) { estop_ = on; }

  /// What the base gets at t: zero while the e-stop is on or no input is heard.
  Command output(double t);
  /// The input output() last took; nothing for none (or the e-stop).
  std::optional<std::size_t> active() const { return active_; }
  bool estop() const { return estop_; }
  /// Times output() took another input (or none) than the time before.
  std::uint64_t switches() const { return switches_; }
  const std::vector<Input>& inputs() const { return inputs_; }

 private:
  struct Last {
    Command command;
    double t = 0;
    bool heard = false;
  };
  std::vector<Input> inputs_;
  std::vector<Last> last_;
  bool estop_ = false;
  std::optional<std::size_t> active_;
  std::uint64_t switches_ = 0;
};

}  // namespace gpmppi::cmd_mux
