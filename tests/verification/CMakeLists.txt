# Verification: programs run end to end and their files read by outside
# tools. noh_output: snapshots, XDMF sidecars and series, profile.csv and
# profile.png of hullpoint-noh, read back with h5py (skipped when
# /usr/bin/python3 has no h5py).
if(HULLPOINT_ENABLE_HDF5)
  add_executable(noh_output_writer noh_output_writer.cpp ${PROJECT_SOURCE_DIR}/apps/noh/noh_output.cpp
                 ${PROJECT_SOURCE_DIR}/apps/common/plot_script.cpp)
  target_link_libraries(noh_output_writer PRIVATE hullpoint::io)
  target_include_directories(noh_output_writer PRIVATE ${PROJECT_SOURCE_DIR}/apps/noh ${PROJECT_SOURCE_DIR}/apps/common)
  hullpoint_warnings(noh_output_writer)
  set(_noh_out ${CMAKE_CURRENT_BINARY_DIR}/noh_output)
  set(_noh_plot ${PROJECT_SOURCE_DIR}/apps/noh/plot_profile.py)
  add_test(NAME noh_output_write COMMAND noh_output_writer ${_noh_out} ${_noh_plot})
  add_test(NAME noh_output_h5py
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_noh_output.py ${_noh_out} ${_noh_plot})
  set_tests_properties(noh_output_write PROPERTIES FIXTURES_SETUP noh_output)
  set_tests_properties(noh_output_h5py PROPERTIES FIXTURES_REQUIRED noh_output SKIP_RETURN_CODE 77)
  if(HULLPOINT_HAS_CUDA)
    set_tests_properties(noh_output_write noh_output_h5py PROPERTIES DISABLED TRUE)  # Kokkos needs a GPU to start
  endif()
endif()
# hullpoint-taylor end to end on short runs of its decks: deck errors (exit
# 2, nothing written), the outputs and invariants of a few steps in rz and
# 3D, restart equivalence byte for byte, and the snapshots' rate parts.
if(HULLPOINT_ENABLE_APPS AND HULLPOINT_ENABLE_HDF5 AND NOT HULLPOINT_HAS_CUDA)
  foreach(_case bad_deck short_run deck_3d restart to_rest to_rest_2x to_rest_3d rate_parts)
    add_test(NAME taylor_app_${_case}
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_taylor_app.py $<TARGET_FILE:hullpoint-taylor>
              ${PROJECT_SOURCE_DIR}/apps/taylor ${CMAKE_CURRENT_BINARY_DIR}/taylor_app ${_case})
  endforeach()
  # The 2x and 3D decks to rest take 1-2 min each in Release on 2 cores.
  if(CMAKE_BUILD_TYPE STREQUAL "Debug")
    set_tests_properties(taylor_app_to_rest_2x taylor_app_to_rest_3d PROPERTIES TIMEOUT 7200)
  else()
    set_tests_properties(taylor_app_to_rest_2x taylor_app_to_rest_3d PROPERTIES TIMEOUT 1200)
  endif()
  set_tests_properties(taylor_app_rate_parts PROPERTIES SKIP_RETURN_CODE 77)  # without h5py
endif()
# An independent reference for the Taylor anvil (issue 8): a classical HEMP-style
# rz hydrocode with the decks' copper model that shares no code with
# hullpoint, checked on its own invariants (energy balance, mass, the elastic
# bar's wave time, convergence under refinement) and on its constants against
# the rz deck's. Plain C++; 15 s in all.
if(NOT HULLPOINT_HAS_CUDA)
  add_executable(taylor_reference taylor_reference.cpp)
  hullpoint_warnings(taylor_reference)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(taylor_reference PRIVATE -ffp-contract=off)  # the README's figures to the last digit
  endif()
  add_test(NAME taylor_reference_oracle
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_taylor_reference.py $<TARGET_FILE:taylor_reference>
            ${PROJECT_SOURCE_DIR}/apps/taylor/taylor-cu-190-rz.toml)
endif()
# The same for the Noh implosion (issue 7): a classical 1-D Lagrangian code
# with the paper's viscosity in its 1-D form, checked on the planar exact
# solution, its energy balance, first-order convergence in cylindrical and
# spherical symmetry, and its constants against the paper deck's. Under 2 s.
if(NOT HULLPOINT_HAS_CUDA)
  add_executable(noh_reference noh_reference.cpp)
  hullpoint_warnings(noh_reference)
  add_test(NAME noh_reference_oracle
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_noh_reference.py $<TARGET_FILE:noh_reference>
            ${PROJECT_SOURCE_DIR}/apps/noh/noh-rz.toml)
