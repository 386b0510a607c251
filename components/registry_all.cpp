// The one place that lists every component type of the stack.
#include "cmd_mux/cmd_mux_component.hpp"
#include "costmap/costmap_component.hpp"
#include "demo/cloud_follower.hpp"
#include "demo/cloud_source.hpp"
#include "perception/perception_component.hpp"
#include "planner/planner_component.hpp"
#include "recording/recorder_component.hpp"
#include "ros2_bridge/bridge_component.hpp"
#include "runtime/component/registry.hpp"
#include "sim/sim_component.hpp"

namespace gpmppi::runtime {

const Registry& component_registry() {
  static const Registry registry = [] {
    Registry r;
    r.add<demo::CloudSource>("cloud_source", "demo: publishes a synthetic ring point cloud");
    r.add<demo::CloudFollower>("cloud_follower",
                               "demo: steers at each cloud's centroid on rt/cmd_vel");
    r.add<sim::SimComponent>("sim", "simulator: world, VLP-16 LiDAR, differential drive, episode");
    r.add<planner::PlannerComponent>("planner",
                                     "MPPI, log-MPPI and GP-MPPI (SM, RM) local planner");
    r.add<costmap::CostmapComponent>("costmap", "OctoMap mapping and the robot-centred 2D costmap");
    r.add<perception::PerceptionComponent>("perception",
                                           "SGP occupancy surface and GP-subgoal recommender");
    r.add<ros2_bridge::BridgeComponent>(
        "ros2_bridge", "a ROS 2 robot's PointCloud2, Odometry, goal in; OccupancyGrid, Path out");
    r.add<cmd_mux::CmdMuxComponent>(
        "cmd_mux", "navigation and teleop commands by priority, and an e-stop, to /cmd_vel");
    r.add<recording::RecorderComponent>("recorder", "records topics to an MCAP file (Foxglove)");
    return r;
  }();
  return registry;
}

}  // namespace gpmppi::runtime
