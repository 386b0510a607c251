find_package(GTest REQUIRED)
# Everything a test reads lives in tests/data (worlds, SGPR oracle cases, the playback fixture).
set(GPMPPI_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
include(GoogleTest)

# core/ must stay free of middleware (docs/design.md, Layout).
add_test(NAME core_has_no_middleware
         COMMAND sh -c "! grep -rnE '#include *[<\"](fastdds/|fastrtps/|fastcdr/|yaml-cpp/|dds/)|PubSubTypes' ${PROJECT_SOURCE_DIR}/core")
# The runtime's floors: dds/ knows no component, component/ no launch (docs/design.md, Layout).
set(runtime_dir ${PROJECT_SOURCE_DIR}/components/runtime)
add_test(NAME runtime_floors_point_down
         COMMAND sh -c "! grep -rnE '#include \"runtime/(component|launch)/' ${runtime_dir}/dds && ! grep -rnE '#include \"runtime/launch/' ${runtime_dir}/component")

function(gpmppi_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest gpmppi::flags)
  if(NOT source MATCHES "zero_copy")
    target_link_libraries(${name} PRIVATE GTest::gtest_main)
  endif()
endfunction()

# unit: logic without a DDS participant
gpmppi_test(params_test unit/params_test.cpp gpmppi::runtime)
gpmppi_test(launch_file_test unit/launch_file_test.cpp gpmppi::runtime)
gpmppi_test(shm_cleaner_test unit/shm_cleaner_test.cpp gpmppi::runtime)
gpmppi_test(ros2_discovery_test unit/ros2_discovery_test.cpp gpmppi::runtime)
gpmppi_test(input_watch_test unit/input_watch_test.cpp gpmppi::runtime)
gpmppi_test(certificate_test unit/certificate_test.cpp gpmppi::runtime OpenSSL::Crypto)
target_include_directories(certificate_test PRIVATE support)
gpmppi_test(schedule_test unit/schedule_test.cpp gpmppi::runtime)
gpmppi_test(log_test unit/log_test.cpp gpmppi::runtime)
gtest_discover_tests(log_test)
gtest_discover_tests(params_test)
gtest_discover_tests(launch_file_test)
gtest_discover_tests(shm_cleaner_test)
gtest_discover_tests(ros2_discovery_test)
gtest_discover_tests(input_watch_test)
gtest_discover_tests(certificate_test)
gtest_discover_tests(schedule_test)
# tools/gpmppi's pure parts (header-only), tested without the program
gpmppi_test(stage_latency_test unit/tools/stage_latency_test.cpp)
target_include_directories(stage_latency_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/gpmppi)
gtest_discover_tests(stage_latency_test)
gpmppi_test(launch_cfg_test unit/launch_cfg_test.cpp gpmppi::components)
target_compile_definitions(launch_cfg_test PRIVATE GPMPPI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(launch_cfg_test)
gpmppi_test(security_files_test unit/security_files_test.cpp gpmppi::components)
target_compile_definitions(security_files_test PRIVATE GPMPPI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(security_files_test)
gpmppi_test(command_mux_test unit/cmd_mux/command_mux_test.cpp gpmppi::cmd_mux)
gtest_discover_tests(command_mux_test)
gpmppi_test(ros2_conversions_test unit/ros2_bridge/conversions_test.cpp gpmppi::ros2_bridge)
gtest_discover_tests(ros2_conversions_test)
foreach(t ray scene world_file world_generators field_generator lidar diff_drive episode movers
       space_time)
  gpmppi_test(${t}_test unit/sim/${t}_test.cpp gpmppi::sim gpmppi::sim_component)
  gtest_discover_tests(${t}_test)
endforeach()
target_compile_definitions(world_file_test PRIVATE GPMPPI_TEST_DATA_DIR="${GPMPPI_TEST_DATA_DIR}"
                           GPMPPI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(world_file_test PRIVATE support)
foreach(t kernels savitzky_golay guidance optimizer escape way)
  gpmppi_test(${t}_test unit/mppi/${t}_test.cpp gpmppi::mppi gpmppi::sim gpmppi::costmap)
  target_include_directories(${t}_test PRIVATE support)
  gtest_discover_tests(${t}_test)
endforeach()
# The kernels compiled for each x86-64 level must agree bit for bit (docs/design.md, "Determinism").
set(isa_probes)
foreach(level x86-64 x86-64-v2 x86-64-v3 x86-64-v4)
  set(probe kernel_isa_probe_${level})
  add_executable(${probe} unit/mppi/kernel_isa_probe.cpp ${PROJECT_SOURCE_DIR}/core/mppi/kernels.cpp)
  target_include_directories(${probe} PRIVATE ${PROJECT_SOURCE_DIR}/core)
  target_compile_options(${probe} PRIVATE -march=${level} ${GPMPPI_KERNEL_FLAGS} -Wall -Wextra
                         -Werror)
  list(APPEND isa_probes $<TARGET_FILE:${probe}>)
endforeach()
add_test(NAME kernels_are_bit_identical_across_isa_levels
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/mppi/kernel_isa_test.sh ${isa_probes})
# What the stack runs holds no instruction with a maker-specific result (rcpps and its kin).
find_package(octomap REQUIRED)
find_library(OCTOMAP_SO octomap)
add_test(NAME no_cpu_specific_instructions
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/cpu_specific_instructions_test.sh
                 $<TARGET_FILE:gpmppi> ${OCTOMAP_SO})
foreach(t inflation octo_mapper mover_tracker)
  gpmppi_test(${t}_test unit/costmap/${t}_test.cpp gpmppi::costmap gpmppi::sim)
  gtest_discover_tests(${t}_test)
endforeach()
find_package(nlohmann_json REQUIRED)
gpmppi_test(cholesky_inverse_test unit/sgp/cholesky_inverse_test.cpp gpmppi::sgp)
gtest_discover_tests(cholesky_inverse_test)
gpmppi_test(sgpr_test unit/sgp/sgpr_test.cpp gpmppi::sgp nlohmann_json::nlohmann_json)
target_compile_definitions(sgpr_test PRIVATE GPMPPI_TEST_DATA_DIR="${GPMPPI_TEST_DATA_DIR}")
target_compile_options(sgpr_test PRIVATE -Wno-maybe-uninitialized)
gtest_discover_tests(sgpr_test)
gpmppi_test(mcap_test unit/mcap/mcap_test.cpp gpmppi::mcap)
gtest_discover_tests(mcap_test)
gpmppi_test(ros2msg_schema_test unit/mcap/ros2msg_schema_test.cpp gpmppi::idl_schema)
gtest_discover_tests(ros2msg_schema_test)
gpmppi_test(recommender_test unit/perception/recommender_test.cpp gpmppi::perception gpmppi::sim)
target_compile_options(recommender_test PRIVATE -Wno-maybe-uninitialized)
gtest_discover_tests(recommender_test)
pkg_check_modules(CAIRO_TEST REQUIRED IMPORTED_TARGET cairo)
gpmppi_test(map_image_test unit/render/map_image_test.cpp gpmppi::render PkgConfig::CAIRO_TEST)
target_include_directories(map_image_test PRIVATE support)
gtest_discover_tests(map_image_test)
add_test(NAME msg_files_match_idl
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/unit/msg_files_test.py ${PROJECT_SOURCE_DIR}/idl)

# integration: components over real DDS in one process (unique domain per test)
gpmppi_test(message_layout_test integration/message_layout_test.cpp gpmppi::runtime)
gtest_discover_tests(message_layout_test)
gpmppi_test(zero_copy_test integration/zero_copy_test.cpp gpmppi::runtime)
target_sources(zero_copy_test PRIVATE support/shm_cleanup.cpp)
target_include_directories(zero_copy_test PRIVATE support)
add_test(NAME zero_copy_test COMMAND zero_copy_test)
set_tests_properties(zero_copy_test PROPERTIES RESOURCE_LOCK dev_shm TIMEOUT 120)

gpmppi_test(sim_component_test integration/sim_component_test.cpp gpmppi::sim_component)
target_sources(sim_component_test PRIVATE support/shm_cleanup.cpp)
target_compile_definitions(sim_component_test PRIVATE GPMPPI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(sim_component_test PROPERTIES RESOURCE_LOCK dev_shm)

gpmppi_test(planner_component_test integration/planner_component_test.cpp gpmppi::planner gpmppi::sim)
target_sources(planner_component_test PRIVATE support/shm_cleanup.cpp)
gtest_discover_tests(planner_component_test PROPERTIES RESOURCE_LOCK dev_shm)

gpmppi_test(ros2_bridge_test integration/ros2_bridge_test.cpp gpmppi::ros2_bridge)
target_sources(ros2_bridge_test PRIVATE support/shm_cleanup.cpp)
target_include_directories(ros2_bridge_test PRIVATE support)
gtest_discover_tests(ros2_bridge_test PROPERTIES RESOURCE_LOCK dev_shm)

gpmppi_test(cmd_mux_component_test integration/cmd_mux_component_test.cpp
            gpmppi::cmd_mux_component)
target_sources(cmd_mux_component_test PRIVATE support/shm_cleanup.cpp)
target_include_directories(cmd_mux_component_test PRIVATE support)
gtest_discover_tests(cmd_mux_component_test PROPERTIES RESOURCE_LOCK dev_shm)

gpmppi_test(costmap_component_test integration/costmap_component_test.cpp gpmppi::costmap_component
            gpmppi::sim)
target_sources(costmap_component_test PRIVATE support/shm_cleanup.cpp)
target_include_directories(costmap_component_test PRIVATE support)
gtest_discover_tests(costmap_component_test PROPERTIES RESOURCE_LOCK dev_shm)

gpmppi_test(perception_component_test integration/perception_component_test.cpp
            gpmppi::perception_component gpmppi::sim)
target_sources(perception_component_test PRIVATE support/shm_cleanup.cpp)
gtest_discover_tests(perception_component_test PROPERTIES RESOURCE_LOCK dev_shm)

gpmppi_test(recorder_test integration/recorder_test.cpp gpmppi::recording gpmppi::mcap
            nlohmann_json::nlohmann_json)
target_sources(recorder_test PRIVATE support/shm_cleanup.cpp)
target_compile_definitions(recorder_test PRIVATE GPMPPI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(recorder_test PROPERTIES RESOURCE_LOCK dev_shm)

gpmppi_test(endpoints_test integration/endpoints_test.cpp gpmppi::components)
target_sources(endpoints_test PRIVATE support/shm_cleanup.cpp)
target_compile_definitions(endpoints_test PRIVATE GPMPPI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(endpoints_test PROPERTIES RESOURCE_LOCK dev_shm)

add_subdirectory(system)

# interop: a Cyclone DDS subscriber generated by idlc from our own IDL files
find_package(CycloneDDS QUIET)
find_program(IDLC idlc)
if(CycloneDDS_FOUND AND IDLC)
  set(cyclone_gen ${CMAKE_CURRENT_BINARY_DIR}/cyclone)
  set(cyclone_sources "")
  foreach(idl builtin_interfaces/msg/Time std_msgs/msg/Header gpmppi_msgs/msg/Pose3f
              gpmppi_msgs/msg/PointXYZI gpmppi_msgs/msg/PointCloud gpmppi_msgs/msg/Odometry
              gpmppi_msgs/msg/Goal geometry_msgs/msg/Vector3 geometry_msgs/msg/Twist
              geometry_msgs/msg/Point geometry_msgs/msg/Quaternion geometry_msgs/msg/Pose
              geometry_msgs/msg/PoseStamped geometry_msgs/msg/PoseWithCovariance
              geometry_msgs/msg/TwistWithCovariance geometry_msgs/msg/Transform
              geometry_msgs/msg/TransformStamped tf2_msgs/msg/TFMessage sensor_msgs/msg/PointField
              sensor_msgs/msg/PointCloud2 nav_msgs/msg/Odometry nav_msgs/msg/MapMetaData
              nav_msgs/msg/OccupancyGrid nav_msgs/msg/Path)
    get_filename_component(dir ${idl} DIRECTORY)
    add_custom_command(
      OUTPUT ${cyclone_gen}/${idl}.c ${cyclone_gen}/${idl}.h
      COMMAND ${CMAKE_COMMAND} -E make_directory ${cyclone_gen}/${dir}
      COMMAND ${IDLC} -f case-sensitive -I ${PROJECT_SOURCE_DIR}/idl -o ${cyclone_gen}/${dir}
              ${PROJECT_SOURCE_DIR}/idl/${idl}.idl
      DEPENDS ${PROJECT_SOURCE_DIR}/idl/${idl}.idl
      COMMENT "idlc ${idl}.idl")
    list(APPEND cyclone_sources ${cyclone_gen}/${idl}.c)
  endforeach()
  add_library(cyclone_types STATIC ${cyclone_sources})
  target_include_directories(cyclone_types PUBLIC ${cyclone_gen})
  target_link_libraries(cyclone_types PUBLIC CycloneDDS::ddsc)
  target_compile_options(cyclone_types PRIVATE -w)
  add_executable(cyclone_subscriber integration/cyclone_subscriber.c)
  target_link_libraries(cyclone_subscriber PRIVATE cyclone_types)
  target_compile_options(cyclone_subscriber PRIVATE -w)
  # A ROS 2 robot of Cyclone DDS programs only, and the system test it drives (docs/ros2.md).
  add_executable(cyclone_robot integration/cyclone_robot.c)
  target_link_libraries(cyclone_robot PRIVATE cyclone_types m)
  add_executable(cyclone_robot_test system/cyclone_robot_test.cpp)
  target_include_directories(cyclone_robot_test PRIVATE support)
  target_link_libraries(cyclone_robot_test PRIVATE gpmppi::runtime GTest::gtest GTest::gtest_main
                        gpmppi::flags)
  target_compile_definitions(cyclone_robot_test PRIVATE CYCLONE_ROBOT="$<TARGET_FILE:cyclone_robot>"
                             GPMPPI_BIN="$<TARGET_FILE:gpmppi>" GPMPPI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(cyclone_robot_test cyclone_robot gpmppi)
  gtest_discover_tests(cyclone_robot_test PROPERTIES RESOURCE_LOCK dev_shm TIMEOUT 400)

  add_executable(cyclone_discovery_test system/cyclone_discovery_test.cpp)
  target_include_directories(cyclone_discovery_test PRIVATE support)
  target_link_libraries(cyclone_discovery_test PRIVATE gpmppi::runtime GTest::gtest
                        GTest::gtest_main gpmppi::flags)
  target_compile_definitions(cyclone_discovery_test PRIVATE
                             CYCLONE_SUBSCRIBER="$<TARGET_FILE:cyclone_subscriber>"
                             GPMPPI_BIN="$<TARGET_FILE:gpmppi>" GPMPPI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(cyclone_discovery_test cyclone_subscriber gpmppi)
  gtest_discover_tests(cyclone_discovery_test PROPERTIES TIMEOUT 300)

  add_executable(cyclone_interop_test integration/cyclone_interop_test.cpp support/shm_cleanup.cpp)
  target_include_directories(cyclone_interop_test PRIVATE support)
  target_link_libraries(cyclone_interop_test PRIVATE gpmppi::runtime GTest::gtest GTest::gtest_main
                        gpmppi::flags)
  target_compile_definitions(cyclone_interop_test PRIVATE
                             CYCLONE_SUBSCRIBER="$<TARGET_FILE:cyclone_subscriber>")
  add_dependencies(cyclone_interop_test cyclone_subscriber)
  add_test(NAME cyclone_interop_test COMMAND cyclone_interop_test)
  set_tests_properties(cyclone_interop_test PROPERTIES RESOURCE_LOCK dev_shm TIMEOUT 120)
else()
  message(WARNING "Cyclone DDS not found: the interop test is not built (tools/setup installs it)")
endif()
add_subdirectory(benchmark)