endif()
# hullpoint-noh against the exact solution (issue 7): the cylindrical
# paper-size case within the issue's tolerances, the L1 error falling from
# the rz paper case to its 2x refinement, the 3D octant running to its end,
# restart equivalence, and the snapshots' rate parts (a diagnostic
# that changes no result).
if(HULLPOINT_ENABLE_APPS AND HULLPOINT_ENABLE_HDF5 AND NOT HULLPOINT_HAS_CUDA)
  foreach(_case cylindrical refinement spherical_3d restart rate_parts)
    add_test(NAME noh_app_${_case}
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_noh_app.py $<TARGET_FILE:hullpoint-noh>
              ${PROJECT_SOURCE_DIR}/apps/noh ${CMAKE_CURRENT_BINARY_DIR}/noh_app ${_case})
  endforeach()
  # The 2x run and the 3D octant take ~3 min each in Release on 2 cores, ~10 times longer unoptimised and sanitized.
  if(CMAKE_BUILD_TYPE STREQUAL "Debug")
    set_tests_properties(noh_app_refinement noh_app_spherical_3d PROPERTIES TIMEOUT 7200)
  else()
    set_tests_properties(noh_app_refinement noh_app_spherical_3d PROPERTIES TIMEOUT 1200)
  endif()
  # The short restart run is the app run of the sanitizer job (ctest -L smoke).
  set_tests_properties(noh_app_restart PROPERTIES LABELS smoke)
  set_tests_properties(noh_app_rate_parts PROPERTIES SKIP_RETURN_CODE 77)  # without h5py
  hullpoint_threaded_tests(noh_app_cylindrical noh_app_refinement noh_app_spherical_3d noh_app_restart
                           noh_app_rate_parts)
endif()
# Issue 9: hullpoint-noh killed at several moments, every file it left
# checked (crash_safe_output); the apps' results with 1 and 2 threads and
# with permuted input compared bit for bit (determinism_*); their --help and
# --kokkos-help (app_help).
if(HULLPOINT_ENABLE_APPS AND HULLPOINT_ENABLE_HDF5 AND NOT HULLPOINT_HAS_CUDA)
  set(_v ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME crash_safe_output COMMAND /usr/bin/python3 ${_v}/check_crash_safe.py $<TARGET_FILE:hullpoint-noh>
                                          ${_v}/noh-rz-small.toml ${CMAKE_CURRENT_BINARY_DIR}/crash_safe)
  add_test(NAME determinism_noh_threads COMMAND /usr/bin/python3 ${_v}/check_determinism.py noh_threads
                                        $<TARGET_FILE:hullpoint-noh> ${_v}/noh-rz-small.toml ${CMAKE_CURRENT_BINARY_DIR}/determinism_noh)
  add_test(NAME app_help COMMAND /usr/bin/python3 ${_v}/check_app_help.py ${CMAKE_CURRENT_BINARY_DIR}/app_help
                                 $<TARGET_FILE:hullpoint-noh> $<TARGET_FILE:hullpoint-taylor>
                                 $<TARGET_FILE:hullpoint-neighbors>)
  set_tests_properties(crash_safe_output PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  set_tests_properties(determinism_noh_threads PROPERTIES PROCESSORS 2)  # it sets 1 and 2 threads itself
endif()
if(HULLPOINT_ENABLE_APPS AND NOT HULLPOINT_HAS_CUDA)
  add_test(NAME determinism_neighbors COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_determinism.py neighbors
                                      $<TARGET_FILE:hullpoint-neighbors> ${CMAKE_CURRENT_BINARY_DIR}/determinism_neighbors)
  set_tests_properties(determinism_neighbors PROPERTIES PROCESSORS 2)  # as determinism_noh_threads
endif()
# bench/plot_bench.py: its ratios from a crafted file, its table and figure
# from a smoke run of hullpoint-bench, its refusal of a broken file.
if(HULLPOINT_ENABLE_BENCH AND NOT HULLPOINT_HAS_CUDA)
  add_test(NAME bench_plot
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_plot.py $<TARGET_FILE:hullpoint-bench>
            ${PROJECT_SOURCE_DIR}/bench/plot_bench.py ${CMAKE_CURRENT_BINARY_DIR}/bench_plot)
  set_tests_properties(bench_plot PROPERTIES SKIP_RETURN_CODE 77)
  hullpoint_threaded_tests(bench_plot)
endif()
