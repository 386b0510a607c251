#include "cmd_mux/command_mux.hpp"

#include <cmath>

namespace gpmppi::cmd_mux {

CommandMux::CommandMux(std::vector<Input> inputs)
    : inputs_(std::move(inputs)), last_(inputs_.size()) {}

bool CommandMux::command(std::size_t i, const Command& c, double t) {
  if (i >= last_.size() || !std::isfinite(c.v) || !std::isfinite(c.omega)) return false;
  last_[i] = {c, t, true};
  return true;
}

Command CommandMux::output(double t) {
  std::optional<std::size_t> best;
  if (!estop_) {
    for (std::size_t i = 0; i < inputs_.size(); ++i) {
      const bool heard = last_[i].heard && t - last_[i].t <= inputs_[i].params.timeout;
      if (heard && (!best || inputs_[i].params.priority > inputs_[*best].params.priority)) {
        best = i;
      }
    }
  }
  if (best != active_) ++switches_;
  active_ = best;
  return best ? last_[*best].command : Command{};
}

}  // namespace gpmppi::cmd_mux
