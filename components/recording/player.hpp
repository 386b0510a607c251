#pragma once
// Publishes the messages of an MCAP recording on the stack's topics, typed, from the CDR bytes the
// file holds. Either with the recorded timing (the caller paces each message), or in lockstep
// with a running stack: the player stands in for the sim, publishing each tick's Clock, Odometry
// and PointCloud (and the Goal first) and waiting for the planner's rt/cmd_vel before the next
// tick, so that a replay gives the stack exactly the inputs of the recording, in order.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mcap/reader.hpp"
#include "runtime/component/log.hpp"
#include "runtime/dds/runtime.hpp"

namespace gpmppi::recording {

class Player {
 public:
  /// topics: the MCAP topics to publish (empty: every one the file has that the stack knows).
  /// Throws std::runtime_error or mcap::Error when the file cannot be read.
  Player(runtime::Runtime& runtime, const std::string& file, std::vector<std::string> topics);
  ~Player();

  mcap::Reader& reader() { return *reader_; }
  /// File topics that are not topics of the stack (not published).
  const std::vector<std::string>& unknown_topics() const { return unknown_; }

  /// Publishes every selected message from log time `start` on. Before each, pace(channel,
  /// message) is called and may wait; returning false stops. Returns the messages published.
  std::uint64_t play(
      std::uint64_t start,
      const std::function<bool(const mcap::Channel&, const mcap::MessageView&)>& pace);

  /// Lockstep: the recording's Goal, then tick by tick its Clock, Odometry and PointCloud, each
  /// tick answered by one rt/cmd_vel before the next; after_tick(tick) runs once the answer is
  /// in (return false to stop). Returns the ticks played; stops early, with a message on stderr,
  /// when no command comes within deadline.
  std::uint64_t play_lockstep(std::chrono::duration<double> deadline,
                              const std::function<bool(std::uint64_t tick)>& after_tick);

  struct Outlet;  // one typed writer per topic

 private:
  runtime::Runtime& runtime_;
  std::unique_ptr<mcap::Reader> reader_;
  std::vector<std::string> unknown_;
  std::vector<std::pair<std::string, std::unique_ptr<Outlet>>> outlets_;  // by MCAP topic
  Outlet* tf_reader_ = nullptr;  // the one that sees /tf (the cloud's), if any
  runtime::Log log_{"play"};
  Outlet* outlet(const std::string& topic);
};

}  // namespace gpmppi::recording
