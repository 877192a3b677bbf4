#pragma once
// Shared pieces of hullpoint-bench: problem sizes (tiny under
// --hullpoint_smoke), fenced manual timing, and the rate counters every
// kernel benchmark reports.

#include <benchmark/benchmark.h>

#include <Kokkos_Core.hpp>
#include <hullpoint/core/particle_flags.hpp>

#include <chrono>
#include <cstdint>

namespace hullpoint::bench {

// Set by main() from --hullpoint_smoke: every benchmark shrinks to a size
// that runs in milliseconds, so ctest can check that each one still works.
bool& smoke();

// Deterministic jitter in [-1, 1) from a particle index and a coordinate.
inline double hash_unit(long i, int a) {
  std::uint64_t z = static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(a + 1) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

inline long problem_size(long full, long tiny = 256) { return smoke() ? tiny : full; }

// Moves each point by up to `amount` per axis, except along the axes of the
// symmetry planes it lies on (flags::symmetry), so it stays on them.
template <class X, class Flags>
void jitter(const X& x, const Flags& flags, long salt, double amount) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), x);
  auto f = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), flags);
  for (std::size_t i = 0; i < h.extent(0); ++i)
    for (std::size_t a = 0; a < h.extent(1); ++a)
      if (!(f(i) & hullpoint::flags::symmetry(static_cast<int>(a))))
        h(i, a) += amount * hash_unit(salt + static_cast<long>(i), static_cast<int>(a));
  Kokkos::deep_copy(x, h);
}

// Times one call of f between fences (UseManualTime), so asynchronous device
// work is measured, not its launch.
template <class F>
void time_iteration(benchmark::State& state, F&& f) {
  Kokkos::fence();
  const auto t0 = std::chrono::steady_clock::now();
  f();
  Kokkos::fence();
  const auto t1 = std::chrono::steady_clock::now();
  state.SetIterationTime(std::chrono::duration<double>(t1 - t0).count());
}

// particles_per_second on every kernel benchmark, bytes_per_second where the
// kernel's memory traffic is known (per iteration).
inline void set_rates(benchmark::State& state, double particles, double bytes = 0.0) {
  state.counters["particles_per_second"] =
      benchmark::Counter(particles, benchmark::Counter::kIsIterationInvariantRate);
  if (bytes > 0.0) {
    state.counters["bytes_per_second"] = benchmark::Counter(bytes, benchmark::Counter::kIsIterationInvariantRate);
  }
}

}  // namespace hullpoint::bench
