# Every public header must compile on its own: one generated source each.
# Under nvcc one source includes them all instead: the host builds check
# self-containment, and each nvcc source costs ~15 s of Kokkos' CUDA headers.
file(GLOB_RECURSE _public_headers CONFIGURE_DEPENDS
  RELATIVE ${PROJECT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/core/include/hullpoint/*.hpp
  ${PROJECT_SOURCE_DIR}/kernels/include/hullpoint/*.hpp)
set(_sources "")
set(_all_includes "")
foreach(_header IN LISTS _public_headers)
  if(_header MATCHES "/detail/")
    continue()  # implementation headers are included through the public ones
  endif()
  string(REGEX REPLACE "^(core|kernels)/include/" "" _include "${_header}")
  if(HULLPOINT_HAS_CUDA)
    string(APPEND _all_includes "#include <${_include}>\n")
  else()
    string(MAKE_C_IDENTIFIER "${_include}" _id)
    set(_source ${CMAKE_CURRENT_BINARY_DIR}/alone_${_id}.cpp)
    file(CONFIGURE OUTPUT ${_source} CONTENT "#include <${_include}>\n#include <${_include}>  // include guard\n")
    list(APPEND _sources ${_source})
  endif()
endforeach()
if(HULLPOINT_HAS_CUDA)
  set(_source ${CMAKE_CURRENT_BINARY_DIR}/all_headers.cpp)
  file(CONFIGURE OUTPUT ${_source} CONTENT "${_all_includes}")
  list(APPEND _sources ${_source})
endif()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/headers_main.cpp
     CONTENT "// Built from one translation unit per public header.\nint main() { return 0; }\n")
add_executable(test_headers_self_contained ${CMAKE_CURRENT_BINARY_DIR}/headers_main.cpp ${_sources})
target_link_libraries(test_headers_self_contained PRIVATE hullpoint::io)
hullpoint_warnings(test_headers_self_contained)
add_test(NAME headers_self_contained COMMAND test_headers_self_contained)
