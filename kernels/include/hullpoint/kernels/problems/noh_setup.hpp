#pragma once
// Initial state of the Noh implosion on the dual lattice (METHOD.md 8.2, 1, 7):
// stress points at the nodes (i, k[, l]) * spacing of [0, extent]^dim, on the
// symmetry planes and the outer faces included; velocity points at the cell
// centres. The paper's case (rz, spacing 2 cm, extent 100 cm) has 51 x 51
// stress and 50 x 50 velocity points.
//
//   Axisymmetric2D  (r, z) quadrant  -> spherical Noh   (k = 3)
//   Planar2D        x-y quadrant     -> cylindrical Noh (k = 2)
//   Cartesian3D     octant           -> spherical Noh   (k = 3)
//
// Every point moves at inflow_speed toward the origin (the origin itself is
// at rest); the gas is cold (e = p = c = 0) at density rho0. Stress points
// on the plane x_a = 0 carry flags::symmetry(a) | flags::boundary, those on
// an outer face x_a = extent flags::free_surface | flags::boundary.
//
// Volumes are the lattice cells' (rz: 2 pi r dA integrated over the cell,
// so the axis points keep a mass): a velocity point owns its cell, a stress
// point the dual cell around its node clipped to the domain (half cells on
// faces, quarter cells at corners). Both sets fill the domain exactly;
// masses are rho0 * volume.

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/format_number.hpp>
#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/particle_flags.hpp>
#include <hullpoint/core/particles.hpp>
#include <hullpoint/core/views.hpp>
#include <hullpoint/kernels/materials/ideal_gas.hpp>
#include <hullpoint/kernels/problems/lattice_points.hpp>

#include <cmath>
#include <string>

