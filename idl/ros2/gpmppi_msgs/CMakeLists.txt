# A ROS 2 package: copy this folder into a colcon workspace and `colcon build` to subscribe to
# gpmppi's topics from ROS 2 with no bridge. Field order and types match ../../gpmppi_msgs/msg/*.idl.
cmake_minimum_required(VERSION 3.8)
project(gpmppi_msgs)
find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
file(GLOB msg_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} msg/*.msg)
rosidl_generate_interfaces(${PROJECT_NAME} ${msg_files} DEPENDENCIES builtin_interfaces)
ament_export_dependencies(rosidl_default_runtime)
ament_package()
