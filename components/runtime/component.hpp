#pragma once
// The shape every component has (docs/design.md, Launch files): built from (context, validated
// params), start() and stop(), its own worker thread, no main.

#include <stdexcept>
#include <string>

#include "runtime.hpp"

namespace gpmppi::runtime {

enum class Mode {
  kRealtime,  ///< own timers, wall-clock time, latest inputs
  kLockstep,  ///< the sim owns time; every output waits for the inputs of its tick
};

/// Parses "realtime" or "lockstep"; throws std::invalid_argument otherwise.
Mode parse_mode(const std::string& name);
const char* to_string(Mode mode);

struct Context {
  Runtime& runtime;
  Mode mode = Mode::kRealtime;
  std::string process;   ///< name of the launch-file process entry
  std::string base_dir;  ///< folder of the launch file: relative paths in params start here
};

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

}  // namespace gpmppi::runtime
