#pragma once
// Between the standard ROS 2 messages a robot speaks and the stack's own (docs/ros2.md). Pure
// functions on message values: no DDS.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sensor_msgs::msg {
class PointCloud2;
}
namespace tf2_msgs::msg {
class TFMessage;
}
namespace nav_msgs::msg {
class OccupancyGrid;
class Odometry;
class Path;
}  // namespace nav_msgs::msg
namespace geometry_msgs::msg {
class Quaternion;
class PoseStamped;
class Transform;
class TransformStamped;
}  // namespace geometry_msgs::msg
namespace builtin_interfaces::msg {
class Time;
}
namespace visualization_msgs::msg {
class MarkerArray;
}
namespace gpmppi_msgs::msg {
class Costmap;
class Goal;
class Odometry;
class Plan;
class PointCloud;
class Subgoal;
}  // namespace gpmppi_msgs::msg

namespace gpmppi::ros2_bridge {

struct Point {
  float x = 0, y = 0, z = 0, intensity = 0;
};

/// What read_points() did with a cloud.
struct CloudRead {
  std::size_t total = 0;   ///< points in the message (height x width)
  std::size_t finite = 0;  ///< of those, with finite x, y, z
  std::size_t stride = 1;  ///< every stride-th finite point was kept, to fit max_points
};

/// Every point with finite float32 x, y, z (and float32 intensity when the cloud has one, else
/// 0), in any field order, point_step and row_step, organised or not, either byte order. When more
/// than max_points are finite, every k-th is kept (the smallest k that fits). Returns an error text
/// when the cloud cannot be read: no float32 x, y or z field, or steps and data that disagree.
std::optional<std::string> read_points(const sensor_msgs::msg::PointCloud2& cloud,
                                       std::size_t max_points, std::vector<Point>& out,
                                       CloudRead& read);

/// costmap_2d's translation of a cost (0 free … 253 inscribed, 254 lethal, 255 unknown) to an
/// OccupancyGrid value: 0 → 0, 1…252 → 1…98, 253 → 99, 254 → 100, 255 → −1.
std::int8_t occupancy_value(std::uint8_t cost);
/// The cost an OccupancyGrid value stands for: occupancy_value's inverse where it has one (0,
/// 253, 254, 255), else the middle of the costs it maps there.
std::uint8_t cost_of_occupancy(std::int8_t value);

/// The costmap as an OccupancyGrid in frame (row-major from the origin corner, as both are).
void to_occupancy_grid(const gpmppi_msgs::msg::Costmap& costmap, const std::string& frame,
                       nav_msgs::msg::OccupancyGrid& grid);

/// The plan's optimal trajectory as a Path in frame.
void to_path(const gpmppi_msgs::msg::Plan& plan, const std::string& frame,
             nav_msgs::msg::Path& path);

/// The odometry as one transform parent <- child (odom -> base_link), as /tf carries it.
void to_transform(const gpmppi_msgs::msg::Odometry& odom, const std::string& parent,
                  const std::string& child, tf2_msgs::msg::TFMessage& out);

/// What the markers show of a plan: its mode, the target it steers to, where it starts. Kept
/// instead of the whole Plan (its horizon and rollouts) between plans.
struct PlanMarks {
  std::uint32_t mode = 0;
  float target_x = 0, target_y = 0, x = 0, y = 0;
};
/// Nothing for a plan without poses.
std::optional<PlanMarks> marks_of(const gpmppi_msgs::msg::Plan& plan);

/// What RViz draws of the guidance, in frame: the subgoal candidates (ns "gpmppi/candidates", a
/// sphere list), the recommended subgoal ("gpmppi/subgoal"), and, with a plan, the target MPPI
/// steers to ("gpmppi/target") and the mode as text above the robot ("gpmppi/mode"). Markers with
/// nothing to show are deleted, so that RViz does not keep stale ones.
void to_markers(const gpmppi_msgs::msg::Subgoal& subgoal, const std::optional<PlanMarks>& plan,
                const std::string& frame, visualization_msgs::msg::MarkerArray& out);

/// The rotation about z of a unit quaternion.
double yaw_of(const geometry_msgs::msg::Quaternion& q);

/// A planar pose and velocities at a time.
struct PoseSample {
  std::int64_t stamp_ns = 0;
  double x = 0, y = 0, yaw = 0;
};

/// The base pose of an Odometry message (a robot's odom → base_link), or an error text when it is
/// not finite.
std::optional<std::string> to_internal(const nav_msgs::msg::Odometry& in,
                                       gpmppi_msgs::msg::Odometry& out);
/// The base pose of a transform parent <- base (a robot's odom -> base_link on /tf), or an error
/// text when it is not finite.
std::optional<std::string> to_pose(const geometry_msgs::msg::TransformStamped& in, PoseSample& out);
/// The stack's Odometry of a pose from /tf, with the velocities since the pose before it (0 when
/// there is none or the stamps do not increase).
void to_internal(const PoseSample& pose, const std::optional<PoseSample>& before,
                 gpmppi_msgs::msg::Odometry& out);
/// A goal pose; an error text when it is not finite.
std::optional<std::string> to_internal(const geometry_msgs::msg::PoseStamped& in, std::uint32_t id,
                                       gpmppi_msgs::msg::Goal& out);

/// The last poses of the robot, to place a cloud with the pose at its stamp.
class PoseHistory {
 public:
  explicit PoseHistory(std::size_t capacity = 200) : capacity_(capacity) {}
  /// Poses must come in stamp order; an older one than the last restarts the history (a replay
  /// started again, a simulator reset).
  void add(const PoseSample& p);
  /// The pose at stamp: interpolated between the two around it, or the nearest when stamp lies
  /// outside them by at most max_gap_ns; nothing otherwise.
  std::optional<PoseSample> at(std::int64_t stamp_ns, std::int64_t max_gap_ns) const;
  bool empty() const { return poses_.empty(); }

