find_package(benchmark REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_executable(hullpoint-bench
  main.cpp
  stream_triad.cpp
  core_math.cpp
  mls.cpp
  tensor_viscosity.cpp
  interior_hull.cpp
  hull_engine.cpp
  candidate_walk.cpp
  noh_step.cpp)
find_package(Qhull REQUIRED)
target_link_libraries(hullpoint-bench PRIVATE hullpoint::hullpoint benchmark::benchmark Eigen3::Eigen)
target_link_libraries(hullpoint-bench PRIVATE Qhull::qhull_r)
hullpoint_warnings(hullpoint-bench)
install(TARGETS hullpoint-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Each benchmark family once at a tiny size as a ctest smoke run (it checks
# that the benchmark still runs; timings are never checked in tests).
set(HULLPOINT_BENCH_FAMILIES
  stream_triad
  sym_eigen eigen_sym_eigen spd_solve eigen_spd_solve
  mls_gradient mls_divergence eigen_mls_gradient eigen_mls_divergence
  tensor_viscosity
  interior_hull qhull_per_particle qhull_delaunay hull_engine
  candidate_walk
  noh_step)
if(HULLPOINT_ENABLE_TESTS AND NOT HULLPOINT_HAS_CUDA)
  foreach(_family IN LISTS HULLPOINT_BENCH_FAMILIES)
    add_test(NAME bench_smoke.${_family}
             COMMAND hullpoint-bench --hullpoint_smoke --benchmark_min_time=0.001 "--benchmark_filter=^${_family}(/|$)")
    # SkipWithError prints ERROR OCCURRED and still exits 0.
    set_tests_properties(bench_smoke.${_family} PROPERTIES
                         FAIL_REGULAR_EXPRESSION "Failed to match any benchmarks;ERROR OCCURRED")
  endforeach()
endif()
