#include "runtime/dds/ros2_discovery.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace gpmppi::runtime {
namespace {

Ros2Discovery read(const std::map<std::string, std::string>& vars) {
  return read_ros2_discovery([&](const char* name) -> const char* {
    const auto it = vars.find(name);
    return it == vars.end() ? nullptr : it->second.c_str();
  });
}

TEST(Ros2Discovery, SubnetUnlessTold) {
  EXPECT_EQ(read({}).range, DiscoveryRange::kSubnet);
  EXPECT_EQ(read({{"ROS_AUTOMATIC_DISCOVERY_RANGE", ""}}).range, DiscoveryRange::kSubnet);
  EXPECT_EQ(read({{"ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST"}}).range,
            DiscoveryRange::kLocalhost);
  EXPECT_EQ(read({{"ROS_AUTOMATIC_DISCOVERY_RANGE", "OFF"}}).range, DiscoveryRange::kOff);
  EXPECT_EQ(read({{"ROS_AUTOMATIC_DISCOVERY_RANGE", "SYSTEM_DEFAULT"}}).range,
            DiscoveryRange::kSystemDefault);
  EXPECT_TRUE(read({{"ROS_AUTOMATIC_DISCOVERY_RANGE", "SUBNET"}}).warnings.empty());
}

TEST(Ros2Discovery, AnUnknownRangeKeepsToTheHostAndSaysSo) {
  const Ros2Discovery d = read({{"ROS_AUTOMATIC_DISCOVERY_RANGE", "subnet"}});
  EXPECT_EQ(d.range, DiscoveryRange::kLocalhost);
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_NE(d.warnings[0].find("subnet"), std::string::npos);
}

TEST(Ros2Discovery, StaticPeersAreSemicolonSeparated) {
  const Ros2Discovery d = read({{"ROS_STATIC_PEERS", " 10.0.0.2;;localhost ; "}});
  EXPECT_EQ(d.static_peers, (std::vector<std::string>{"10.0.0.2", "localhost"}));
  EXPECT_EQ(peer_addresses(d), (std::vector<std::string>{"10.0.0.2", "127.0.0.1"}));
  EXPECT_EQ(describe(d), "SUBNET, static peers 10.0.0.2 localhost");
}

TEST(Ros2Discovery, LocalhostOnlyWinsAndDropsThePeers) {
  const Ros2Discovery d = read({{"ROS_LOCALHOST_ONLY", "1"},
                                {"ROS_AUTOMATIC_DISCOVERY_RANGE", "SUBNET"},
                                {"ROS_STATIC_PEERS", "10.0.0.2"}});
  EXPECT_EQ(d.range, DiscoveryRange::kLocalhost);
  EXPECT_TRUE(d.static_peers.empty());
  EXPECT_EQ(d.warnings.size(), 1u);
  EXPECT_EQ(read({{"ROS_LOCALHOST_ONLY", "0"}}).range, DiscoveryRange::kSubnet);
}

TEST(Ros2Discovery, NoPeersWhenDiscoveryIsOff) {
  const Ros2Discovery d =
      read({{"ROS_AUTOMATIC_DISCOVERY_RANGE", "OFF"}, {"ROS_STATIC_PEERS", "10.0.0.2"}});
  EXPECT_EQ(d.range, DiscoveryRange::kOff);
  EXPECT_TRUE(d.static_peers.empty());
  EXPECT_EQ(d.warnings.size(), 1u);
}

}  // namespace
}  // namespace gpmppi::runtime
