# The bad-input catalogue (catalogue.toml): one ctest entry bad_input.<name>
# per case, run by run_bad_input.py against the real programs (ctest -R
# bad_input). The cases of hullpoint-noh and hullpoint-taylor need the apps
# with HDF5 (snapshots); none run in a CUDA build (Kokkos needs a GPU to start).
if(NOT HULLPOINT_ENABLE_APPS OR HULLPOINT_HAS_CUDA)
  return()
endif()
# The system interpreter: catalogue.toml is read with tomllib (Python 3.11).
find_program(HULLPOINT_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT HULLPOINT_PYTHON3)
  message(STATUS "hullpoint: no /usr/bin/python3; the bad-input catalogue is skipped")
  return()
endif()
set(_script ${CMAKE_CURRENT_SOURCE_DIR}/run_bad_input.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_script} ${CMAKE_CURRENT_SOURCE_DIR}/catalogue.toml)
set(_programs "")
set(_paths "")
foreach(_program hullpoint-noh hullpoint-taylor hullpoint-neighbors)
  if(TARGET ${_program} AND (HULLPOINT_ENABLE_HDF5 OR _program STREQUAL "hullpoint-neighbors"))
    list(APPEND _programs ${_program})
    list(APPEND _paths "${_program}=$<TARGET_FILE:${_program}>")
  endif()
endforeach()
if(NOT _programs)
  return()
endif()
execute_process(COMMAND ${HULLPOINT_PYTHON3} ${_script} --list ${_programs}
                OUTPUT_VARIABLE _cases OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0 OR _cases STREQUAL "")
  message(WARNING "hullpoint: run_bad_input.py --list failed (${_rc}; it needs Python 3.11); the bad-input catalogue is skipped")
  return()
endif()
foreach(_case IN LISTS _cases)
  add_test(NAME bad_input.${_case}
           COMMAND ${HULLPOINT_PYTHON3} ${_script} ${_case} ${CMAKE_CURRENT_BINARY_DIR}/${_case} ${_paths})
  set_tests_properties(bad_input.${_case} PROPERTIES LABELS bad_input SKIP_RETURN_CODE 77 TIMEOUT 600)
endforeach()
