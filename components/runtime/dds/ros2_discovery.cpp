#include "runtime/dds/ros2_discovery.hpp"

#include <arpa/inet.h>
#include <netdb.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace gpmppi::runtime {

namespace {

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

}  // namespace

Ros2Discovery read_ros2_discovery() {
  return read_ros2_discovery([](const char* name) -> const char* { return std::getenv(name); });
}

Ros2Discovery read_ros2_discovery(const std::function<const char*(const char*)>& env) {
  auto value = [&](const char* name) {
    const char* v = env(name);
    return v == nullptr ? std::string() : trimmed(v);
  };
  Ros2Discovery d;
  // Humble's switch, deprecated in Jazzy but still obeyed there: it wins over the other two.
  if (value("ROS_LOCALHOST_ONLY") == "1") {
    d.range = DiscoveryRange::kLocalhost;
    if (!value("ROS_STATIC_PEERS").empty()) {
      d.warnings.push_back("ROS_STATIC_PEERS is ignored while ROS_LOCALHOST_ONLY=1");
    }
    return d;
  }
  const std::string range = value("ROS_AUTOMATIC_DISCOVERY_RANGE");
  if (range.empty() || range == "SUBNET") {
    d.range = DiscoveryRange::kSubnet;
  } else if (range == "LOCALHOST") {
    d.range = DiscoveryRange::kLocalhost;
  } else if (range == "OFF") {
    d.range = DiscoveryRange::kOff;
  } else if (range == "SYSTEM_DEFAULT") {
    d.range = DiscoveryRange::kSystemDefault;
  } else {
    // rcl's rule: an unknown value keeps discovery on the host.
    d.range = DiscoveryRange::kLocalhost;
    d.warnings.push_back("ROS_AUTOMATIC_DISCOVERY_RANGE=" + range +
                         " is not OFF, LOCALHOST, SUBNET or SYSTEM_DEFAULT: LOCALHOST");
  }
  const std::string peers = value("ROS_STATIC_PEERS");
  if (d.range == DiscoveryRange::kOff || d.range == DiscoveryRange::kSystemDefault) {
    if (!peers.empty()) {
      d.warnings.push_back("ROS_STATIC_PEERS is ignored with ROS_AUTOMATIC_DISCOVERY_RANGE=" +
                           std::string(to_string(d.range)));
    }
    return d;
  }
  for (std::size_t at = 0; at <= peers.size();) {
    const std::size_t end = std::min(peers.find(';', at), peers.size());
    const std::string peer = trimmed(peers.substr(at, end - at));
    if (!peer.empty()) d.static_peers.push_back(peer);
    at = end + 1;
  }
  return d;
}

std::vector<std::string> peer_addresses(const Ros2Discovery& discovery) {
  std::vector<std::string> out;
  for (const std::string& peer : discovery.static_peers) {
    addrinfo hints{};
    hints.ai_family = AF_INET;
    addrinfo* found = nullptr;
    if (getaddrinfo(peer.c_str(), nullptr, &hints, &found) != 0 || found == nullptr) {
      throw std::invalid_argument("ROS_STATIC_PEERS: " + peer +
                                  " is no IPv4 address or host name " + "that resolves");
    }
    char text[INET_ADDRSTRLEN] = {};
    inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(found->ai_addr)->sin_addr, text,
              sizeof text);
    freeaddrinfo(found);
    out.emplace_back(text);
  }
  return out;
}

const char* to_string(DiscoveryRange range) {
  switch (range) {
    case DiscoveryRange::kOff:
      return "OFF";
    case DiscoveryRange::kLocalhost:
      return "LOCALHOST";
    case DiscoveryRange::kSubnet:
      return "SUBNET";
    case DiscoveryRange::kSystemDefault:
      return "SYSTEM_DEFAULT";
  }
  return "?";
}

std::string describe(const Ros2Discovery& d) {
  std::string out = to_string(d.range);
  for (std::size_t i = 0; i < d.static_peers.size(); ++i) {
    out += (i == 0 ? ", static peers " : " ") + d.static_peers[i];
  }
  return out;
}

}  // namespace gpmppi::runtime
