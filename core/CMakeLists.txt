# Pure algorithms: no DDS, no generated types, no YAML (docs/design.md, Layout; a test enforces it).
find_package(PkgConfig REQUIRED)
find_package(tinyxml2 REQUIRED)

# Range checks shared by every params struct (header only).
add_library(gpmppi_config INTERFACE)
target_include_directories(gpmppi_config INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
add_library(gpmppi::config ALIAS gpmppi_config)

add_library(gpmppi_cmd_mux STATIC cmd_mux/command_mux.cpp)
target_include_directories(gpmppi_cmd_mux PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gpmppi_cmd_mux PUBLIC gpmppi::config PRIVATE gpmppi::flags)
add_library(gpmppi::cmd_mux ALIAS gpmppi_cmd_mux)

add_library(gpmppi_sim STATIC
  sim/diff_drive.cpp
  sim/dynamic_generator.cpp
  sim/episode.cpp
  sim/lidar.cpp
  sim/movers.cpp
  sim/ray.cpp
  sim/scene.cpp
  sim/world.cpp
  sim/world_loaders.cpp
  sim/world_generators.cpp
  sim/field_generator.cpp
  sim/space_time.cpp)
target_include_directories(gpmppi_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gpmppi_sim PRIVATE tinyxml2::tinyxml2 gpmppi::flags)
add_library(gpmppi::sim ALIAS gpmppi_sim)

pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(gpmppi_render STATIC render/chart.cpp render/map_image.cpp)
target_include_directories(gpmppi_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gpmppi_render PUBLIC gpmppi::sim PRIVATE PkgConfig::CAIRO gpmppi::flags)
add_library(gpmppi::render ALIAS gpmppi_render)

# The hot loops get their own flags (GPMPPI_KERNEL_FLAGS, cmake/options.cmake).
set_source_files_properties(mppi/kernels.cpp PROPERTIES COMPILE_OPTIONS "${GPMPPI_KERNEL_FLAGS}")
# GCC 12 warns inside its own AVX-512 intrinsics when Eigen's are inlined here (a false positive).
set_source_files_properties(mppi/savitzky_golay.cpp PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")
add_library(gpmppi_mppi STATIC
  mppi/guidance.cpp
  mppi/kernels.cpp
  mppi/optimizer.cpp
  mppi/params.cpp
  mppi/presets.cpp
  mppi/escape.cpp
  mppi/way.cpp
  mppi/savitzky_golay.cpp)
target_include_directories(gpmppi_mppi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gpmppi_mppi PUBLIC Eigen3::Eigen Threads::Threads gpmppi::config
                      PRIVATE gpmppi::flags)
add_library(gpmppi::mppi ALIAS gpmppi_mppi)

find_package(octomap REQUIRED)
add_library(gpmppi_costmap STATIC
  costmap/inflation.cpp
  costmap/local_costmap.cpp
  costmap/mover_tracker.cpp
  costmap/octo_mapper.cpp)
target_include_directories(gpmppi_costmap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(gpmppi_costmap SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(gpmppi_costmap PUBLIC ${OCTOMAP_LIBRARIES} PRIVATE gpmppi::flags)
add_library(gpmppi::costmap ALIAS gpmppi_costmap)

add_library(gpmppi_sgp STATIC sgp/cholesky_inverse.cpp sgp/lbfgs.cpp sgp/rq_kernel.cpp sgp/sgpr.cpp)
target_include_directories(gpmppi_sgp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gpmppi_sgp PUBLIC Eigen3::Eigen PRIVATE gpmppi::flags)
# GCC 12 warns inside its own AVX-512 intrinsics when Eigen inlines them (a false positive).
target_compile_options(gpmppi_sgp PRIVATE -Wno-maybe-uninitialized)
add_library(gpmppi::sgp ALIAS gpmppi_sgp)

add_library(gpmppi_perception STATIC
  perception/frontiers.cpp
  perception/occupancy_surface.cpp
  perception/recommender.cpp)
target_include_directories(gpmppi_perception PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gpmppi_perception PUBLIC gpmppi::sgp PRIVATE gpmppi::flags)
target_compile_options(gpmppi_perception PRIVATE -Wno-maybe-uninitialized)
add_library(gpmppi::perception ALIAS gpmppi_perception)

# MCAP (mcap.dev): writer and reader, zstd and lz4 chunks.
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_package(ZLIB REQUIRED)
add_library(gpmppi_mcap STATIC mcap/records.cpp mcap/reader.cpp mcap/writer.cpp)
target_include_directories(gpmppi_mcap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gpmppi_mcap PUBLIC gpmppi::config
                                  PRIVATE gpmppi::flags PkgConfig::ZSTD PkgConfig::LZ4 ZLIB::ZLIB)
add_library(gpmppi::mcap ALIAS gpmppi_mcap)
