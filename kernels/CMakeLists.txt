# The kernels are headers on the same hullpoint::hullpoint target as core.
target_include_directories(hullpoint INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
install(DIRECTORY include/hullpoint/kernels DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hullpoint)
