// A host code that keeps its particles in plain std::vector storage, wraps
// them in unmanaged Views (no copy) and calls hullpoint on them.
#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/core/sym_eigen.hpp>
#include <hullpoint/core/views.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

int main(int argc, char* argv[]) {
  Kokkos::ScopeGuard kokkos(argc, argv);
  using Space = Kokkos::DefaultHostExecutionSpace;

  // A 4 x 1 row of points, spacing 1 along x: column-major (n, 2) storage.
  const int n = 4;
  std::vector<double> xy = {0, 1, 2, 3, /* y: */ 0, 0, 0, 0};
  std::vector<double> lambda_max(n, -1.0);
  hullpoint::UnmanagedHostVectorView x(xy.data(), n, 2);
  hullpoint::UnmanagedHostScalarView out(lambda_max.data(), n);

  // Neighbors: the adjacent points in the row.
  auto list = hullpoint::build_neighbor_list(
      Space(), n, [=](int i) { return (i > 0) + (i < n - 1); },
      [=](int i, hullpoint::NeighborSlot s) {
        int k = 0;
        if (i > 0) s[k++] = i - 1;
        if (i < n - 1) s[k++] = i + 1;
      });
  // Largest eigenvalue of each particle's anisotropy tensor, into the vector.
  Kokkos::parallel_for(
      "consumer::anisotropy", Kokkos::RangePolicy<Space>(0, n), [=](int i) {
        hullpoint::Mat<2> A = hullpoint::Mat<2>::zero();
        for (int k = 0; k < list.count(i); ++k) {
          const int j = list.neighbor(i, k);
          const hullpoint::Vec<2> d{{x(j, 0) - x(i, 0), x(j, 1) - x(i, 1)}};
          hullpoint::add_outer(A, 1.0 / list.count(i), d, d);
        }
        out(i) = hullpoint::sym_eigen(A).lambda[0];
      });
  Kokkos::fence();
  for (int i = 0; i < n; ++i) {
    if (std::abs(lambda_max[i] - 1.0) > 1e-14) {
      std::printf("particle %d: lambda_max = %g, expected 1\n", i, lambda_max[i]);
      return 1;
    }
  }
  std::printf("hullpoint consumer: %d particles ok\n", n);
  return 0;
}
