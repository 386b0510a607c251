#pragma once
// The launch-file format of docs/design.md, Launch files: which components run in which process.

#include <yaml-cpp/yaml.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/component/component.hpp"
#include "runtime/component/registry.hpp"

namespace gpmppi::runtime {

enum class Restart {
  kNever,      ///< a child that exits stays down
  kOnFailure,  ///< restart a child that exits non-zero or is killed by a signal
  kAlways,     ///< restart a child whenever it exits
};

struct ComponentEntry {
  std::string type;
  YAML::Node params;  ///< validated against the type's Params
  int line = 0;
  std::map<std::string, std::string> remap;  ///< topic key -> ROS topic name (Context::remap)
};

struct ProcessEntry {
  std::string name;
  Restart restart = Restart::kOnFailure;
  int max_restarts = 5;  ///< restarts allowed per process before the launcher gives up
  std::vector<ComponentEntry> components;
};

struct LaunchFile {
  std::string path;
  int domain_id = 0;
  Mode mode = Mode::kRealtime;
  /// DDS-Security's keystore (security: {keystore: …}, relative to the file's folder): every
  /// process joins with its enclave (enclave_of_process). Empty: no security.
  std::string keystore;
  std::vector<ProcessEntry> processes;
};

/// Every problem of a launch file, one line each: "<file>:<line>: <key> (<value>) must be …".
class LaunchError : public std::runtime_error {
 public:
  explicit LaunchError(std::vector<std::string> lines);
  const std::vector<std::string>& lines() const { return lines_; }

 private:
  std::vector<std::string> lines_;
};

/// Reads and fully validates a launch file (structure, component types, every params map).
/// Throws LaunchError; nothing may start when it does.
LaunchFile load_launch_file(const std::string& path, const Registry& registry);
/// The same from text (path is used in messages only).
LaunchFile parse_launch_file(const std::string& text, const std::string& path,
                             const Registry& registry);

}  // namespace gpmppi::runtime
