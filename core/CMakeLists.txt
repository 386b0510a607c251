# Pure algorithms: no DDS, no generated types, no YAML (DESIGN.md §1; a test enforces it).
find_package(PkgConfig REQUIRED)
find_package(tinyxml2 REQUIRED)

add_library(gpmppi_sim STATIC
  sim/diff_drive.cpp
  sim/episode.cpp
  sim/lidar.cpp
  sim/ray.cpp
  sim/scene.cpp
  sim/world.cpp
  sim/world_loaders.cpp)
target_include_directories(gpmppi_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gpmppi_sim PRIVATE tinyxml2::tinyxml2 gpmppi::flags)
add_library(gpmppi::sim ALIAS gpmppi_sim)

pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(gpmppi_render STATIC render/map_image.cpp)
target_include_directories(gpmppi_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gpmppi_render PUBLIC gpmppi::sim PRIVATE PkgConfig::CAIRO gpmppi::flags)
add_library(gpmppi::render ALIAS gpmppi_render)
