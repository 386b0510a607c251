// The ros2msg schemas of the ROS 2 views in recordings (docs/ros2.md, Recordings): made from our
// IDL, they must read as rosbag2's do (Foxglove parses them; recorder_test decodes with them).
#include <gtest/gtest.h>

#include "idl_schema.hpp"

namespace gpmppi::msgs {
namespace {

const std::string kRule = std::string(80, '=') + "\n";

TEST(Ros2MsgSchema, ATypesFieldsComeFirstThenEachTypeItUsesOnce) {
  EXPECT_EQ(ros2msg_schema("geometry_msgs::msg::PoseStamped"),
            "std_msgs/Header header\n"
            "geometry_msgs/Pose pose\n" +
                kRule +
                "MSG: std_msgs/Header\n"
                "builtin_interfaces/Time stamp\n"
                "string frame_id\n" +
                kRule +
                "MSG: builtin_interfaces/Time\n"
                "int32 sec\n"
                "uint32 nanosec\n" +
                kRule +
                "MSG: geometry_msgs/Pose\n"
                "geometry_msgs/Point position\n"
                "geometry_msgs/Quaternion orientation\n" +
                kRule +
                "MSG: geometry_msgs/Point\n"
                "float64 x\nfloat64 y\nfloat64 z\n" +
                kRule +
                "MSG: geometry_msgs/Quaternion\n"
                "float64 x\nfloat64 y\nfloat64 z\nfloat64 w\n");
}

TEST(Ros2MsgSchema, SequencesArraysBooleansAndConstantsAreSpelledAsInMsgFiles) {
  const std::string cloud = ros2msg_schema("sensor_msgs::msg::PointCloud2");
  EXPECT_EQ(cloud.substr(0, cloud.find(kRule)),
            "std_msgs/Header header\nuint32 height\nuint32 width\nsensor_msgs/PointField[] fields\n"
            "bool is_bigendian\nuint32 point_step\nuint32 row_step\nuint8[] data\nbool is_dense\n");
  EXPECT_NE(cloud.find("MSG: sensor_msgs/PointField\nuint8 INT8=1\n"), std::string::npos) << cloud;
  EXPECT_NE(cloud.find("uint8 FLOAT32=7\n"), std::string::npos) << cloud;
  EXPECT_NE(ros2msg_schema("nav_msgs::msg::Odometry").find("float64[36] covariance\n"),
            std::string::npos);
  EXPECT_NE(ros2msg_schema("visualization_msgs::msg::MarkerArray")
                .find("MSG: visualization_msgs/Marker\nint32 ARROW=0\n"),
            std::string::npos);
  EXPECT_EQ(ros2msg_schema("no_msgs::msg::Nothing"), "");
}

}  // namespace
}  // namespace gpmppi::msgs
