# Build options, compiler flags and warnings for every gpmppi target.
# The default build targets one fixed ISA level, so that one source gives one instruction stream
# and bit-identical results on every CPU of that level (docs/design.md, "Determinism").
option(GPMPPI_NATIVE "Build for the host CPU (-march=native) instead of x86-64-v3" OFF)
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

if(GPMPPI_NATIVE)
  set(GPMPPI_ARCH_FLAGS -march=native)
else()
  set(GPMPPI_ARCH_FLAGS -march=x86-64-v3 -mtune=generic)
endif()

# Flags for the project's own code (not for generated IDL code, which has its own warnings).
add_library(gpmppi_flags INTERFACE)
# -Wno-restrict: GCC 12 reports std::string concatenation inlined at -O3 as overlapping memcpy
# (GCC bug 105329), a false positive.
target_compile_options(gpmppi_flags INTERFACE ${GPMPPI_ARCH_FLAGS} -Wall -Wextra -Wpedantic
                       -Wno-restrict $<$<BOOL:${GPMPPI_WERROR}>:-Werror>)
add_library(gpmppi::flags ALIAS gpmppi_flags)

# The MPPI kernels vectorise once sqrt may skip errno and comparisons may not trap. No -ffast-math:
# its reciprocal estimates (rcpps, rsqrtps) give different bits on different CPU makers, and its
# reassociation and FMA contraction follow the vector width. With these flags every lane computes
# exactly what the source says, whatever the ISA (docs/design.md, "Determinism"). GCC 12's generic
# tuning avoids gather instructions; the footprint lookups need them (2528 x 180: 10.8 -> 3.0 ms).
set(GPMPPI_KERNEL_FLAGS -O3 -fno-math-errno -fno-trapping-math -ffp-contract=off
    -mtune-ctrl=use_gather)
