hullpoint_add_test(test_core_math SOURCES test_sym_eigen.cpp test_spd_solve.cpp)
hullpoint_add_test(test_neighbor_list SOURCES test_neighbor_list.cpp)
hullpoint_add_test(test_candidate_search SOURCES test_candidate_search.cpp)
hullpoint_add_test(test_tensor_viscosity SOURCES test_tensor_viscosity.cpp)
hullpoint_add_test(test_materials SOURCES test_mie_gruneisen.cpp test_hypoelastic.cpp test_plasticity.cpp)
hullpoint_add_test(test_mls SOURCES test_mls_exactness.cpp test_mls_properties.cpp test_mls_degenerate.cpp)
hullpoint_add_test(test_point_csv SOURCES test_point_csv.cpp LIBS hullpoint::io HOST_ONLY)
find_package(Qhull REQUIRED)
hullpoint_add_test(test_interior_hull SOURCES test_interior_hull_oracle.cpp test_interior_hull_lattice.cpp test_interior_hull_invariance.cpp test_interior_hull_degenerate.cpp LIBS Qhull::qhull_r)
hullpoint_add_test(test_fuzz_regressions SOURCES test_fuzz_regressions.cpp LIBS Qhull::qhull_r)  # tests/fuzz findings
hullpoint_add_test(test_io SOURCES test_io_restart.cpp test_io_snapshot.cpp test_io_summary.cpp test_io_deck.cpp ${PROJECT_SOURCE_DIR}/apps/noh/noh_config.cpp ${PROJECT_SOURCE_DIR}/apps/common/hydro_deck.cpp LIBS hullpoint::io HOST_ONLY)
target_include_directories(test_io PRIVATE ${PROJECT_SOURCE_DIR}/apps/noh ${PROJECT_SOURCE_DIR}/apps/common)  # the hullpoint-noh deck schema
target_compile_definitions(test_io PRIVATE HULLPOINT_NOH_DECK_DIR="${PROJECT_SOURCE_DIR}/apps/noh")
hullpoint_add_test(test_noh SOURCES test_noh.cpp)
hullpoint_add_test(test_noh_metrics SOURCES test_noh_metrics.cpp HOST_ONLY)
hullpoint_add_test(test_dual_hydro SOURCES test_dual_hydro.cpp test_hourglass_damping.cpp test_compatible_force.cpp
                   test_rate_parts.cpp)
hullpoint_add_test(test_state_checks SOURCES test_state_checks.cpp)  # bad-run checks of the stepper (issue 9)
hullpoint_add_test(test_determinism SOURCES test_determinism.cpp HOST_ONLY)  # Serial vs OpenMP, input permutations
hullpoint_add_test(test_taylor SOURCES test_taylor.cpp)
set(_apps ${PROJECT_SOURCE_DIR}/apps)
hullpoint_add_test(test_taylor_deck SOURCES test_taylor_deck.cpp ${_apps}/taylor/taylor_config.cpp
                   ${_apps}/common/hydro_deck.cpp LIBS hullpoint::io HOST_ONLY)
target_include_directories(test_taylor_deck PRIVATE ${_apps}/taylor ${_apps}/common)  # the hullpoint-taylor deck schema
target_compile_definitions(test_taylor_deck PRIVATE HULLPOINT_TAYLOR_DECK_DIR="${_apps}/taylor")
