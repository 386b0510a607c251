#pragma once
// `gpmppi bench ros2`: what the ROS 2 edge (components/ros2_bridge) costs per cloud: CDR
// deserialisation of a sensor_msgs/PointCloud2 and its conversion to the stack's PointCloud, for a
// VLP-16 scan and a 128-beam scan, on one core.

namespace gpmppi::tools {

int bench_ros2(int clouds);

}  // namespace gpmppi::tools
