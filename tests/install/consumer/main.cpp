// A host code that keeps its particles in plain std::vector storage, wraps
// them in unmanaged Views (no copy) and calls a hullpoint kernel on them: the
// MLS velocity gradient of a linear velocity field on a small staggered patch.
#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/core/views.hpp>
#include <hullpoint/kernels/mls_gradient.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

int main(int argc, char* argv[]) {
  Kokkos::ScopeGuard kokkos(argc, argv);
  using Space = Kokkos::DefaultHostExecutionSpace;

  // 3 x 3 velocity nodes and 2 x 2 stress points at the cell centres, all
  // slightly perturbed; column-major (n, 2) storage as the Views expect.
  const int nv = 9, ns = 4;
  const double G[2][2] = {{0.5, -1.25}, {2.0, 0.75}};  // u = u0 + G x
  std::vector<double> vx(2 * nv), vu(2 * nv), sx(2 * ns), su(2 * ns), L(4 * ns, -1.0);
  std::vector<std::uint32_t> status(ns, 99u);
  auto place = [&](std::vector<double>& x, std::vector<double>& u, int n, int i, double px, double py) {
    x[i] = px + 0.05 * std::sin(3.0 * i + 1.0);
    x[n + i] = py + 0.05 * std::cos(5.0 * i);
    for (int a = 0; a < 2; ++a) u[a * n + i] = 0.1 * (a + 1) + G[a][0] * x[i] + G[a][1] * x[n + i];
  };
  for (int i = 0; i < nv; ++i) place(vx, vu, nv, i, i % 3, i / 3);
  for (int i = 0; i < ns; ++i) place(sx, su, ns, i, 0.5 + i % 2, 0.5 + i / 2);

  hullpoint::UnmanagedHostVectorView x_v(vx.data(), nv, 2), u_v(vu.data(), nv, 2), x_s(sx.data(), ns, 2),
      u_s(su.data(), ns, 2), grad(L.data(), ns, 4);
  Kokkos::View<std::uint32_t*, Kokkos::HostSpace, Kokkos::MemoryTraits<Kokkos::Unmanaged>> flags(status.data(), ns);

  // Each stress point's neighbours: the four corners of its cell.
  auto list = hullpoint::build_neighbor_list(
      Space(), ns, [](int) { return 4; },
      [](int i, hullpoint::NeighborSlot s) {
        const int base = i % 2 + 3 * (i / 2);
        s[0] = base;
        s[1] = base + 1;
        s[2] = base + 3;
        s[3] = base + 4;
      });
  hullpoint::mls_velocity_gradient<hullpoint::Planar2D>(Space(), x_s, u_s, x_v, u_v, list, hullpoint::MlsParams{},
                                                        grad, flags);
  Kokkos::fence();

  for (int i = 0; i < ns; ++i) {
    if (status[i] != 0u) {
      std::printf("stress point %d: status %u\n", i, status[i]);
      return 1;
    }
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        const double l = L[(a * 2 + b) * ns + i];
        if (!(std::abs(l - G[a][b]) <= 1e-12)) {
          std::printf("stress point %d: L(%d,%d) = %.17g, expected %g\n", i, a, b, l, G[a][b]);
          return 1;
        }
      }
  }
  std::printf("hullpoint consumer: velocity gradient exact on %d stress points\n", ns);
  return 0;
}
