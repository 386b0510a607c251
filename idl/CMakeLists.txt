# Message types, generated from the IDL files here at build time.
gpmppi_generate_idl(
  TARGET gpmppi_msgs
  ROOT ${CMAKE_CURRENT_SOURCE_DIR}
  PACKAGES builtin_interfaces std_msgs geometry_msgs sensor_msgs nav_msgs gpmppi_msgs
           gpmppi_bench)
add_library(gpmppi::msgs ALIAS gpmppi_msgs)
