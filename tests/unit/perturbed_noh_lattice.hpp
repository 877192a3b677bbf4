#pragma once
// Rate-evaluation test states for the dual stepper: the Noh lattice
// (spacing 1) jittered, with noisy velocities and a pressure gradient, and
// the stepper parameters the tests share.

#include <hullpoint/kernels/dual_hydro.hpp>
#include <hullpoint/kernels/problems/noh_setup.hpp>

#include <random>

namespace hullpoint::test {

constexpr double gamma_gas = 5.0 / 3.0;

// The Noh lattice (spacing 1) with the points off the planes jittered by up
// to `jitter`, velocities inflow + noise, and e = 0.5 + 0.3 x_0 + noise (a
// hot gas with a pressure gradient). With keep_planes false the symmetry
// flags become free-surface flags: a free block.
template <class Geometry, class Space>
DualHydroState<Geometry, typename Space::memory_space> perturbed_lattice(int cells, double jitter, double noise,
                                                                        bool keep_planes, unsigned seed) {
  constexpr int D = Geometry::dim;
  noh::Setup setup;
  setup.spacing = 1.0;
  setup.extent = cells;
  setup.gamma = gamma_gas;
  auto points = noh::initial_state<Geometry>(Space(), setup);
  DualHydroState<Geometry, typename Space::memory_space> y;
  y.stress = points.stress;
  y.velocity = points.velocity;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  auto sx = Kokkos::create_mirror_view(y.stress.x);
  auto se = Kokkos::create_mirror_view(y.stress.e);
  auto fl = Kokkos::create_mirror_view(y.stress.flags);
  Kokkos::deep_copy(sx, y.stress.x);
  Kokkos::deep_copy(fl, y.stress.flags);
  for (std::size_t s = 0; s < sx.extent(0); ++s) {
    bool on_plane = false;
    for (int a = 0; a < D; ++a) on_plane = on_plane || sx(s, a) == 0.0;
    if (!on_plane)
      for (int a = 0; a < D; ++a) sx(s, a) += jitter * uni(rng);
    se(s) = 0.5 + 0.3 * sx(s, 0) / cells + noise * uni(rng);
    if (!keep_planes && on_plane) {
      for (int a = 0; a < D; ++a) fl(s) &= ~flags::symmetry(a);
      fl(s) |= flags::free_surface | flags::boundary;
    }
  }
  auto vx = Kokkos::create_mirror_view(y.velocity.x);
  auto vu = Kokkos::create_mirror_view(y.velocity.u);
  Kokkos::deep_copy(vx, y.velocity.x);
  Kokkos::deep_copy(vu, y.velocity.u);
  for (std::size_t v = 0; v < vx.extent(0); ++v)
    for (int a = 0; a < D; ++a) {
      vx(v, a) += jitter * uni(rng);
      vu(v, a) += noise * uni(rng);
    }
  Kokkos::deep_copy(y.stress.x, sx);
  Kokkos::deep_copy(y.stress.e, se);
  Kokkos::deep_copy(y.stress.flags, fl);
  Kokkos::deep_copy(y.velocity.x, vx);
  Kokkos::deep_copy(y.velocity.u, vu);
  return y;
}

template <class Geometry>
DualHydroParams test_params(StressForce force, bool planes) {
  DualHydroParams p;
  p.stress_force = force;
  p.viscosity.hoop_q1 = p.viscosity.hoop_q2 = Geometry::axisymmetric;
  if (planes)
    for (int a = 0; a < Geometry::dim; ++a) p.symmetry_planes |= flags::symmetry(a);
  return p;
}

}  // namespace hullpoint::test
