cmake_minimum_required(VERSION 3.25)
project(dem2d VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "2D interface-enhanced discrete element method for cohesive granular materials")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DEM_WERROR "Treat compiler warnings as errors" OFF)
option(DEM_BUILD_TESTS "Build the Catch2 test suite" ON)
option(DEM_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(DEM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Warnings for the project's own targets only (dependencies' headers are SYSTEM).
add_library(dem_warnings INTERFACE)
target_compile_options(dem_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${DEM_WERROR}>:-Werror>)
if(DEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# No fused multiply-add contraction anywhere: the code paths compiled for AVX-512
# (whose target includes FMA) must give the bits of the baseline x86-64 code. The
# baseline and the "avx2" target have no FMA, so their code is unchanged by this.
add_compile_options(-ffp-contract=off)

# Tool version string baked into every output file's provenance: written at
# build time (cmake/write_version.cmake, target dem_version_header in
# libdem/), not at configure time, so a build directory that is only rebuilt
# after a commit still names the right revision.
find_package(Git QUIET)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)

enable_testing()

add_subdirectory(libdem)
add_subdirectory(libmesh)
add_subdirectory(tools)
add_subdirectory(python) # the analysis package: install rules only
if(DEM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(DEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
