#pragma once
// Initial state of the Taylor anvil (METHOD.md 8.3, 1, 7): a solid rod of
// radius R and length L standing on the rigid frictionless wall z = 0 (a
// symmetry plane), moving toward it at the impact speed. Stress points sit
// at the lattice nodes, on every boundary layer (axis or symmetry planes,
// the wall, the outer surface, the top); velocity points at the cell
// centres.
//
//   Axisymmetric2D  (r, z) half-section, nodes (i hr, k hz): the paper's case
//                   (R 0.38, L 2.54, spacing 0.076 cm: 6 x 34 stress and
//                   5 x 33 velocity points)
//   Cartesian3D     quarter rod x, y >= 0: the cross-section lattice is the
//                   unit square mapped onto the quarter disc by
//                   x = R a sqrt(1 - b^2/2), y = R b sqrt(1 - a^2/2), which
//                   puts the edges a = 0 and b = 0 on the planes x = 0 and
//                   y = 0 and the edges a = 1 and b = 1 on the outer surface
//
// Cells per axis are round(extent / spacing) (at least 2), so each axis
// fits its extent exactly with a spacing close to the deck's.
//
// Flags: symmetry(a) | boundary on the planes x_a = 0 (the axis r = 0 in
// rz; z = 0 is the wall); free_surface | boundary on the outer surface and
// the top. Volumes are the lattice cells' (rz: 2 pi r dA; 3D: the mapped
// quadrilateral's area times dz): a velocity point owns its cell, a stress
// point a quarter (rz) or an eighth (3D) of each cell at its node. Masses
// are rho0 * volume. The material starts unstressed at rest density, e = 0,
// temperature T_room, and every point moves at -impact_speed along z.

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/format_number.hpp>
#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/particle_flags.hpp>
#include <hullpoint/core/particles.hpp>
#include <hullpoint/core/particles_copy.hpp>
#include <hullpoint/kernels/problems/lattice_points.hpp>

#include <array>
#include <cmath>
#include <string>
#include <type_traits>

