# DDS adapters: the runtime, then one folder per component.
find_package(OpenSSL REQUIRED)  # the keystore's certificates, checked before a launch starts
add_library(gpmppi_runtime STATIC
  runtime/dds/clear_loan.cpp
  runtime/component/component.cpp
  runtime/launch/container.cpp
  runtime/component/input_watch.cpp
  runtime/launch/launch_file.cpp
  runtime/component/params.cpp
  runtime/dds/qos.cpp
  runtime/component/registry.cpp
  runtime/dds/ros2_discovery.cpp
  runtime/dds/runtime.cpp
  runtime/dds/security.cpp
  runtime/launch/keystore.cpp
  runtime/launch/shm_cleaner.cpp)
target_include_directories(gpmppi_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gpmppi_runtime PUBLIC gpmppi::msgs gpmppi::config fastrtps fastcdr yaml-cpp Threads::Threads
                      PRIVATE gpmppi::flags OpenSSL::Crypto)
add_library(gpmppi::runtime ALIAS gpmppi_runtime)

add_library(gpmppi_demo STATIC demo/cloud_source.cpp demo/cloud_follower.cpp)
target_link_libraries(gpmppi_demo PUBLIC gpmppi::runtime PRIVATE gpmppi::flags)
add_library(gpmppi::demo ALIAS gpmppi_demo)

add_library(gpmppi_sim_component STATIC sim/conversions.cpp sim/sim_component.cpp sim/world_file.cpp)
target_link_libraries(gpmppi_sim_component PUBLIC gpmppi::runtime gpmppi::sim PRIVATE gpmppi::flags)
add_library(gpmppi::sim_component ALIAS gpmppi_sim_component)

add_library(gpmppi_planner STATIC planner/conversions.cpp planner/planner_component.cpp)
target_link_libraries(gpmppi_planner PUBLIC gpmppi::runtime gpmppi::mppi PRIVATE gpmppi::costmap gpmppi::flags)
add_library(gpmppi::planner ALIAS gpmppi_planner)

add_library(gpmppi_costmap_component STATIC costmap/conversions.cpp costmap/costmap_component.cpp)
target_link_libraries(gpmppi_costmap_component PUBLIC gpmppi::runtime gpmppi::costmap PRIVATE gpmppi::flags)
add_library(gpmppi::costmap_component ALIAS gpmppi_costmap_component)

add_library(gpmppi_perception_component STATIC perception/perception_component.cpp)
target_link_libraries(gpmppi_perception_component PUBLIC gpmppi::runtime gpmppi::perception
                      PRIVATE gpmppi::flags)
target_compile_options(gpmppi_perception_component PRIVATE -Wno-maybe-uninitialized)
add_library(gpmppi::perception_component ALIAS gpmppi_perception_component)

add_library(gpmppi_recording STATIC recording/recorder_component.cpp recording/player.cpp
            recording/record_types.cpp)
target_link_libraries(gpmppi_recording PUBLIC gpmppi::runtime gpmppi::mcap
                      PRIVATE gpmppi::ros2_bridge gpmppi::idl_schema gpmppi::flags)
add_library(gpmppi::recording ALIAS gpmppi_recording)

add_library(gpmppi_ros2_bridge STATIC ros2_bridge/conversions.cpp ros2_bridge/bridge_component.cpp)
target_link_libraries(gpmppi_ros2_bridge PUBLIC gpmppi::runtime PRIVATE gpmppi::flags)
add_library(gpmppi::ros2_bridge ALIAS gpmppi_ros2_bridge)

add_library(gpmppi_cmd_mux_component STATIC cmd_mux/cmd_mux_component.cpp)
target_link_libraries(gpmppi_cmd_mux_component PUBLIC gpmppi::runtime gpmppi::cmd_mux
                      PRIVATE gpmppi::flags)
add_library(gpmppi::cmd_mux_component ALIAS gpmppi_cmd_mux_component)

# Every component, registered by type name.
add_library(gpmppi_components STATIC registry_all.cpp)
target_link_libraries(gpmppi_components PUBLIC gpmppi::runtime gpmppi::demo gpmppi::sim_component
                      gpmppi::planner gpmppi::costmap_component gpmppi::perception_component
                      gpmppi::recording gpmppi::ros2_bridge gpmppi::cmd_mux_component
                      PRIVATE gpmppi::flags)
add_library(gpmppi::components ALIAS gpmppi_components)
