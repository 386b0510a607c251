# Benchmarks: built with the project, run by `gpmppi bench` or by hand; not tests.
find_package(benchmark REQUIRED)
add_executable(lidar_benchmark lidar_benchmark.cpp)
target_link_libraries(lidar_benchmark PRIVATE gpmppi::sim gpmppi::sim_component benchmark::benchmark
                      gpmppi::flags)
target_compile_definitions(lidar_benchmark PRIVATE GPMPPI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(mppi_benchmark mppi_benchmark.cpp)
target_link_libraries(mppi_benchmark PRIVATE gpmppi::mppi gpmppi::costmap gpmppi::sim benchmark::benchmark
                      gpmppi::flags)
add_executable(costmap_benchmark costmap_benchmark.cpp)
target_link_libraries(costmap_benchmark PRIVATE gpmppi::costmap gpmppi::mppi gpmppi::sim gpmppi::sim_component
                      benchmark::benchmark gpmppi::flags)
target_compile_definitions(costmap_benchmark PRIVATE GPMPPI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(mppi_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/tools/gpmppi)
target_include_directories(costmap_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/tools/gpmppi)
