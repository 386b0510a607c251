add_executable(gpmppi
  main.cpp
  bench_costmap.cpp
  bench_dds.cpp
  bench_lidar.cpp
  bench_mppi.cpp
  launch_command.cpp
  message_text.cpp
  signals.cpp
  topic_command.cpp
  world_command.cpp)
target_link_libraries(gpmppi PRIVATE gpmppi::components gpmppi::render gpmppi::mppi gpmppi::costmap CLI11::CLI11 gpmppi::flags)
target_compile_definitions(gpmppi PRIVATE GPMPPI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