 private:
  std::size_t capacity_;
  std::deque<PoseSample> poses_;
};

/// A rigid transform parent ← child: p_parent = R(q) p_child + t; q = (x, y, z, w), unit.
struct Rigid {
  double t[3] = {0, 0, 0};
  double q[4] = {0, 0, 0, 1};
};
Rigid compose(const Rigid& parent_from_mid, const Rigid& mid_from_child);
Rigid rigid_of(const geometry_msgs::msg::Transform& transform);

/// The static transforms of /tf_static, to find where a cloud's frame sits on the base.
class StaticTransforms {
 public:
  /// parent ← child; a later one for the same child replaces the earlier.
  void add(const std::string& parent, const std::string& child, const Rigid& transform);
  /// base ← frame along the chain of parents (frame == base: identity); nothing when the chain
  /// does not reach base.
  std::optional<Rigid> lookup(const std::string& base, const std::string& frame) const;

 private:
  struct Edge {
    std::string parent;
    Rigid transform;
  };
  std::map<std::string, Edge> parents_;  // by child
};

/// Where the sensor sits on the base (base_link ← sensor frame). The costmap applies a cloud's
/// whole sensor orientation, but perception reads only its yaw (its azimuths and elevations are
/// the sensor frame's); so the bridge sends a level pose and turns the points of a sensor mounted
/// with roll or pitch by tilt (row-major 3 x 3) into the level frame at the same place.
struct Mount {
  double x = 0, y = 0, z = 0, yaw = 0;
  double tilt[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  bool tilted = false;
};
Mount mount_from(const Rigid& base_from_sensor);

/// Fills the stack's PointCloud: points in the sensor frame, the sensor's world pose from the base
/// pose and the mount.
void to_internal(const std::vector<Point>& points, const PoseSample& base, const Mount& mount,
                 const builtin_interfaces::msg::Time& stamp, std::uint32_t seq,
                 gpmppi_msgs::msg::PointCloud& out);

}  // namespace gpmppi::ros2_bridge