namespace hullpoint::taylor {

struct Setup {
  double radius = 0.38;         // cm
  double length = 2.54;         // cm
  double spacing = 0.076;       // cm, nominal lattice spacing
  double rho0 = 8.93;           // g/cm^3
  double impact_speed = 0.019;  // cm/us (190 m/s), toward the wall
  double T_room = 294.0;        // K, initial temperature
};

template <class Geometry, class Mem>
using State = DualPoints<Geometry, Mem>;

// Cells along an extent: round(extent / spacing), at least 2.
inline int axis_cells(double extent, double spacing, const char* what) {
  if (!(spacing > 0) || !(extent > 0) || !std::isfinite(spacing) || !std::isfinite(extent))
    throw Error(std::string("Taylor setup: ") + what + " " + format_number(extent) + " and spacing " +
                format_number(spacing) + " must be positive");
  const double cells = std::round(extent / spacing);
  if (cells < 2 || cells > 1e5)
    throw Error(std::string("Taylor setup: ") + what + " " + format_number(extent) + " / spacing " +
                format_number(spacing) + " gives " + format_number(cells) + " cells; 2 to 1e5 are allowed");
  return static_cast<int>(cells);
}

// Lattice cells across the rod (radius) and along it (length).
struct Lattice {
  int n_r = 0;  // cells across the radius (rz) or per side of the mapped square (3D)
  int n_z = 0;  // cells along the axis
  double h_r = 0.0, h_z = 0.0;  // spacings (rz: exact; 3D: h_r is R / n_r at the axes)
};

inline Lattice lattice(const Setup& s) {
  Lattice l;
  l.n_r = axis_cells(s.radius, s.spacing, "radius");
  l.n_z = axis_cells(s.length, s.spacing, "length");
  l.h_r = s.radius / l.n_r;
  l.h_z = s.length / l.n_z;
  return l;
}

template <class Geometry>
void require_taylor_geometry() {
  static_assert(std::is_same_v<Geometry, Axisymmetric2D> || std::is_same_v<Geometry, Cartesian3D>,
                "hullpoint: the Taylor rod runs in Axisymmetric2D or Cartesian3D");
}

template <class Geometry>
int stress_point_count(const Setup& s) {
  require_taylor_geometry<Geometry>();
  const auto l = lattice(s);
  const double section = Geometry::dim == 3 ? (l.n_r + 1.0) * (l.n_r + 1.0) : l.n_r + 1.0;
  return checked_lattice_points(section * (l.n_z + 1.0), "Taylor setup: the stress points");
}

template <class Geometry>
int velocity_point_count(const Setup& s) {
  require_taylor_geometry<Geometry>();
  const auto l = lattice(s);
  const double section = Geometry::dim == 3 ? 1.0 * l.n_r * l.n_r : l.n_r;
  return checked_lattice_points(section * l.n_z, "Taylor setup: the velocity points");
}

namespace detail {

// The square-to-quarter-disc map of the 3D cross-section, (a, b) in [0, 1]^2.
inline std::array<double, 2> disc_map(double a, double b, double R) {
  return {R * a * std::sqrt(1.0 - 0.5 * b * b), R * b * std::sqrt(1.0 - 0.5 * a * a)};
}

// Area of the mapped cell [a0, a1] x [b0, b1] (shoelace over its corners).
inline double disc_cell_area(double a0, double a1, double b0, double b1, double R) {
  const std::array<std::array<double, 2>, 4> c = {disc_map(a0, b0, R), disc_map(a1, b0, R), disc_map(a1, b1, R),
                                                  disc_map(a0, b1, R)};
  double twice = 0.0;
  for (int k = 0; k < 4; ++k) twice += c[k][0] * c[(k + 1) % 4][1] - c[(k + 1) % 4][0] * c[k][1];
  return 0.5 * std::abs(twice);
}

// Volume of the section cell (i, j) (rz: the ring between r_i and r_i+1,
// j unused) per unit length along z.
template <class Geometry>
double section_cell_measure(const Setup& s, const Lattice& l, int i, int j) {
  if constexpr (Geometry::dim == 2) {
    (void)s;
    (void)j;
    constexpr double pi = 3.14159265358979323846;
    const double r0 = i * l.h_r, r1 = (i + 1 == l.n_r) ? s.radius : (i + 1) * l.h_r;
    return pi * (r1 * r1 - r0 * r0);
  } else {
    const double n = l.n_r;
    return disc_cell_area(i / n, (i + 1) / n, j / n, (j + 1) / n, s.radius);
  }
}

}  // namespace detail

// Builds the initial state in ExecSpace's memory space. Point order: the
// section index varies fastest (rz: i; 3D: i, then j), then z, so stress
// point (i, k) in rz is i + k (n_r + 1).
template <class Geometry, class Eos, class ExecSpace>
State<Geometry, typename ExecSpace::memory_space> initial_state(const ExecSpace& space, const Setup& setup,
                                                                  const Eos& eos) {
  require_taylor_geometry<Geometry>();
  ScopedRegion region("hullpoint::taylor::initial_state");
  constexpr int D = Geometry::dim;
  using Host = Kokkos::HostSpace;
  if (!(setup.rho0 > 0) || !(setup.impact_speed >= 0) || !std::isfinite(setup.impact_speed) ||
      !(setup.T_room >= 0))
    throw Error("Taylor setup: rho0 > 0, a finite impact_speed >= 0 and T_room >= 0 are required");
  const Lattice l = lattice(setup);
  // The counts first: they throw where the products below would overflow.
  auto sp = make_stress_points<Geometry, Host>(stress_point_count<Geometry>(setup), "hullpoint::taylor::stress_host");
  VelocityPoints<D, Host> vp(velocity_point_count<Geometry>(setup), "hullpoint::taylor::velocity_host");
  const int nr = l.n_r, nz = l.n_z;
  const int ns_section = D == 3 ? (nr + 1) * (nr + 1) : nr + 1;
  const int nv_section = D == 3 ? nr * nr : nr;

  // z of node k (the top exactly at the length), the section position of node
  // (i, j), and the z-share of a node: half a cell at the wall and the top.
  const auto node_z = [&](int k) { return k == nz ? setup.length : k * l.h_z; };
  const auto node_section = [&](int i, int j, double* x) {
    if constexpr (D == 2) {
      (void)j;
      x[0] = i == nr ? setup.radius : i * l.h_r;
    } else {
      const auto m = detail::disc_map(static_cast<double>(i) / nr, static_cast<double>(j) / nr, setup.radius);
      x[0] = m[0];
      x[1] = m[1];
    }
  };
  // Section measure of a node: its share of each adjacent section cell.
  const auto node_section_measure = [&](int i, int j) {
    double sum = 0.0;
    if constexpr (D == 2) {
      (void)j;
      // The ring from max(r_i - h/2, 0) to min(r_i + h/2, R).
      constexpr double pi = 3.14159265358979323846;
      const double r = i == nr ? setup.radius : i * l.h_r;
      const double lo = i == 0 ? 0.0 : r - 0.5 * l.h_r, hi = i == nr ? setup.radius : r + 0.5 * l.h_r;
      sum = pi * (hi * hi - lo * lo);
    } else {
      // A quarter of the mapped area of each adjacent cell.
      for (int ci = i - 1; ci <= i; ++ci)
        for (int cj = j - 1; cj <= j; ++cj)
          if (ci >= 0 && ci < nr && cj >= 0 && cj < nr) sum += 0.25 * detail::section_cell_measure<Geometry>(setup, l, ci, cj);
    }
    return sum;
  };

  const double p0 = eos.pressure(setup.rho0, 0.0);
  const double c0 = eos.sound_speed(setup.rho0, 0.0);
  for (int p = 0; p < sp.size(); ++p) {
    const int s = p % ns_section, k = p / ns_section;
    const int i = D == 3 ? s % (nr + 1) : s, j = D == 3 ? s / (nr + 1) : 0;
    double x[3] = {0.0, 0.0, 0.0};
    node_section(i, j, x);
    x[D - 1] = node_z(k);
    std::uint32_t f = flags::none;
    if (i == 0) f |= flags::boundary | flags::symmetry(0);
    if (D == 3 && j == 0) f |= flags::boundary | flags::symmetry(1);
    if (k == 0) f |= flags::boundary | flags::symmetry(D - 1);  // the wall
    if (i == nr || (D == 3 && j == nr) || k == nz) f |= flags::boundary | flags::free_surface;
    const double dz = (k == 0 || k == nz) ? 0.5 * l.h_z : l.h_z;
    for (int a = 0; a < D; ++a) {
      sp.x(p, a) = x[a];
      sp.u(p, a) = a == D - 1 ? -setup.impact_speed : 0.0;
    }
    sp.rho(p) = setup.rho0;
    sp.e(p) = 0.0;
    sp.p(p) = p0;
    sp.c(p) = c0;
    for (int c = 0; c < Geometry::stress_components; ++c) sp.S(p, c) = 0.0;
    sp.eps_p(p) = 0.0;
    sp.T(p) = setup.T_room;
    sp.volume(p) = node_section_measure(i, j) * dz;
    sp.mass(p) = setup.rho0 * sp.volume(p);
    sp.flags(p) = f;
  }
  for (int p = 0; p < vp.size(); ++p) {
    const int s = p % nv_section, k = p / nv_section;
    const int i = D == 3 ? s % nr : s, j = D == 3 ? s / nr : 0;
    double x[3] = {0.0, 0.0, 0.0};
    if constexpr (D == 2) {
      x[0] = (i + 0.5) * l.h_r;
    } else {
      const auto m = detail::disc_map((i + 0.5) / nr, (j + 0.5) / nr, setup.radius);
      x[0] = m[0];
      x[1] = m[1];
    }
    x[D - 1] = (k + 0.5) * l.h_z;
    for (int a = 0; a < D; ++a) {
      vp.x(p, a) = x[a];
      vp.u(p, a) = a == D - 1 ? -setup.impact_speed : 0.0;
    }
    vp.mass(p) = setup.rho0 * detail::section_cell_measure<Geometry>(setup, l, i, j) * l.h_z;
    vp.flags(p) = flags::none;
  }
  using Mem = typename ExecSpace::memory_space;
  State<Geometry, Mem> state{copy_points<Mem>(space, sp, "hullpoint::taylor::stress"),
                             copy_points<Mem>(space, vp, "hullpoint::taylor::velocity")};
  space.fence();  // the host sets die here
  return state;
}

}  // namespace hullpoint::taylor
