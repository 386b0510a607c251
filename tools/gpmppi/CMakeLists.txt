find_package(nlohmann_json REQUIRED)
add_executable(gpmppi
  main.cpp
  command.cpp
  message_text.cpp
  signals.cpp
  commands/launch_command.cpp
  commands/mcap_commands.cpp
  commands/run_command.cpp
  commands/security_command.cpp
  commands/topic_command.cpp
  commands/world_command.cpp
  bench/bench_costmap.cpp
  bench/bench_dds.cpp
  bench/bench_lidar.cpp
  bench/bench_merge.cpp
  bench/bench_mcap.cpp
  bench/bench_mppi.cpp
  bench/bench_realtime.cpp
  bench/bench_ros2.cpp
  bench/bench_sgp.cpp
  bench/bench_table1.cpp
  bench/bench_worlds.cpp
  bench/campaign.cpp
  missions/domain_lease.cpp
  missions/missions.cpp)
target_link_libraries(gpmppi PRIVATE gpmppi::components gpmppi::render gpmppi::mppi gpmppi::costmap gpmppi::perception gpmppi::mcap nlohmann_json::nlohmann_json CLI11::CLI11 gpmppi::flags)
target_include_directories(gpmppi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(gpmppi PRIVATE GPMPPI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(gpmppi PRIVATE -Wno-maybe-uninitialized)
