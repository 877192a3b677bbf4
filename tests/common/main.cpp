// The one main of every hullpoint test binary: Kokkos lives for the whole run.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <Kokkos_Core.hpp>

#include <cstdlib>

int main(int argc, char* argv[]) {
  // What Kokkos recommends for unit tests; without it Kokkos 3.4 prints a
  // warning on stdout, where ctest's test discovery reads the case names.
  setenv("OMP_PROC_BIND", "false", /*overwrite=*/0);
  Kokkos::ScopeGuard kokkos(argc, argv);
  return Catch::Session().run(argc, argv);
}
