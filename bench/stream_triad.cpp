// STREAM triad a = b + s c on the default execution space: the memory
// bandwidth every other kernel's bytes_per_second is compared with.
#include "common.hpp"

namespace {

void stream_triad(benchmark::State& state) {
  const long n = hullpoint::bench::problem_size(state.range(0), 1024);
  using Space = Kokkos::DefaultExecutionSpace;
  Kokkos::View<double*, Space::memory_space> a("hullpoint::bench::a", n), b("hullpoint::bench::b", n),
      c("hullpoint::bench::c", n);
  Kokkos::deep_copy(b, 1.0);
  Kokkos::deep_copy(c, 2.0);
  const double s = 3.0;
  for (auto _ : state) {
    hullpoint::bench::time_iteration(state, [&] {
      Kokkos::parallel_for(
          "hullpoint::bench::stream_triad", Kokkos::RangePolicy<Space>(0, n),
          KOKKOS_LAMBDA(long i) { a(i) = b(i) + s * c(i); });
    });
  }
  hullpoint::bench::set_rates(state, static_cast<double>(n), 3.0 * sizeof(double) * n);
}

}  // namespace

// 2^24 doubles: 128 MiB per array, far beyond any cache.
BENCHMARK(stream_triad)->Name("stream_triad")->Arg(1L << 24)->UseManualTime()->Unit(benchmark::kMillisecond);
