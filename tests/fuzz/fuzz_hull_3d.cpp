// Fuzz target: per-particle Interior Hull selection in 3D (hull_fuzz.hpp).
#include "hull_fuzz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hullpoint::fuzz::fuzz_interior_hull<3, 48>(data, size);
}
