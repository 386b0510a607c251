#pragma once
// The form a recording keeps the stack's cloud in (docs/ros2.md, Recordings): a
// sensor_msgs/PointCloud2 in the sensor's frame, its points as measured, and the sensor's pose
// as a transform on /tf at the cloud's stamp, which is what Foxglove draws it with. The player
// turns the two back into the stack's PointCloud, bit for bit.

#include <cstdint>
#include <string>

#include "geometry_msgs/msg/TransformStamped.h"
#include "gpmppi_msgs/msg/PointCloud.h"
#include "sensor_msgs/msg/PointCloud2.h"

namespace gpmppi::recording {

/// The frame of a recorded cloud's points.
inline constexpr const char* kSensorFrame = "lidar";

/// The cloud's points (float32 x, y, z, intensity) in kSensorFrame, and its sensor pose as the
/// transform parent <- kSensorFrame.
void to_record(const gpmppi_msgs::msg::PointCloud& cloud, const std::string& parent,
               sensor_msgs::msg::PointCloud2& points, geometry_msgs::msg::TransformStamped& pose);

/// What to_record wrote, back as the stack's cloud with sequence number seq. False when points
/// is not such a cloud (fields, steps or size) or holds more than the cloud's capacity.
bool from_record(const sensor_msgs::msg::PointCloud2& points,
                 const geometry_msgs::msg::TransformStamped& pose, std::uint32_t seq,
                 gpmppi_msgs::msg::PointCloud& cloud);

}  // namespace gpmppi::recording
