find_package(nlohmann_json REQUIRED)
add_executable(gpmppi
  main.cpp
  command.cpp
  bench_costmap.cpp
  bench_dds.cpp
  bench_lidar.cpp
  bench_mcap.cpp
  bench_mppi.cpp
  bench_realtime.cpp
  bench_sgp.cpp
  bench_table1.cpp
  bench_worlds.cpp
  launch_command.cpp
  message_text.cpp
  missions.cpp
  run_command.cpp
  mcap_commands.cpp
  signals.cpp
  topic_command.cpp
  world_command.cpp)
target_link_libraries(gpmppi PRIVATE gpmppi::components gpmppi::render gpmppi::mppi gpmppi::costmap gpmppi::perception gpmppi::mcap nlohmann_json::nlohmann_json CLI11::CLI11 gpmppi::flags)
target_compile_definitions(gpmppi PRIVATE GPMPPI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(gpmppi PRIVATE -Wno-maybe-uninitialized)
