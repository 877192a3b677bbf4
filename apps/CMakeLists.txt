# Thin applications: each parses its input, calls the library, writes results.
add_subdirectory(common)
add_subdirectory(neighbors)
add_subdirectory(noh)
add_subdirectory(taylor)
