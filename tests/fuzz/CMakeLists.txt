# Fuzz targets (issue 9). Each fuzz_<name>.cpp defines LLVMFuzzerTestOneInput.
# By default a target links the seeded driver (fuzz_driver.cpp) and gets a
# ctest entry fuzz.<name> that runs a fixed number of generated inputs.
# With HULLPOINT_LIBFUZZER=ON (clang; the `fuzz` preset) it links libFuzzer
# instead, with AddressSanitizer and UndefinedBehaviorSanitizer, and is run
# by hand (README, "Fuzzing").
option(HULLPOINT_LIBFUZZER "Link the fuzz targets with libFuzzer (clang) instead of the seeded driver" OFF)
# Inputs per ctest entry: the issue's 1e5 hull sets in 2D and 3D, fewer in
# Debug builds (the sanitizer preset), where each input costs ten times more.
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(_runs_hull 10000)
  set(_runs 2000)
else()
  set(_runs_hull 100000)
  set(_runs 20000)
endif()
set(HULLPOINT_FUZZ_RUNS_HULL ${_runs_hull} CACHE STRING "Generated inputs per ctest run of fuzz_hull_2d and fuzz_hull_3d")
set(HULLPOINT_FUZZ_RUNS_MLS ${_runs} CACHE STRING "Generated inputs per ctest run of fuzz_mls_2d and fuzz_mls_3d")
math(EXPR _runs_parsers "${_runs} * 5")
set(HULLPOINT_FUZZ_RUNS_PARSERS ${_runs_parsers} CACHE STRING "Generated inputs per ctest run of fuzz_deck and fuzz_point_csv")
if(HULLPOINT_LIBFUZZER AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HULLPOINT_LIBFUZZER needs clang (the compiler is ${CMAKE_CXX_COMPILER_ID})")
endif()

find_package(Qhull REQUIRED)
find_package(tomlplusplus 3 REQUIRED)

# hullpoint_add_fuzz(NAME RUNS [SOURCES ...] [LIBS ...] [ARGS ...])
function(hullpoint_add_fuzz name runs)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;ARGS" ${ARGN})
  add_executable(${name} ${name}.cpp ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE hullpoint::hullpoint ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/common)
  hullpoint_warnings(${name})
  if(HULLPOINT_LIBFUZZER)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                                           -fno-sanitize-recover=undefined)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    add_test(NAME fuzz.${name} COMMAND ${name} -runs=2000 -seed=1)  # a smoke run; long runs by hand
  else()
    target_sources(${name} PRIVATE fuzz_driver.cpp)
    add_test(NAME fuzz.${name} COMMAND ${name} --runs ${runs} --seed 1 ${ARG_ARGS})
  endif()
  # One thread: a target runs a handful of particles per call, and the
  # results do not depend on the thread count.
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 600 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       ENVIRONMENT "OMP_NUM_THREADS=1;OMP_PROC_BIND=false")
endfunction()

# corpus/hull_*: inputs libFuzzer found failing (replayed first, then mutated).
hullpoint_add_fuzz(fuzz_hull_2d ${HULLPOINT_FUZZ_RUNS_HULL} LIBS Qhull::qhull_r Eigen3::Eigen
                   ARGS --corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/hull_2d)
hullpoint_add_fuzz(fuzz_hull_3d ${HULLPOINT_FUZZ_RUNS_HULL} LIBS Qhull::qhull_r Eigen3::Eigen
                   ARGS --corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/hull_3d)
hullpoint_add_fuzz(fuzz_mls_2d ${HULLPOINT_FUZZ_RUNS_MLS} LIBS Eigen3::Eigen)
hullpoint_add_fuzz(fuzz_mls_3d ${HULLPOINT_FUZZ_RUNS_MLS} LIBS Eigen3::Eigen)

# The parsers: their sources are compiled in (not linked from hullpoint::io),
# so a libFuzzer build instruments them for coverage too.
set(_apps ${PROJECT_SOURCE_DIR}/apps)
hullpoint_add_fuzz(fuzz_deck ${HULLPOINT_FUZZ_RUNS_PARSERS}
                   SOURCES ${PROJECT_SOURCE_DIR}/core/src/deck.cpp ${PROJECT_SOURCE_DIR}/core/src/toml_text.cpp
                           ${_apps}/noh/noh_config.cpp
                           ${_apps}/taylor/taylor_config.cpp ${_apps}/common/hydro_deck.cpp
                   ARGS --corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/deck)
target_include_directories(fuzz_deck PRIVATE ${_apps}/noh ${_apps}/taylor ${_apps}/common
                           $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(fuzz_deck PRIVATE HULLPOINT_NOH_DECK_DIR="${_apps}/noh" HULLPOINT_TAYLOR_DECK_DIR="${_apps}/taylor")
# The driver's corpus: the real decks, copied so that nothing else in apps/ is read.
file(GLOB _decks ${_apps}/noh/*.toml ${_apps}/taylor/*.toml)
file(COPY ${_decks} DESTINATION ${CMAKE_CURRENT_BINARY_DIR}/corpus/deck)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_decks})

hullpoint_add_fuzz(fuzz_point_csv ${HULLPOINT_FUZZ_RUNS_PARSERS} SOURCES ${PROJECT_SOURCE_DIR}/core/src/point_csv.cpp
                   ARGS --corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/point_csv)
