#pragma once
// The shape every component has (docs/design.md, Components): built from (context, validated
// params), start() and stop(), its own worker thread, no main.

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "runtime/dds/runtime.hpp"

namespace gpmppi::runtime {

enum class Mode {
  kRealtime,  ///< own timers, wall-clock time, latest inputs
  kLockstep,  ///< the sim owns time; every output waits for the inputs of its tick
};

/// Parses "realtime" or "lockstep"; throws std::invalid_argument otherwise.
Mode parse_mode(const std::string& name);
const char* to_string(Mode mode);

/// A component's remappable topics: (key, default ROS topic name), as its static topics() lists
/// them.
using TopicKeys = std::vector<std::pair<std::string, std::string>>;

/// The DDS name of the topic key of a component: its remap (Context::remap), else its default
/// from topics; ROS names map to DDS names as ROS 2 does ("/odom" -> "rt/odom"). Throws
/// std::invalid_argument for a key that topics does not list.
std::string topic_name(const std::map<std::string, std::string>& remap, const std::string& key,
                       const TopicKeys& topics);

struct Context {
  Runtime& runtime;
  Mode mode = Mode::kRealtime;
  std::string process;   ///< name of the launch-file process entry
  std::string base_dir;  ///< folder of the launch file: relative paths in params start here
  /// The component's entry's remap: topic key -> ROS topic name ("/velodyne_points").
  std::map<std::string, std::string> remap = {};

  /// The DDS name of a topic key of the component under this entry's remap (topic_name).
  std::string topic(const std::string& key, const TopicKeys& topics) const {
    return topic_name(remap, key, topics);
  }
};

using Endpoints = std::vector<Endpoint>;

/// Thrown by a component's constructor when its configuration cannot be used (a missing world
/// file, say): the launcher reports it and exits with status 2, and does not restart the process.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Component {
 public:
  virtual ~Component() = default;
  /// Starts the worker thread. Throws on start-up failure.
  virtual void start() = 0;
  /// Stops and joins the worker thread; safe to call twice.
  virtual void stop() = 0;
  /// Asks the component to write what it keeps to the files its params name (SIGUSR1 to the
  /// process); it does so on its own thread, soon. Most components keep nothing to write.
  virtual void save() {}
};

/// Deletes a component once stopped: a derived class's members go before its base's, and its
/// thread may be using them.
struct StopThenDelete {
  void operator()(Component* c) const {
    c->stop();
    delete c;
  }
};
using ComponentPtr = std::unique_ptr<Component, StopThenDelete>;

/// A component of type C built from args, not started.
template <class C, class... Args>
ComponentPtr make_component(Args&&... args) {
  return ComponentPtr(new C(std::forward<Args>(args)...));
}

}  // namespace gpmppi::runtime
