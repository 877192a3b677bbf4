# Thin applications: each parses its input, calls the library, writes results.
