// A split deployment across two hosts (docs/ros2.md, Across hosts): two network namespaces that
// this test makes, joined by a veth pair, each with its own /dev/shm (so no shared memory can
// join them); the costmap, perception and planner run in one, the simulated robot in the other,
// over `--transport udp`, and the robot reaches the MU1 goal. And on one such host, a participant
// with Fast DDS's default transports and discovery (as rmw_fastrtps, humble's and jazzy's default,
// makes one) and the stack on its default loopback transport find each other. Needs root (ip
// netns); skipped without it, saying so.
#include "two_hosts.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "process.hpp"

namespace gpmppi {
namespace {

namespace fs = std::filesystem;
using testing::Process;
using testing::TwoHosts;

const std::string kGpmppi = GPMPPI_BIN;
const std::string kWorld = std::string(GPMPPI_SOURCE_DIR) + "/launch_cfg/worlds/maze1.yaml";
constexpr int kDomain = 194;

// One process entry of file on host ns, with a /dev/shm of its own.
std::vector<std::string> on(const std::string& ns, const std::string& file,
                            const std::string& process) {
  return TwoHosts::in(ns, kGpmppi + " launch " + file + " --process " + process +
                              " --transport udp --domain " + std::to_string(kDomain));
}

TEST_F(TwoHosts, TheRobotReachesWithTheStackOnAnotherHostOverUdp) {
  const fs::path dir = testing::test_dir("gpmppi_two_hosts");
  const fs::path file = dir / "two_hosts.yaml";
  std::ofstream(file) << "mode: lockstep\nprocesses:\n"
                      << "  - name: nav\n    components:\n"
                      << "      - {type: costmap, params: {resolution: 0.05, size_cells: 200}}\n"
                      << "      - {type: perception, params: {inducing_points: 400, mode: fixed}}\n"
                      << "      - {type: planner, params: {controller: gp_mppi_rm}}\n"
                      << "  - name: robot\n    components:\n"
                      << "      - type: sim\n        params:\n"
                      << "          world: " << kWorld << "\n"
                      << "          start: [-5, -8, 60deg]\n          goal: [4, 4, 45deg]\n"
                      << "          time_limit: 120\n          stuck_time: 30\n"
                      << "          exit_on_end: true\n";
  Process nav(on(nav_, file.string(), "nav"), (dir / "nav.log").string());
  Process robot(on(robot_, file.string(), "robot"), (dir / "robot.log").string());
  const int status = robot.wait(std::chrono::seconds(300));
  nav.signal(SIGINT);
  nav.wait(std::chrono::seconds(20));
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << robot.log() << nav.log();
  const std::string end = testing::episode_line(robot.log());
  std::printf("robot: %s\n", end.c_str());
  EXPECT_EQ(end.rfind("sim: reached at", 0), 0u) << robot.log() << nav.log();
  EXPECT_NE(end.find("(0 refused)"), std::string::npos) << end;
  fs::remove_all(dir);
}

TEST_F(TwoHosts, ADefaultFastDdsParticipantAndTheLoopbackStackFindEachOther) {
  const fs::path dir = testing::test_dir("gpmppi_default_discovery");
  const std::string demo = std::string(GPMPPI_SOURCE_DIR) + "/launch_cfg/composed.yaml";
  const std::string domain = " --domain " + std::to_string(kDomain + 1);
  // The host has an interface besides lo (its veth), as a robot has, so Fast DDS's defaults
  // announce on it and by multicast; the stack keeps to loopback.
  for (const bool stack_is_default : {true, false}) {
    const std::string tag = stack_is_default ? "stack_publishes" : "default_publishes";
    Process publisher(in(nav_,
                         kGpmppi + " launch " + demo + " --composed --duration 20" + domain +
                             (stack_is_default ? "" : " --transport udp"),
                         false),
                      (dir / (tag + "_launch.log")).string());
    Process echo(in(nav_,
                    kGpmppi + " topic echo /cmd_vel -n 1 --duration 15" + domain +
                        (stack_is_default ? " --transport udp" : ""),
                    false),
                 (dir / (tag + "_echo.log")).string());
    const int status = echo.wait(std::chrono::seconds(30));
    publisher.signal(SIGINT);
    publisher.wait(std::chrono::seconds(20));
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << tag << ": " << echo.log();
    EXPECT_NE(echo.log().find("linear: {x:"), std::string::npos) << tag << ": " << echo.log();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gpmppi
