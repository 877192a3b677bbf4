# CUDA specifics for hullpoint's own targets (included by HullpointKokkos.cmake).
#
# Kokkos 3.4 knows no Hopper arch: its flags give sm_80 code only, and
# Kokkos::initialize aborts when the major compute capability compiled for
# differs from the GPU's. hullpoint_cuda_targets(target) therefore adds sm_90
# SASS (H100/H200) beside Kokkos' -arch, when all of these hold:
#   - Kokkos enables CUDA and CMAKE_CXX_COMPILER is nvcc_wrapper;
#   - nvcc is 11.8 or newer (the first to know sm_90);
#   - Kokkos' own arch list has no Hopper already (Kokkos >= 4 with HOPPER90);
#   - this nvcc_wrapper passes --generate-code through to nvcc (cmake/kokkos-cuda.sh
#     patches the provisioned one so; a stock 3.4 wrapper hands it to the host compiler).
# HULLPOINT_CUDA_EXTRA_ARCHS (default 90; empty: none) names the extra SASS targets.
set(HULLPOINT_CUDA_EXTRA_ARCHS "90" CACHE STRING
    "Extra CUDA SASS architectures for hullpoint's own targets, beside Kokkos' -arch (e.g. \"90\"; empty for none)")

set(HULLPOINT_CUDA_EXTRA_FLAGS "")
if(HULLPOINT_HAS_CUDA AND NOT "${HULLPOINT_CUDA_EXTRA_ARCHS}" STREQUAL "")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} --version
                  OUTPUT_VARIABLE _hp_nvcc_version ERROR_QUIET RESULT_VARIABLE _hp_rc)
  set(_hp_skip "")
  if(NOT _hp_rc EQUAL 0 OR NOT _hp_nvcc_version MATCHES "Cuda compilation tools, release ([0-9]+\\.[0-9]+)")
    set(_hp_skip "CMAKE_CXX_COMPILER (${CMAKE_CXX_COMPILER}) is not nvcc_wrapper")
  elseif(CMAKE_MATCH_1 VERSION_LESS 11.8)
    set(_hp_skip "nvcc ${CMAKE_MATCH_1} predates sm_90")
  else()
    set(_hp_nvcc "${CMAKE_MATCH_1}")
    file(READ "${CMAKE_CXX_COMPILER}" _hp_wrapper LIMIT 100000)
    if(NOT _hp_wrapper MATCHES "\n *--generate-code=\\*\\)")
      set(_hp_skip "this nvcc_wrapper does not pass --generate-code to nvcc (see cmake/kokkos-cuda.sh)")
    endif()
  endif()
  foreach(_hp_arch IN LISTS HULLPOINT_CUDA_EXTRA_ARCHS)
    if(_hp_skip STREQUAL "" AND NOT Kokkos_ARCH MATCHES "[A-Z]+${_hp_arch}(;|$)")
      list(APPEND HULLPOINT_CUDA_EXTRA_FLAGS "--generate-code=arch=compute_${_hp_arch},code=sm_${_hp_arch}")
    endif()
  endforeach()
  if(_hp_skip STREQUAL "")
    message(STATUS "hullpoint: nvcc ${_hp_nvcc}, Kokkos arch ${Kokkos_ARCH}, extra code for own targets: ${HULLPOINT_CUDA_EXTRA_FLAGS}")
  else()
    message(STATUS "hullpoint: no extra CUDA code targets: ${_hp_skip}")
  endif()
  unset(_hp_nvcc_version)
  unset(_hp_wrapper)
endif()

# Called by hullpoint_warnings(), which every hullpoint target calls.
function(hullpoint_cuda_targets target)
  if(HULLPOINT_HAS_CUDA)
    # Eigen serves as a host-side oracle and baseline only: without this nvcc
    # annotates all of it __host__ __device__ and warns hundreds of times per file.
    target_compile_definitions(${target} PRIVATE EIGEN_NO_CUDA)
  endif()
  if(HULLPOINT_CUDA_EXTRA_FLAGS)
    # Compile only: without relocatable device code each object already holds
    # its finished device code, and the link step adds none.
    target_compile_options(${target} PRIVATE ${HULLPOINT_CUDA_EXTRA_FLAGS})
  endif()
endfunction()

# hullpoint_host_only_sources(source...): compile plain host C++ that has no
# Kokkos kernels with the host compiler alone (nvcc_wrapper --host-only), e.g.
# sources including toml++, whose generic lambdas nvcc's front end rewrites into
# host code that does not compile ("'__T0' was not declared"). nvcc_wrapper hands
# -D values through printf %q there: keep quoted definitions off such sources.
function(hullpoint_host_only_sources)
  if(HULLPOINT_HAS_CUDA AND CMAKE_CXX_COMPILER MATCHES "nvcc_wrapper$")
    set_property(SOURCE ${ARGN} DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} APPEND PROPERTY COMPILE_OPTIONS --host-only)
  endif()
endfunction()
