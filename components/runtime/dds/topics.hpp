#pragma once
// Every topic name, type and QoS profile of the stack, defined once (docs/design.md, Topics).

#include <string_view>

#include "runtime/dds/qos.hpp"

namespace gpmppi_msgs::msg {
class PointCloud;
class Odometry;
class Goal;
class Costmap;
class Subgoal;
class Plan;
class Surface;
class Clock;
class Diagnostics;
class Episode;
}  // namespace gpmppi_msgs::msg
namespace geometry_msgs::msg {
class Twist;
}  // namespace geometry_msgs::msg
namespace visualization_msgs::msg {
class MarkerArray;
}  // namespace visualization_msgs::msg

namespace gpmppi::runtime {

template <class T>
struct TopicSpec {
  using Message = T;
  std::string_view name;
  QosProfile qos;
  std::string_view type_name = {};  ///< the C++/IDL name of T, as an MCAP schema names it
};

/// spec under another DDS name (a remap): the same type and QoS. name must outlive the spec's use.
template <class T>
constexpr TopicSpec<T> renamed(const TopicSpec<T>& spec, std::string_view name) {
  return {name, spec.qos, spec.type_name};
}

// X(constant, DDS topic name, message type, QoS profile)
#define GPMPPI_TOPICS(X)                                                           \
  X(kPoints, "rt/gpmppi/points", gpmppi_msgs::msg::PointCloud, kStream)            \
  X(kOdom, "rt/gpmppi/odom", gpmppi_msgs::msg::Odometry, kStream)                  \
  X(kGoal, "rt/gpmppi/goal", gpmppi_msgs::msg::Goal, kLatched)                     \
  X(kCostmap, "rt/gpmppi/costmap", gpmppi_msgs::msg::Costmap, kStream)             \
  X(kSubgoal, "rt/gpmppi/subgoal", gpmppi_msgs::msg::Subgoal, kStream)             \
  X(kCmdVel, "rt/cmd_vel", geometry_msgs::msg::Twist, kCommand)                    \
  X(kPlan, "rt/gpmppi/plan", gpmppi_msgs::msg::Plan, kStream)                      \
  X(kSurface, "rt/gpmppi/surface", gpmppi_msgs::msg::Surface, kStream)             \
  X(kClock, "rt/gpmppi/clock", gpmppi_msgs::msg::Clock, kStream)                   \
  X(kDiagnostics, "rt/gpmppi/diagnostics", gpmppi_msgs::msg::Diagnostics, kStream) \
  X(kEpisode, "rt/gpmppi/episode", gpmppi_msgs::msg::Episode, kLatched)            \
  X(kMovers, "rt/gpmppi/movers", visualization_msgs::msg::MarkerArray, kStream)

namespace topics {
#define GPMPPI_DECLARE_TOPIC(constant, name, type, qos) \
  inline constexpr TopicSpec<type> constant{name, QosProfile::qos, #type};
GPMPPI_TOPICS(GPMPPI_DECLARE_TOPIC)
#undef GPMPPI_DECLARE_TOPIC
}  // namespace topics

/// The name ROS 2 tools and MCAP recordings use: "rt/gpmppi/points" -> "/gpmppi/points".
constexpr std::string_view ros_name(std::string_view dds_name) {
  return dds_name.substr(0, 3) == "rt/" ? dds_name.substr(2) : dds_name;
}

/// Calls f(spec) for every topic of the stack.
template <class F>
void for_each_topic(F&& f) {
#define GPMPPI_VISIT_TOPIC(constant, name, type, qos) f(topics::constant);
  GPMPPI_TOPICS(GPMPPI_VISIT_TOPIC)
#undef GPMPPI_VISIT_TOPIC
}

}  // namespace gpmppi::runtime
