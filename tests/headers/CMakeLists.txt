# Every public header must compile on its own: one generated source each.
file(GLOB_RECURSE _public_headers CONFIGURE_DEPENDS
  RELATIVE ${PROJECT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/core/include/hullpoint/*.hpp
  ${PROJECT_SOURCE_DIR}/kernels/include/hullpoint/*.hpp)
set(_sources "")
foreach(_header IN LISTS _public_headers)
  if(_header MATCHES "/detail/")
    continue()  # implementation headers are included through the public ones
  endif()
  string(REGEX REPLACE "^(core|kernels)/include/" "" _include "${_header}")
  string(MAKE_C_IDENTIFIER "${_include}" _id)
  set(_source ${CMAKE_CURRENT_BINARY_DIR}/alone_${_id}.cpp)
  file(CONFIGURE OUTPUT ${_source} CONTENT "#include <${_include}>\n#include <${_include}>  // include guard\n")
  list(APPEND _sources ${_source})
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/headers_main.cpp
     CONTENT "// Built from one translation unit per public header.\nint main() { return 0; }\n")
add_executable(test_headers_self_contained ${CMAKE_CURRENT_BINARY_DIR}/headers_main.cpp ${_sources})
target_link_libraries(test_headers_self_contained PRIVATE hullpoint::io)
hullpoint_warnings(test_headers_self_contained)
add_test(NAME headers_self_contained COMMAND test_headers_self_contained)
