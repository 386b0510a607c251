// Discovery as ROS 2 nodes do it (docs/ros2.md, Discovery): a Cyclone DDS program on Cyclone's
// default configuration (no CYCLONEDDS_URI), as rmw_cyclonedds makes one, finds the stack on its
// defaults (no --transport, no ROS_* variable) on the same host and across a veth pair; with
// ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST the other host does not find it; ROS_STATIC_PEERS joins
// two LOCALHOST hosts. The hosts are network namespaces the test makes
// (tests/support/two_hosts.hpp), so no packet leaves this machine.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "process.hpp"
#include "two_hosts.hpp"

namespace gpmppi {
namespace {

namespace fs = std::filesystem;
using testing::Process;
using testing::TwoHosts;

const std::string kGpmppi = GPMPPI_BIN;
const std::string kDemo = std::string(GPMPPI_SOURCE_DIR) + "/launch_cfg/composed.yaml";
constexpr int kDomain = 190;

// The demo stack (clouds on /gpmppi/points, commands on /cmd_vel) on host ns with the ROS 2
// variables given, and none else (the test process keeps its own children on this host).
Process stack_on(const std::string& ns, const std::string& ros_env, const fs::path& log) {
  return Process(TwoHosts::in(ns, "env -u ROS_AUTOMATIC_DISCOVERY_RANGE " + ros_env + " " +
                                      kGpmppi + " launch " + kDemo + " --composed --duration 45" +
                                      " --domain " + std::to_string(kDomain)),
                 log.string());
}

// Cyclone's subscriber takes one cloud and one command within 30 s, or exits 1.
Process cyclone_on(const std::string& ns, const fs::path& log) {
  return Process(TwoHosts::in(ns, "env -u CYCLONEDDS_URI " + std::string(CYCLONE_SUBSCRIBER) + " " +
                                      std::to_string(kDomain)),
                 log.string());
}

TEST_F(TwoHosts, ACycloneProgramOnItsDefaultsFindsTheStackOnItsDefaults) {
  const fs::path dir = testing::test_dir("gpmppi_cyclone_discovery");
  for (const bool across : {false, true}) {
    const std::string tag = across ? "across" : "same_host";
    Process stack = stack_on(nav_, "", dir / (tag + "_stack.log"));
    Process cyclone = cyclone_on(across ? robot_ : nav_, dir / (tag + "_cyclone.log"));
    const int status = cyclone.wait(std::chrono::seconds(60));
    stack.signal(SIGINT);
    stack.wait(std::chrono::seconds(20));
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << tag << ": " << cyclone.log();
    EXPECT_NE(cyclone.log().find("cloud seq="), std::string::npos) << tag << ": " << cyclone.log();
    EXPECT_NE(cyclone.log().find("twist linear="), std::string::npos) << tag;
    EXPECT_NE(stack.log().find("discovery: SUBNET"), std::string::npos) << stack.log();
  }
  fs::remove_all(dir);
}

TEST_F(TwoHosts, LocalhostKeepsTheStackFromTheOtherHost) {
  const fs::path dir = testing::test_dir("gpmppi_cyclone_localhost");
  Process stack = stack_on(nav_, "ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST", dir / "stack.log");
  Process cyclone = cyclone_on(robot_, dir / "cyclone.log");
  const int status = cyclone.wait(std::chrono::seconds(60));
  stack.signal(SIGINT);
  stack.wait(std::chrono::seconds(20));
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << cyclone.log();
  EXPECT_EQ(cyclone.log().find("cloud seq="), std::string::npos) << cyclone.log();
  EXPECT_NE(stack.log().find("discovery: LOCALHOST"), std::string::npos) << stack.log();
  fs::remove_all(dir);
}

TEST_F(TwoHosts, StaticPeersJoinTwoLocalhostHosts) {
  const fs::path dir = testing::test_dir("gpmppi_static_peers");
  Process stack =
      stack_on(nav_, "ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST ROS_STATIC_PEERS=10.231.0.1",
               dir / "stack.log");
  Process echo(TwoHosts::in(robot_,
                            "env ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST "
                            "ROS_STATIC_PEERS=10.231.0.2 " +
                                kGpmppi + " topic echo /cmd_vel -n 1 --duration 30" + " --domain " +
                                std::to_string(kDomain)),
               (dir / "echo.log").string());
  const int status = echo.wait(std::chrono::seconds(45));
  stack.signal(SIGINT);
  stack.wait(std::chrono::seconds(20));
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << echo.log();
  EXPECT_NE(echo.log().find("linear: {x:"), std::string::npos) << echo.log();
  EXPECT_NE(stack.log().find("static peers 10.231.0.1"), std::string::npos) << stack.log();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gpmppi
