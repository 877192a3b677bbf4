# Toolchain of the `cuda` preset: the C++ compiler is a CUDA Kokkos' nvcc_wrapper.
# In order of precedence:
#   -DCMAKE_CXX_COMPILER=/path/to/nvcc_wrapper          (used as given)
#   -DKokkos_ROOT=/kokkos/install or env Kokkos_ROOT    (its bin/nvcc_wrapper)
#   env HULLPOINT_CACHE, else ~/.cache/hullpoint        (kokkos-3.4.01-cuda/bin/nvcc_wrapper,
#                                                        built by cmake/provision.sh --backend cuda)
# Never Kokkos' exported Kokkos_CXX_COMPILER: it names the wrapper in Kokkos'
# build tree, which provision.sh deletes.
if(NOT DEFINED CMAKE_CXX_COMPILER)
  set(_hp_wrapper "")
  foreach(_hp_root IN ITEMS "${Kokkos_ROOT}" "$ENV{Kokkos_ROOT}")
    if(_hp_wrapper STREQUAL "" AND NOT _hp_root STREQUAL "" AND EXISTS "${_hp_root}/bin/nvcc_wrapper")
      set(_hp_wrapper "${_hp_root}/bin/nvcc_wrapper")
    endif()
  endforeach()
  if(_hp_wrapper STREQUAL "")
    if(DEFINED ENV{HULLPOINT_CACHE} AND NOT "$ENV{HULLPOINT_CACHE}" STREQUAL "")
      set(_hp_cache "$ENV{HULLPOINT_CACHE}")
    else()
      set(_hp_cache "$ENV{HOME}/.cache/hullpoint")
    endif()
    set(_hp_wrapper "${_hp_cache}/kokkos-3.4.01-cuda/bin/nvcc_wrapper")
    if(NOT EXISTS "${_hp_wrapper}")
      message(FATAL_ERROR "hullpoint cuda preset: no ${_hp_wrapper}. Run `bash cmake/provision.sh --backend cuda`, "
                          "or pass -DKokkos_ROOT=<CUDA Kokkos install> (with bin/nvcc_wrapper) "
                          "or -DCMAKE_CXX_COMPILER=<path>/nvcc_wrapper.")
    endif()
  endif()
  set(CMAKE_CXX_COMPILER "${_hp_wrapper}" CACHE FILEPATH "C++ compiler: a CUDA Kokkos' nvcc_wrapper")
  unset(_hp_wrapper)
  unset(_hp_cache)
  unset(_hp_root)
endif()
