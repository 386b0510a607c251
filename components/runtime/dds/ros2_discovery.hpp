#pragma once
// How far discovery reaches when the stack follows ROS 2's conventions (--transport ros2, the
// default of `gpmppi launch` and the tools beside it): ROS_AUTOMATIC_DISCOVERY_RANGE,
// ROS_STATIC_PEERS and ROS_LOCALHOST_ONLY, read as ROS 2 Jazzy's rcl reads them (docs/ros2.md).

#include <functional>
#include <string>
#include <vector>

namespace gpmppi::runtime {

enum class DiscoveryRange {
  kOff,            ///< no other process (participants in this one still meet)
  kLocalhost,      ///< this host: shared memory and 127.0.0.1, plus the static peers
  kSubnet,         ///< multicast on every interface, plus the static peers (ROS 2's default)
  kSystemDefault,  ///< Fast DDS's own defaults or XML profile, untouched
};

struct Ros2Discovery {
  DiscoveryRange range = DiscoveryRange::kSubnet;
  std::vector<std::string> static_peers;  ///< host names or IPv4 addresses
  std::vector<std::string> warnings;      ///< values read and not used, and why
};

/// Reads the three variables from the environment, or through env (a test's).
Ros2Discovery read_ros2_discovery();
Ros2Discovery read_ros2_discovery(const std::function<const char*(const char*)>& env);

/// The static peers' IPv4 addresses, host names resolved; throws std::invalid_argument naming
/// the first that does not resolve.
std::vector<std::string> peer_addresses(const Ros2Discovery& discovery);

const char* to_string(DiscoveryRange range);
/// "SUBNET, static peers 10.0.0.2" and the like, for the launch's first lines.
std::string describe(const Ros2Discovery& discovery);

}  // namespace gpmppi::runtime
