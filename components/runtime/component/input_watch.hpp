#pragma once
// Says what a component's inputs lack, by the names the user gave them and their ROS 2 types:
// which have no publisher, which have publishers but no data, which have data that is refused and
// why. Once after a grace period, then whenever that changes.

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace gpmppi::runtime {

/// One input as it stands.
struct InputStatus {
  std::string topic;           ///< as configured (remapped), ROS 2's way: /velodyne_points
  std::string type;            ///< its ROS 2 type, sensor_msgs/msg/PointCloud2
  int writers = 0;             ///< matched publishers
  std::uint64_t received = 0;  ///< samples taken so far
  std::uint64_t refused = 0;   ///< of those, refused
  std::string refusal;         ///< why the last one was refused
  bool once = false;           ///< one accepted sample is enough (a goal), not a stream
};

class InputWatch {
 public:
  using Clock = std::chrono::steady_clock;
  explicit InputWatch(Clock::duration grace = std::chrono::seconds(5)) : grace_(grace) {}

  /// The line to print ("waiting for …" or "every input has data"), or "" when nothing changed
  /// or the grace since the first update has not passed.
  std::string update(Clock::time_point now, const std::vector<InputStatus>& inputs);

 private:
  struct Seen {
    std::uint64_t received = 0, accepted = 0;
    Clock::time_point received_at{}, accepted_at{};
  };
  Clock::duration grace_;
  Clock::time_point start_{};
  bool started_ = false;
  std::vector<Seen> seen_;
  std::string said_;  ///< the state last printed
};

/// "/velodyne_points" for the DDS topic name "rt/velodyne_points", as ROS 2 names it.
std::string ros_topic_name(const std::string& dds_topic);

/// "sensor_msgs/msg/PointCloud2" for the DDS type name "sensor_msgs::msg::dds_::PointCloud2_".
std::string ros_type_name(const std::string& dds_type);

}  // namespace gpmppi::runtime
