# Install hullpoint into a scratch prefix, then configure, build and run the
# downstream project in tests/install/consumer against it, as a host code would.
set(_prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
set(_consumer_build ${CMAKE_CURRENT_BINARY_DIR}/consumer-build)
add_test(NAME install_package
  COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${_prefix})
add_test(NAME install_consumer_configure
  COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/consumer -B ${_consumer_build}
          -DCMAKE_PREFIX_PATH=${_prefix} -DCMAKE_BUILD_TYPE=Release
          -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
add_test(NAME install_consumer_build COMMAND ${CMAKE_COMMAND} --build ${_consumer_build})
add_test(NAME install_consumer_run COMMAND ${_consumer_build}/hullpoint_consumer)
set_tests_properties(install_package PROPERTIES FIXTURES_SETUP hullpoint_installed)
set_tests_properties(install_consumer_configure PROPERTIES FIXTURES_REQUIRED hullpoint_installed
                     FIXTURES_SETUP consumer_configured)
set_tests_properties(install_consumer_build PROPERTIES FIXTURES_REQUIRED consumer_configured
                     FIXTURES_SETUP consumer_built)
set_tests_properties(install_consumer_run PROPERTIES FIXTURES_REQUIRED consumer_built)
if(HULLPOINT_HAS_CUDA)
  set_tests_properties(install_consumer_run PROPERTIES DISABLED TRUE)  # needs a GPU
endif()
