#pragma once
// Between the simulator's core types and messages; every incoming message is checked here.

#include <cstdint>
#include <vector>

#include "sim/diff_drive.hpp"
#include "sim/episode.hpp"
#include "sim/lidar.hpp"
#include "sim/movers.hpp"

namespace gpmppi_msgs::msg {
class Odometry;
class PointCloud;
class Clock;
class Goal;
class Episode;
}  // namespace gpmppi_msgs::msg
namespace geometry_msgs::msg {
class Twist;
}
namespace visualization_msgs::msg {
class MarkerArray;
}

namespace gpmppi::sim {

void to_message(const BaseState& state, std::int64_t stamp_ns, gpmppi_msgs::msg::Odometry& out);
/// Fills a cloud taken by a sensor at (x, y, yaw) mount_height up; false when points exceed the
/// message's capacity (nothing is then valid).
bool to_message(const std::vector<LidarPoint>& points, const BaseState& pose, double mount_height,
                std::int64_t stamp_ns, std::uint32_t seq, gpmppi_msgs::msg::PointCloud& out);
/// The mission's goal, numbered id, at time 0.
void to_message(double x, double y, double yaw, std::uint32_t id, gpmppi_msgs::msg::Goal& out);
/// How an episode ended, for the recorder and the tools that score runs.
struct EpisodeEnd {
  Outcome outcome = Outcome::kStopped;
  double time = 0, distance = 0;  ///< [s], [m]
  std::uint64_t commands = 0, refused = 0;
};
void to_message(const EpisodeEnd& end, gpmppi_msgs::msg::Episode& out);
/// The movers where they are placed, as markers in `frame` (Foxglove and RViz draw them): a
/// cylinder or cube each, named by the mover, with an arrow of its velocity.
void to_markers(const Movers& movers, std::int64_t stamp_ns, const char* frame,
                visualization_msgs::msg::MarkerArray& out);
/// The command a Twist asks for; false (and nothing set) when a value is NaN or infinite.
bool from_message(const geometry_msgs::msg::Twist& twist, double& v, double& omega);

}  // namespace gpmppi::sim
