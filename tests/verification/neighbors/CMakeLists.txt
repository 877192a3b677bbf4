# hullpoint-neighbors run on small lattices (exact neighbor sets of interior
# points) and on bad inputs (exit code 2, message, no output): one ctest
# entry per case of check_neighbors.py.
if(NOT TARGET hullpoint-neighbors)
  return()
endif()
# The system interpreter first: a version manager's shim on PATH can take
# seconds to start, once per test. The script needs the standard library only.
find_program(HULLPOINT_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT HULLPOINT_PYTHON3)
  find_package(Python3 COMPONENTS Interpreter)
  if(NOT Python3_Interpreter_FOUND)
    message(STATUS "hullpoint: no Python 3 interpreter; the hullpoint-neighbors tests are skipped")
    return()
  endif()
  set(HULLPOINT_PYTHON3 ${Python3_EXECUTABLE})
endif()
set(_script ${CMAKE_CURRENT_SOURCE_DIR}/check_neighbors.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_script})
execute_process(COMMAND ${HULLPOINT_PYTHON3} ${_script} - list
                OUTPUT_VARIABLE _cases OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0 OR _cases STREQUAL "")
  message(FATAL_ERROR "check_neighbors.py list failed (${_rc})")
endif()
foreach(_case IN LISTS _cases)
  add_test(NAME app_neighbors.${_case}
           COMMAND ${HULLPOINT_PYTHON3} ${_script} $<TARGET_FILE:hullpoint-neighbors> ${_case})
  hullpoint_threaded_tests(app_neighbors.${_case})
endforeach()
