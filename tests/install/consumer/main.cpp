// A host code that keeps its particles in plain std::vector storage, wraps
// them in unmanaged Views (no copy) and runs hullpoint's three procedures on
// them as one step of its own would: candidates by a radius search, the
// Interior Hull neighbours of each stress point among the velocity points,
// the MLS velocity gradient over those neighbours, and the tensor viscosity.
// On a jittered staggered patch it checks what holds exactly: every stress
// point selects the four corners of its cell (METHOD T-N2), the gradient of
// a linear velocity field is reproduced, and the viscosity is zero in a
// uniform translation and positive definite in a uniform compression.
#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/core/views.hpp>
#include <hullpoint/kernels/candidate_search.hpp>
#include <hullpoint/kernels/interior_hull.hpp>
#include <hullpoint/kernels/mls_gradient.hpp>
#include <hullpoint/kernels/tensor_viscosity.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

namespace {

using Space = Kokkos::DefaultHostExecutionSpace;
using Vectors = hullpoint::UnmanagedHostVectorView;
using Scalars = hullpoint::UnmanagedHostScalarView;
using StatusView = Kokkos::View<std::uint32_t*, Kokkos::HostSpace, Kokkos::MemoryTraits<Kokkos::Unmanaged>>;

constexpr int side = 6;  // velocity nodes per side; the stress points sit at the cell centres
constexpr int n_velocity = side * side, n_stress = (side - 1) * (side - 1);

int fail(const char* what, int i) {
  std::printf("hullpoint consumer: %s (stress point %d)\n", what, i);
  return 1;
}

// Column-major (n, 2) positions on a unit lattice, each point moved by up to
// 0.05 per axis.
void place(std::vector<double>& x, int n, int i, double px, double py) {
  x[i] = px + 0.05 * std::sin(3.0 * i + 1.0);
  x[n + i] = py + 0.05 * std::cos(5.0 * i);
}

// u = u0 + G x on both point sets.
void set_velocity(const std::vector<double>& x, std::vector<double>& u, int n, const double (&u0)[2],
                  const double (&G)[2][2]) {
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < 2; ++a) u[a * n + i] = u0[a] + G[a][0] * x[i] + G[a][1] * x[n + i];
}

}  // namespace

int main(int argc, char* argv[]) {
  Kokkos::ScopeGuard kokkos(argc, argv);
  std::vector<double> vx(2 * n_velocity), vu(2 * n_velocity), sx(2 * n_stress), su(2 * n_stress), L(4 * n_stress, -1.0),
      Q(3 * n_stress, -1.0);
  std::vector<double> rho(n_stress, 1.0), c(n_stress, 0.5);
  std::vector<std::uint32_t> status(n_stress, 99u);
  for (int i = 0; i < n_velocity; ++i) place(vx, n_velocity, i, i % side, i / side);
  for (int i = 0; i < n_stress; ++i) place(sx, n_stress, i, 0.5 + i % (side - 1), 0.5 + i / (side - 1));
  const Vectors x_v(vx.data(), n_velocity, 2), u_v(vu.data(), n_velocity, 2), x_s(sx.data(), n_stress, 2),
      u_s(su.data(), n_stress, 2), grad(L.data(), n_stress, 4), q(Q.data(), n_stress, 3);
  const Scalars density(rho.data(), n_stress), sound_speed(c.data(), n_stress);
  const StatusView fit_status(status.data(), n_stress);

  // Neighbours: candidates within 1.6 spacings, then the Interior Hull.
  const auto candidates = hullpoint::radius_candidates(Space(), x_s, x_v, 1.6, false);
  hullpoint::NeighborList<Kokkos::HostSpace> neighbors;
  hullpoint::select_interior_hull(Space(), x_s, x_v, candidates, hullpoint::InteriorHullParams{}, neighbors);
  for (int i = 0; i < n_stress; ++i) {
    const int base = i % (side - 1) + side * (i / (side - 1));
    const int corners[4] = {base, base + 1, base + side, base + side + 1};
    if (neighbors.status(i) != hullpoint::neighbor_status::ok || neighbors.count(i) != 4 ||
        !std::equal(corners, corners + 4, &neighbors.indices(neighbors.offsets(i))))
      return fail("the Interior Hull did not select the four corners of the cell", i);
  }

  // The velocity gradient of a linear field.
  const double u0[2] = {0.3, -0.2}, G[2][2] = {{0.5, -1.25}, {2.0, 0.75}};
  set_velocity(vx, vu, n_velocity, u0, G);
  set_velocity(sx, su, n_stress, u0, G);
  hullpoint::mls_velocity_gradient<hullpoint::Planar2D>(Space(), x_s, u_s, x_v, u_v, neighbors, hullpoint::MlsParams{},
                                                        grad, fit_status);
  Kokkos::fence();
  for (int i = 0; i < n_stress; ++i) {
    if (status[i] != 0u) return fail("the gradient fit reported a status", i);
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b)
        if (!(std::abs(L[(a * 2 + b) * n_stress + i] - G[a][b]) <= 1e-12)) return fail("the gradient is not exact", i);
  }

  // The viscosity: none in a uniform translation (no velocity differences),
  // positive definite in a uniform compression (every pair approaches).
  const double none[2][2] = {{0.0, 0.0}, {0.0, 0.0}}, squeeze[2][2] = {{-0.1, 0.0}, {0.0, -0.1}};
  for (const auto* field : {&none, &squeeze}) {
    set_velocity(vx, vu, n_velocity, u0, *field);
    set_velocity(sx, su, n_stress, u0, *field);
    hullpoint::tensor_viscosity<hullpoint::Planar2D>(Space(), x_s, u_s, density, sound_speed, x_v, u_v, neighbors,
                                                     hullpoint::ViscosityParams{}, q);
    Kokkos::fence();
    for (int i = 0; i < n_stress; ++i) {
      const double xx = Q[i], yy = Q[n_stress + i], xy = Q[2 * n_stress + i];  // Voigt order xx, yy, xy
      if (field == &none && (xx != 0.0 || yy != 0.0 || xy != 0.0))
        return fail("the viscosity of a uniform translation is not zero", i);
      if (field == &squeeze && !(xx > 0.0 && yy > 0.0 && xx * yy - xy * xy > 0.0))
        return fail("the viscosity of a uniform compression is not positive definite", i);
    }
  }
  std::printf("hullpoint consumer: Interior Hull, MLS gradient and tensor viscosity checked on %d stress points\n",
              n_stress);
  return 0;
}
