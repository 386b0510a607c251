#pragma once
// The stack's edge toward a ROS 2 robot (docs/ros2.md): standard PointCloud2, Odometry or /tf,
// PoseStamped and /tf_static in, the stack's own types out to the costmap, perception and planner;
// their Costmap and Plan back out as OccupancyGrid and Path, the guidance as a MarkerArray, and
// the simulator's time as /clock.
// The planner writes geometry_msgs/Twist on /cmd_vel itself. Zero-copy stays inside the stack; only
// this component serializes.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "runtime/component/component.hpp"
#include "runtime/component/params.hpp"

namespace gpmppi::ros2_bridge {

struct BridgeComponent {
  struct Params {
    std::string frame_id = "odom";         ///< frame of the outputs: the odometry's parent frame
    std::string base_frame = "base_link";  ///< the odometry's child frame
    /// Where the base pose comes from: odom (nav_msgs/Odometry) or tf (frame_id <- base_frame on
    /// /tf, as a diff_drive_controller or a simulator broadcasts it).
    enum class PoseSource { kOdom, kTf };
    PoseSource pose_source = PoseSource::kOdom;
    /// Where the LiDAR sits on base_frame when /tf_static does not link the cloud's frame to it
    /// (its points are in its own frame) [m, rad].
    double sensor_x = 0, sensor_y = 0, sensor_z = 0.385, sensor_yaw = 0;
    /// A cloud is placed with the base pose at its stamp; without one this near it is
    /// dropped (and said so, once a second) [s].
    double max_pose_gap = 0.2;
    /// Clouds with more finite points keep every k-th (the stack's PointCloud capacity).
    int max_points = 65536;

    template <class V>
    void visit(V& v) {
      using namespace config;
      v("frame_id", frame_id, rule("a frame name"));
      v("base_frame", base_frame, rule("a frame name"));
      v("pose_source", pose_source, choice({"odom", "tf"}));  // in the order of PoseSource
      v("sensor_x", sensor_x, in(-10, 10, "m"));
      v("sensor_y", sensor_y, in(-10, 10, "m"));
      v("sensor_z", sensor_z, in(-10, 10, "m"));
      v("sensor_yaw", sensor_yaw, unit("rad"));
      v("max_pose_gap", max_pose_gap, in_above(0, 10, "s"));
      v("max_points", max_points, in(1, 65536).because("the stack's PointCloud capacity"));
    }
    std::vector<std::string> validate() const;
  };

  /// The topics a launch file may remap (remap: {points: /velodyne_points}), with their defaults.
  static const runtime::TopicKeys& topics();
  /// The component, not started.
  static runtime::ComponentPtr make(runtime::Context& context, const Params& params);
};

}  // namespace gpmppi::ros2_bridge
