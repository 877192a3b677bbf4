// hullpoint-bench: every kernel with its baselines in one binary, so ratios
// come from one run. Google Benchmark flags apply (--benchmark_out=FILE
// --benchmark_out_format=json); --hullpoint_smoke shrinks every problem.
#include "common.hpp"

#include <cstring>
#include <vector>

namespace hullpoint::bench {
bool& smoke() {
  static bool value = false;
  return value;
}
}  // namespace hullpoint::bench

int main(int argc, char** argv) {
  std::vector<char*> args;
  for (int k = 0; k < argc; ++k) {
    if (std::strcmp(argv[k], "--hullpoint_smoke") == 0) hullpoint::bench::smoke() = true;
    else args.push_back(argv[k]);
  }
  int n = static_cast<int>(args.size());
  Kokkos::ScopeGuard kokkos(n, args.data());
  benchmark::AddCustomContext("kokkos_version", std::to_string(KOKKOS_VERSION));
  benchmark::AddCustomContext("execution_space", Kokkos::DefaultExecutionSpace::name());
  benchmark::AddCustomContext("concurrency", std::to_string(Kokkos::DefaultExecutionSpace().concurrency()));
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
