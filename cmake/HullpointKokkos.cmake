# Kokkos: the user's (-DKokkos_ROOT=... or -DKokkos_DIR=..., 3.4 to 5.x) or,
# when none is given, the one cmake/provision.sh built into the cache.
set(HULLPOINT_PROVISIONED_KOKKOS "openmp" CACHE STRING
    "Provisioned Kokkos flavor to fall back on when no Kokkos_ROOT/Kokkos_DIR is given (openmp or cuda)")
if(NOT Kokkos_ROOT AND NOT Kokkos_DIR AND NOT DEFINED ENV{Kokkos_ROOT} AND NOT DEFINED ENV{Kokkos_DIR})
  if(DEFINED ENV{HULLPOINT_CACHE})
    set(_hullpoint_cache "$ENV{HULLPOINT_CACHE}")
  else()
    set(_hullpoint_cache "$ENV{HOME}/.cache/hullpoint")
  endif()
  list(APPEND CMAKE_PREFIX_PATH "${_hullpoint_cache}/kokkos-3.4.01-${HULLPOINT_PROVISIONED_KOKKOS}")
endif()

find_package(Kokkos 3.4 REQUIRED)
message(STATUS "hullpoint: Kokkos ${Kokkos_VERSION} from ${Kokkos_DIR}, devices: ${Kokkos_DEVICES}")

# Backends in the order the tests enumerate them (tests/common/backends.hpp).
set(HULLPOINT_BACKENDS "")
foreach(_dev SERIAL OPENMP CUDA)
  if(_dev IN_LIST Kokkos_DEVICES)
    list(APPEND HULLPOINT_BACKENDS ${_dev})
  endif()
endforeach()
if("CUDA" IN_LIST Kokkos_DEVICES)
  set(HULLPOINT_HAS_CUDA ON)
else()
  set(HULLPOINT_HAS_CUDA OFF)
endif()
include(HullpointCuda)        # hullpoint_cuda_targets(target): sm_90 code beside Kokkos' arch
