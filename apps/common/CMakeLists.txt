# What the simulation apps share: command line, restart bookkeeping, the
# time loop with its interval outputs, and plots drawn by Python scripts.
add_library(hullpoint_app_common STATIC app_options.cpp hydro_deck.cpp plot_script.cpp restart_setup.cpp)
target_link_libraries(hullpoint_app_common PUBLIC hullpoint::io)
target_include_directories(hullpoint_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
hullpoint_warnings(hullpoint_app_common)
hullpoint_host_only_sources(app_options.cpp plot_script.cpp)  # no Kokkos in them
