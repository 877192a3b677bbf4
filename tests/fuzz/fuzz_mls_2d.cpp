// Fuzz target: MLS gradients, intercepts, divergence and interpolation in 2D (mls_fuzz.hpp).
#include "mls_fuzz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hullpoint::fuzz::fuzz_mls<2>(data, size);
}
