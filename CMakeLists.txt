cmake_minimum_required(VERSION 3.22)
project(gpmppi VERSION 0.1.0 LANGUAGES C CXX)

include(cmake/options.cmake)
include(cmake/idl.cmake)

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

enable_testing()

add_subdirectory(idl)
add_subdirectory(core)
add_subdirectory(components)
add_subdirectory(tools/gpmppi)
add_subdirectory(tests)
