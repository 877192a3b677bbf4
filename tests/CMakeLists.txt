find_package(Catch2 2.13 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(Catch)

add_library(hullpoint_test_main STATIC common/main.cpp)
target_link_libraries(hullpoint_test_main PUBLIC Catch2::Catch2 Kokkos::kokkos)
target_include_directories(hullpoint_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
set(HULLPOINT_TEST_BACKENDS "${HULLPOINT_BACKENDS}" CACHE STRING
    "Execution spaces the kernel tests run on (subset of: ${HULLPOINT_BACKENDS})")
foreach(_backend IN LISTS HULLPOINT_TEST_BACKENDS)
  if(NOT _backend IN_LIST HULLPOINT_BACKENDS)
    message(FATAL_ERROR "HULLPOINT_TEST_BACKENDS names ${_backend}, which this Kokkos does not enable (${HULLPOINT_BACKENDS})")
  endif()
endforeach()
set(_test_backends "")  # in the canonical order of HULLPOINT_BACKENDS, as backends.hpp lists them
foreach(_backend IN LISTS HULLPOINT_BACKENDS)
  if(_backend IN_LIST HULLPOINT_TEST_BACKENDS)
    list(APPEND _test_backends ${_backend})
    target_compile_definitions(hullpoint_test_main PUBLIC HULLPOINT_TEST_BACKEND_${_backend}=1)
  endif()
endforeach()

# OpenMP threads of each threaded test: the OpenMP entries of the kernel
# tests and the app runs. ctest -j N counts such a test as that many
# processors (PROCESSORS), so it runs N / HULLPOINT_TEST_THREADS of them at
# once instead of N tests that each start a thread per core.
set(HULLPOINT_TEST_THREADS 2 CACHE STRING "OpenMP threads of each threaded test (its ctest PROCESSORS)")
if(NOT HULLPOINT_TEST_THREADS MATCHES "^[1-9][0-9]*$")
  message(FATAL_ERROR "HULLPOINT_TEST_THREADS must be a positive integer, not '${HULLPOINT_TEST_THREADS}'")
endif()
set(_threaded_test_properties PROCESSORS ${HULLPOINT_TEST_THREADS} ENVIRONMENT OMP_NUM_THREADS=${HULLPOINT_TEST_THREADS})

# hullpoint_threaded_tests(TEST ...): the same for tests added with add_test.
function(hullpoint_threaded_tests)
  set_tests_properties(${ARGN} PROPERTIES PROCESSORS ${HULLPOINT_TEST_THREADS})
  set_property(TEST ${ARGN} APPEND PROPERTY ENVIRONMENT OMP_NUM_THREADS=${HULLPOINT_TEST_THREADS})
endfunction()

# hullpoint_add_test(NAME SOURCES ... [LIBS ...] [HOST_ONLY])
# Kernel tests are TEMPLATE_LIST_TEST_CASEs over Backends; each instance
# becomes one ctest entry named "<NAME>: <case> - Backends - <k> [<BACKEND>]".
# Every entry carries the label "unit" (ctest -L unit: the sanitizer run).
# HOST_ONLY binaries hold plain TEST_CASEs (parsers, host-side tools).
# The target unit_tests builds them all.
add_custom_target(unit_tests)
function(hullpoint_add_test name)
  cmake_parse_arguments(ARG "HOST_ONLY" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  add_dependencies(unit_tests ${name})
  target_link_libraries(${name} PRIVATE hullpoint_test_main hullpoint::hullpoint Eigen3::Eigen ${ARG_LIBS})
  hullpoint_warnings(${name})
  if(HULLPOINT_HAS_CUDA)
    # Listing the cases would run the binary at build time, which needs a GPU:
    # one ctest entry per binary; bench/gpu-check.sh runs them on the card.
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS unit)
  elseif(ARG_HOST_ONLY)
    catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES LABELS unit)
  else()
    set(_index 0)
    foreach(_backend IN LISTS _test_backends)
      set(_properties LABELS unit)
      if(_backend STREQUAL "OPENMP")
        list(APPEND _properties ${_threaded_test_properties})
      endif()
      catch_discover_tests(${name} TEST_SPEC "*- ${_index}" TEST_PREFIX "${name}: "
                           TEST_SUFFIX " [${_backend}]" PROPERTIES ${_properties})
      math(EXPR _index "${_index} + 1")
    endforeach()
  endif()
endfunction()

add_subdirectory(unit)
add_subdirectory(verification)
add_subdirectory(verification/neighbors)
add_subdirectory(bad_inputs)
add_subdirectory(headers)
add_subdirectory(install)
if(NOT HULLPOINT_HAS_CUDA)
  add_subdirectory(fuzz)  # host-only fuzz targets (issue 9)
endif()
