# Build options, compiler flags and warnings for every gpmppi target.
option(GPMPPI_PORTABLE "Build for x86-64-v3 instead of the host CPU" OFF)
option(GPMPPI_WERROR "Treat warnings as errors" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

if(GPMPPI_PORTABLE)
  set(GPMPPI_ARCH_FLAGS -march=x86-64-v3)
else()
  set(GPMPPI_ARCH_FLAGS -march=native)
endif()

# Flags for the project's own code (not for generated IDL code, which has its own warnings).
add_library(gpmppi_flags INTERFACE)
# -Wno-restrict: GCC 12 reports std::string concatenation inlined at -O3 as overlapping memcpy
# (GCC bug 105329), a false positive.
target_compile_options(gpmppi_flags INTERFACE ${GPMPPI_ARCH_FLAGS} -Wall -Wextra -Wpedantic
                       -Wno-restrict $<$<BOOL:${GPMPPI_WERROR}>:-Werror>)
add_library(gpmppi::flags ALIAS gpmppi_flags)