namespace hullpoint::noh {

struct Setup {
  double spacing = 2.0;        // lattice spacing, cm
  double extent = 100.0;       // side of the quadrant / octant, cm
  double rho0 = 1.0;           // g/cm^3
  double inflow_speed = 1.0;   // cm/us
  double gamma = 5.0 / 3.0;    // of the ideal gas
};

template <class Geometry, class Mem>
using State = DualPoints<Geometry, Mem>;

// Cells per axis, extent / spacing; throws unless it is a whole number >= 2.
inline int lattice_cells(const Setup& s) {
  if (!(s.spacing > 0) || !(s.extent > 0) || !std::isfinite(s.spacing) || !std::isfinite(s.extent))
    throw Error("Noh setup: spacing " + format_number(s.spacing) + " and extent " + format_number(s.extent) +
                " must be positive");
  const double ratio = s.extent / s.spacing;
  const double cells = std::round(ratio);
  if (std::abs(ratio - cells) > 1e-9 * ratio || cells < 2)
    throw Error("Noh setup: extent " + format_number(s.extent) + " / spacing " + format_number(s.spacing) +
                " must be a whole number of cells >= 2");
  if (cells > 1e6)
    throw Error("Noh setup: extent / spacing gives " + format_number(cells) + " cells per axis; at most 1e6 are allowed");
  return static_cast<int>(cells);
}

namespace detail {

// Volume of the box [lo, hi] (per axis) in the geometry's measure.
template <class Geometry>
double cell_volume(const double* lo, const double* hi) {
  constexpr double pi = 3.14159265358979323846;
  if constexpr (Geometry::axisymmetric) {
    return pi * (hi[0] * hi[0] - lo[0] * lo[0]) * (hi[1] - lo[1]);  // 2 pi int r dr dz
  } else {
    double v = 1.0;
    for (int a = 0; a < Geometry::dim; ++a) v *= hi[a] - lo[a];
    return v;
  }
}

}  // namespace detail

template <class Geometry>
int stress_point_count(const Setup& s) {
  const double n = lattice_cells(s) + 1.0;
  return checked_lattice_points(Geometry::dim == 3 ? n * n * n : n * n, "Noh setup: the stress points");
}

template <class Geometry>
int velocity_point_count(const Setup& s) {
  const double n = lattice_cells(s);
  return checked_lattice_points(Geometry::dim == 3 ? n * n * n : n * n, "Noh setup: the velocity points");
}

// Builds the initial state in ExecSpace's memory space. Point order: the
// first axis varies fastest, so stress point (i, k) is i + k (N + 1).
template <class Geometry, class ExecSpace>
State<Geometry, typename ExecSpace::memory_space> initial_state(const ExecSpace& space, const Setup& setup) {
  static_assert(is_geometry<Geometry>::value, "hullpoint: not a geometry tag");
  ScopedRegion region("hullpoint::noh::initial_state");
  constexpr int D = Geometry::dim;
  using Mem = typename ExecSpace::memory_space;
  if (!(setup.rho0 > 0) || !(setup.inflow_speed >= 0) || !(setup.gamma > 1))
    throw Error("Noh setup: rho0 > 0, inflow_speed >= 0 and gamma > 1 are required");
  const int N = lattice_cells(setup);
  const double h = setup.spacing;
  const double L = setup.extent;
  const IdealGas gas{setup.gamma};

  State<Geometry, Mem> state{make_stress_points<Geometry, Mem>(stress_point_count<Geometry>(setup), "hullpoint::noh::stress"),
                             VelocityPoints<D, Mem>(velocity_point_count<Geometry>(setup), "hullpoint::noh::velocity")};
  auto& sp = state.stress;
  auto& vp = state.velocity;

  auto sx = Kokkos::create_mirror_view(sp.x);
  auto su = Kokkos::create_mirror_view(sp.u);
  auto srho = Kokkos::create_mirror_view(sp.rho);
  auto se = Kokkos::create_mirror_view(sp.e);
  auto sprs = Kokkos::create_mirror_view(sp.p);
  auto sc = Kokkos::create_mirror_view(sp.c);
  auto sS = Kokkos::create_mirror_view(sp.S);
  auto seps = Kokkos::create_mirror_view(sp.eps_p);
  auto sT = Kokkos::create_mirror_view(sp.T);
  auto svol = Kokkos::create_mirror_view(sp.volume);
  auto smass = Kokkos::create_mirror_view(sp.mass);
  auto sflags = Kokkos::create_mirror_view(sp.flags);
  auto vx = Kokkos::create_mirror_view(vp.x);
  auto vu = Kokkos::create_mirror_view(vp.u);
  auto vmass = Kokkos::create_mirror_view(vp.mass);
  auto vflags = Kokkos::create_mirror_view(vp.flags);

  // Radial inflow -u0 x/|x|; the origin stays at rest.
  const auto inflow = [&](const double* x, double* u) {
    double r2 = 0.0;
    for (int a = 0; a < D; ++a) r2 += x[a] * x[a];
    const double r = std::sqrt(r2);
    for (int a = 0; a < D; ++a) u[a] = r > 0.0 ? -setup.inflow_speed * x[a] / r : 0.0;
  };

  const int ns_axis = N + 1;
  const int n_stress = sp.size();
  for (int p = 0; p < n_stress; ++p) {
    int idx[3] = {p % ns_axis, (p / ns_axis) % ns_axis, D == 3 ? p / (ns_axis * ns_axis) : 0};
    double x[3], u[3], lo[3], hi[3];
    std::uint32_t f = flags::none;
    for (int a = 0; a < D; ++a) {
      x[a] = idx[a] == N ? L : idx[a] * h;  // the outer face exactly at extent
      lo[a] = idx[a] == 0 ? 0.0 : x[a] - 0.5 * h;
      hi[a] = idx[a] == N ? L : x[a] + 0.5 * h;
      if (idx[a] == 0) f |= flags::boundary | flags::symmetry(a);
      if (idx[a] == N) f |= flags::boundary | flags::free_surface;
    }
    inflow(x, u);
    for (int a = 0; a < D; ++a) {
      sx(p, a) = x[a];
      su(p, a) = u[a];
    }
    srho(p) = setup.rho0;
    se(p) = 0.0;
    sprs(p) = gas.pressure(setup.rho0, 0.0);
    sc(p) = gas.sound_speed(setup.rho0, 0.0);
    for (int c = 0; c < static_cast<int>(sS.extent(1)); ++c) sS(p, c) = 0.0;
    seps(p) = 0.0;
    sT(p) = 0.0;
    svol(p) = detail::cell_volume<Geometry>(lo, hi);
    smass(p) = setup.rho0 * svol(p);
    sflags(p) = f;
  }

  const int n_velocity = vp.size();
  for (int p = 0; p < n_velocity; ++p) {
    int idx[3] = {p % N, (p / N) % N, D == 3 ? p / (N * N) : 0};
    double x[3], u[3], lo[3], hi[3];
    for (int a = 0; a < D; ++a) {
      lo[a] = idx[a] * h;
      hi[a] = idx[a] == N - 1 ? L : (idx[a] + 1) * h;
      x[a] = 0.5 * (lo[a] + hi[a]);
    }
    inflow(x, u);
    for (int a = 0; a < D; ++a) {
      vx(p, a) = x[a];
      vu(p, a) = u[a];
    }
    vmass(p) = setup.rho0 * detail::cell_volume<Geometry>(lo, hi);
    vflags(p) = flags::none;
  }

  Kokkos::deep_copy(space, sp.x, sx);
  Kokkos::deep_copy(space, sp.u, su);
  Kokkos::deep_copy(space, sp.rho, srho);
  Kokkos::deep_copy(space, sp.e, se);
  Kokkos::deep_copy(space, sp.p, sprs);
  Kokkos::deep_copy(space, sp.c, sc);
  Kokkos::deep_copy(space, sp.S, sS);
  Kokkos::deep_copy(space, sp.eps_p, seps);
  Kokkos::deep_copy(space, sp.T, sT);
  Kokkos::deep_copy(space, sp.volume, svol);
  Kokkos::deep_copy(space, sp.mass, smass);
  Kokkos::deep_copy(space, sp.flags, sflags);
  Kokkos::deep_copy(space, vp.x, vx);
  Kokkos::deep_copy(space, vp.u, vu);
  Kokkos::deep_copy(space, vp.mass, vmass);
  Kokkos::deep_copy(space, vp.flags, vflags);
  space.fence();  // the host mirrors die here
  return state;
}

}  // namespace hullpoint::noh
