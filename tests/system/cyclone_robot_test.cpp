// A ROS 2 robot with no gpmppi code on its side (docs/ros2.md): a Cyclone DDS program stands in
// for the robot's drivers. It turns the simulator's data into sensor_msgs/PointCloud2,
// nav_msgs/Odometry, /tf, /tf_static and a geometry_msgs/PoseStamped goal, and forwards the
// geometry_msgs/Twist it receives on /cmd_vel to the simulated base. The stack (ros2_bridge,
// costmap, perception, planner) sees only those standard topics, in realtime, both sides on their
// default discovery (in a network namespace the test makes, so no packet leaves this machine),
// and drives the base to the MU1 goal; the robot reads the OccupancyGrid and Path the stack sends
// back and the test checks their values. Needs root (ip netns); skipped without it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "process.hpp"
#include "two_hosts.hpp"

namespace gpmppi {
namespace {

namespace fs = std::filesystem;
using testing::Process;
using testing::TwoHosts;

constexpr int kDomain = 197;

// "key=value key=value ..." of the robot's summary line.
std::map<std::string, std::string> fields_of(const std::string& log) {
  std::map<std::string, std::string> out;
  const auto at = log.rfind("robot: ");
  if (at == std::string::npos) return out;
  std::istringstream in(log.substr(at + 7, log.find('\n', at) - at - 7));
  for (std::string word; in >> word;) {
    if (const auto eq = word.find('='); eq != std::string::npos) {
      out[word.substr(0, eq)] = word.substr(eq + 1);
    }
  }
  return out;
}

std::pair<double, double> pair_of(const std::string& s) {
  const auto comma = s.find(',');
  return {std::atof(s.substr(0, comma).c_str()), std::atof(s.substr(comma + 1).c_str())};
}

TEST_F(TwoHosts, AStandardRobotOnCyclonesDefaultsDrivesTheSimulatedBaseToTheGoal) {
  const fs::path dir = testing::test_dir("gpmppi_cyclone_robot");
  const fs::path file = dir / "robot.yaml";
  // The simulator publishes under /sim/* only, as Gazebo would before its ROS plugins; the
  // bridge's mount params are zero, so only /tf_static places the LiDAR right.
  std::ofstream(file)
      << "mode: realtime\nprocesses:\n"
      << "  - name: sim\n    components:\n"
      << "      - type: sim\n        params:\n"
      << "          world: " << GPMPPI_SOURCE_DIR << "/launch_cfg/worlds/maze1.yaml\n"
      << "          start: [-5, -8, 60deg]\n          goal: [4, 4, 45deg]\n"
      << "          time_limit: 120\n          stuck_time: 30\n"
      << "          exit_on_end: true\n"
      << "        remap: {clock: /sim/clock, odom: /sim/odom, points: /sim/points,"
      << " goal: /sim/goal, cmd_vel: /sim/cmd_vel}\n"
      << "  - name: nav\n    components:\n"
      << "      - type: ros2_bridge\n"
      << "        params: {frame_id: odom, sensor_x: 0, sensor_y: 0, sensor_z: 0, sensor_yaw: 0}\n"
      << "      - {type: costmap, params: {resolution: 0.05, size_cells: 200}}\n"
      << "      - {type: perception, params: {inducing_points: 400, mode: fixed}}\n"
      << "      - {type: planner, params: {controller: gp_mppi_rm}}\n";

  // Both on their defaults, on a host of their own with an interface besides lo, as a robot has:
  // Cyclone without CYCLONEDDS_URI, the stack without --transport or a ROS_* variable.
  Process robot(in(nav_, "env -u CYCLONEDDS_URI " + std::string(CYCLONE_ROBOT) + " " +
                             std::to_string(kDomain) + " 0.385"),
                (dir / "robot.log").string());
  ASSERT_TRUE(testing::eventually([&] { return robot.log().find("ready") != std::string::npos; },
                                  std::chrono::seconds(20)))
      << robot.log();
  Process stack(in(nav_, "env -u ROS_AUTOMATIC_DISCOVERY_RANGE " + std::string(GPMPPI_BIN) +
                             " launch " + file.string() + " --domain " + std::to_string(kDomain)),
                (dir / "stack.log").string());
  const int status = stack.wait(std::chrono::seconds(300));
  robot.signal(SIGTERM);
  robot.wait(std::chrono::seconds(20));
  const std::string logs = "robot:\n" + robot.log() + "stack:\n" + stack.log();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << logs;
  const std::string end = testing::episode_line(stack.log());
  std::printf("%s\n", end.c_str());
  EXPECT_EQ(end.rfind("sim: reached at", 0), 0u) << logs;
  EXPECT_NE(end.find("(0 refused)"), std::string::npos) << end;
  // The mount came from /tf_static, not from the params.
  EXPECT_NE(stack.log().find("tf_static base_link <- velodyne: (0.000, 0.000, 0.385) m"),
            std::string::npos)
      << logs;

  auto f = fields_of(robot.log());
  ASSERT_FALSE(f.empty()) << logs;
  std::printf("%s", robot.log().substr(robot.log().rfind("robot: ")).c_str());
  EXPECT_EQ(f["goal_sent"], "1");
  EXPECT_GT(std::stoul(f["clouds"]), 50u);
  EXPECT_GT(std::stoul(f["cmds"]), 300u);
  // The OccupancyGrid as the stack's costmap: 200 x 200 cells of 5 cm in odom, every value
  // costmap_2d's (-1, 0..100), both free space and walls seen.
  EXPECT_GT(std::stoul(f["grids"]), 20u);
  EXPECT_EQ(f["grid"], "200x200");
  EXPECT_EQ(f["len"], "40000");
  EXPECT_NEAR(std::atof(f["res"].c_str()), 0.05, 1e-6);
  EXPECT_EQ(f["frame"], "odom");
  EXPECT_EQ(f["bad"], "0");
  EXPECT_GT(std::stoul(f["free"]), 1000u);
  EXPECT_GT(std::stoul(f["lethal"]), 10u);
  // The Path: the planner's trajectory, in odom, finite, starting where the robot is.
  EXPECT_GT(std::stoul(f["paths"]), 100u);
  EXPECT_GT(std::stoul(f["poses"]), 10u);
  EXPECT_EQ(f["path_frame"], "odom");
  EXPECT_EQ(f["path_finite"], "1");
  const auto [px, py] = pair_of(f["path_start"]);
  const auto [rx, ry] = pair_of(f["robot"]);
  EXPECT_LT(std::hypot(px - rx, py - ry), 0.5) << logs;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gpmppi
