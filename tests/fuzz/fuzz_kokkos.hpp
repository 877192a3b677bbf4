#pragma once
// Kokkos for the kernel fuzz targets: initialised on the first input (a
// libFuzzer binary has no main of ours), finalised at exit.

#include <Kokkos_Core.hpp>

#include <cstdlib>

namespace hullpoint::fuzz {

inline void ensure_kokkos() {
  static const bool ready = [] {
    setenv("OMP_PROC_BIND", "false", /*overwrite=*/0);  // else Kokkos 3.4 warns on every start
    int argc = 1;
    char name[] = "hullpoint-fuzz";
    char* argv[] = {name, nullptr};
    Kokkos::initialize(argc, argv);
    std::atexit([] { Kokkos::finalize(); });
    return true;
  }();
  (void)ready;
}

}  // namespace hullpoint::fuzz
