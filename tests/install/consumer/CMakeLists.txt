# A downstream host code: finds the installed hullpoint package and links it.
cmake_minimum_required(VERSION 3.25)
project(hullpoint_consumer LANGUAGES CXX)
find_package(hullpoint 0.1 REQUIRED)
add_executable(hullpoint_consumer main.cpp)
target_link_libraries(hullpoint_consumer PRIVATE hullpoint::hullpoint)
