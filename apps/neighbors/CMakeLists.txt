# hullpoint-neighbors: Interior Hull neighbors of points given as CSV.
find_package(CLI11 2 CONFIG REQUIRED)
add_executable(hullpoint-neighbors
  main.cpp
  neighbors.cpp
  spacing.cpp
  pair_csv.cpp)
target_link_libraries(hullpoint-neighbors PRIVATE hullpoint::hullpoint hullpoint::io CLI11::CLI11)
hullpoint_warnings(hullpoint-neighbors)
install(TARGETS hullpoint-neighbors RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
