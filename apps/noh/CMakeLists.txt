# hullpoint-noh: the Noh implosion (issue 7). Deck schema: noh_config.hpp.
add_executable(hullpoint-noh main.cpp noh_config.cpp noh_output.cpp)
target_link_libraries(hullpoint-noh PRIVATE hullpoint_app_common)
target_compile_definitions(hullpoint-noh PRIVATE HULLPOINT_NOH_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_profile.py")
hullpoint_warnings(hullpoint-noh)
install(TARGETS hullpoint-noh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
