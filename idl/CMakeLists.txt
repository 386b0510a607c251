# Message types, generated from the IDL files here at build time.
gpmppi_generate_idl(
  TARGET gpmppi_msgs
  ROOT ${CMAKE_CURRENT_SOURCE_DIR}
  PACKAGES builtin_interfaces std_msgs geometry_msgs sensor_msgs nav_msgs rosgraph_msgs tf2_msgs visualization_msgs gpmppi_msgs
           gpmppi_bench)
add_library(gpmppi::msgs ALIAS gpmppi_msgs)

# The IDL text of every type, for MCAP schemas (record, play).
include(${PROJECT_SOURCE_DIR}/cmake/idl_schemas.cmake)
gpmppi_idl_schemas(
  OUT ${CMAKE_CURRENT_BINARY_DIR}/idl_schema.cpp
  ROOT ${CMAKE_CURRENT_SOURCE_DIR}
  PACKAGES builtin_interfaces std_msgs geometry_msgs sensor_msgs nav_msgs rosgraph_msgs tf2_msgs visualization_msgs gpmppi_msgs)
add_library(gpmppi_idl_schema STATIC ${CMAKE_CURRENT_BINARY_DIR}/idl_schema.cpp ros2msg_schema.cpp)
target_include_directories(gpmppi_idl_schema PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gpmppi_idl_schema PRIVATE gpmppi::flags)
add_library(gpmppi::idl_schema ALIAS gpmppi_idl_schema)
