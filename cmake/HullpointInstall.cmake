# install(EXPORT) of hullpoint::hullpoint and hullpoint::io with a package
# config that finds the same Kokkos (and HDF5) the library was built with.
include(CMakePackageConfigHelpers)
set(HULLPOINT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/hullpoint)

install(TARGETS hullpoint hullpoint_io EXPORT hullpointTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT hullpointTargets NAMESPACE hullpoint:: DESTINATION ${HULLPOINT_INSTALL_CMAKEDIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/hullpointConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/hullpointConfig.cmake
  INSTALL_DESTINATION ${HULLPOINT_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hullpointConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/hullpointConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/hullpointConfigVersion.cmake
  DESTINATION ${HULLPOINT_INSTALL_CMAKEDIR})
