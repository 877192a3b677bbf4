# hullpoint-taylor: the copper Taylor anvil (issue 8). Deck schema: taylor_config.hpp.
add_executable(hullpoint-taylor main.cpp taylor_config.cpp taylor_output.cpp)
target_link_libraries(hullpoint-taylor PRIVATE hullpoint_app_common)
target_compile_definitions(hullpoint-taylor PRIVATE HULLPOINT_TAYLOR_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_outline.py")
hullpoint_warnings(hullpoint-taylor)
install(TARGETS hullpoint-taylor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
