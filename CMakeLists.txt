cmake_minimum_required(VERSION 3.25)
project(hullpoint VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "GPU-portable Interior Hull neighbors, MLS derivatives and tensor viscosity on Kokkos")

option(HULLPOINT_ENABLE_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(HULLPOINT_ENABLE_BENCH "Build hullpoint-bench (Google Benchmark)" ${PROJECT_IS_TOP_LEVEL})
option(HULLPOINT_ENABLE_APPS "Build the applications" ${PROJECT_IS_TOP_LEVEL})
option(HULLPOINT_ENABLE_HDF5 "Build hullpoint::io (HDF5/XDMF output and restart)" ON)
# CI sets CI=true: warnings are errors there, never for a consumer.
if(DEFINED ENV{CI} AND NOT "$ENV{CI}" STREQUAL "" AND NOT "$ENV{CI}" STREQUAL "false")
  set(_hullpoint_werror_default ON)
else()
  set(_hullpoint_werror_default OFF)
endif()
option(HULLPOINT_WARNINGS_AS_ERRORS "Treat warnings in hullpoint's own targets as errors" ${_hullpoint_werror_default})

# Rebuilds (and CI's clean clones) reuse unchanged objects. The presets turn
# it on; a consumer's own launcher always wins.
option(HULLPOINT_CCACHE "Compile through ccache when it is installed" OFF)
if(HULLPOINT_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(HULLPOINT_CCACHE_PROGRAM ccache)
  if(HULLPOINT_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${HULLPOINT_CCACHE_PROGRAM}")
  else()
    message(STATUS "hullpoint: HULLPOINT_CCACHE is on, but ccache is not installed; compiling without it")
  endif()
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")

include(HullpointKokkos)      # finds the user's Kokkos or the provisioned one
include(HullpointWarnings)    # hullpoint_warnings(target)
include(GNUInstallDirs)

if(HULLPOINT_ENABLE_HDF5)
  enable_language(C)  # FindHDF5 probes with a C compile
  find_package(HDF5 REQUIRED COMPONENTS C)
endif()

add_subdirectory(core)
add_subdirectory(kernels)
if(HULLPOINT_ENABLE_APPS)
  add_subdirectory(apps)
endif()
if(HULLPOINT_ENABLE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HULLPOINT_ENABLE_BENCH)
  add_subdirectory(bench)
endif()

include(HullpointInstall)
