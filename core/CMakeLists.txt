# hullpoint::hullpoint: header-only core and kernels on Kokkos.
add_library(hullpoint INTERFACE)
add_library(hullpoint::hullpoint ALIAS hullpoint)
target_include_directories(hullpoint INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hullpoint INTERFACE Kokkos::kokkos)
target_compile_features(hullpoint INTERFACE cxx_std_17)
install(DIRECTORY include/hullpoint/core DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hullpoint)

# hullpoint::io: compiled file output (atomic writes; HDF5/XDMF where enabled).
add_library(hullpoint_io
  src/atomic_file.cpp
  src/point_csv.cpp
  src/snapshot.cpp
  src/restart.cpp
  src/json_summary.cpp
  src/deck.cpp
  src/toml_text.cpp
  src/progress.cpp)
add_library(hullpoint::io ALIAS hullpoint_io)
set_target_properties(hullpoint_io PROPERTIES EXPORT_NAME io OUTPUT_NAME hullpoint_io)
target_link_libraries(hullpoint_io PUBLIC hullpoint)
# Decks and summaries: toml++ is compiled header-only into deck.cpp, so a
# consumer needs neither its package nor its shared library; nlohmann_json is
# public because json_summary.hpp takes a nlohmann::json.
find_package(tomlplusplus 3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
target_include_directories(hullpoint_io PRIVATE $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(hullpoint_io PUBLIC nlohmann_json::nlohmann_json)
hullpoint_host_only_sources(src/deck.cpp)  # toml++ does not pass nvcc's front end
# No Kokkos in these: nvcc would spend half a minute each on nothing.
hullpoint_host_only_sources(src/atomic_file.cpp src/point_csv.cpp src/progress.cpp src/toml_text.cpp)
set_property(SOURCE src/json_summary.cpp APPEND PROPERTY COMPILE_DEFINITIONS HULLPOINT_VERSION_STRING="${PROJECT_VERSION}")
if(HULLPOINT_ENABLE_HDF5)
  # HDF5 stays behind hullpoint::io's compiled interface: its headers are
  # private and its libraries are linked by path, so a consumer needs no
  # find_package(HDF5) (whose module would also demand a C compiler).
  target_include_directories(hullpoint_io PRIVATE ${HDF5_C_INCLUDE_DIRS})
  target_compile_definitions(hullpoint_io PRIVATE ${HDF5_C_DEFINITIONS})
  target_link_libraries(hullpoint_io PUBLIC ${HDF5_C_LIBRARIES})
  target_compile_definitions(hullpoint_io PUBLIC HULLPOINT_HAS_HDF5=1)
endif()
hullpoint_warnings(hullpoint_io)
install(DIRECTORY include/hullpoint/io DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hullpoint)
