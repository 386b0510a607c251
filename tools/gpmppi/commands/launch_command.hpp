#pragma once
// `gpmppi launch`: runs a launch file composed (one process) or split (one child per entry).

#include <optional>
#include <string>

namespace gpmppi::tools {

struct LaunchOptions {
  std::string file;
  bool composed = false;               ///< everything in this process
  std::optional<int> domain;           ///< overrides GPMPPI_DOMAIN_ID and the file
  std::optional<std::string> process;  ///< run only this entry (how the launcher starts children)
  std::string transport = "ros2";      ///< ros2, loopback, loopback-udp or udp
  double duration = 0;                 ///< stop after this many seconds; 0 = until SIGINT/SIGTERM
  std::optional<std::string> mode;     ///< realtime or lockstep: overrides the file
};

/// Returns the process exit status: 0 clean shutdown, 1 a component or child failed, 2 bad input.
int launch(const LaunchOptions& options);

}  // namespace gpmppi::tools
