#pragma once
// Figures of merit of a Taylor anvil run (METHOD.md 8.3), host functions
// over a copy of the point sets:
//   length:     axial extent of the rod, max z - min z over the stress points
//               (they form the top and the wall layer);
//   footprint:  largest radius (rz: r; 3D: sqrt(x^2 + y^2)) of the stress
//               points on the wall (flagged symmetry on the z axis);
//   the largest equivalent plastic strain. Energies, momentum and masses of
//   the point sets: dual_totals.hpp.

#include <hullpoint/core/particle_flags.hpp>
#include <hullpoint/core/particles.hpp>

#include <Kokkos_Core.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace hullpoint::taylor {

// Host copy of what the metrics and the outline need; z is the last axis.
struct Outline {
  int dim = 0;
  std::vector<double> stress_x;    // (n_s, dim) row-major
  std::vector<double> velocity_x;  // (n_v, dim) row-major
  std::vector<double> eps_p;       // per stress point
  std::vector<double> rho;         // per stress point
  std::vector<double> pressure;    // per stress point
  std::vector<double> temperature; // per stress point
  std::vector<std::uint32_t> flags;  // per stress point
  std::size_t n_stress() const { return eps_p.size(); }
  std::size_t n_velocity() const { return dim > 0 ? velocity_x.size() / dim : 0; }

  double z(std::size_t i) const { return stress_x[i * dim + dim - 1]; }
  // Distance from the rod axis (rz: r).
  double radius(std::size_t i) const { return section_radius(&stress_x[i * dim]); }
  double velocity_z(std::size_t i) const { return velocity_x[i * dim + dim - 1]; }
  double velocity_radius(std::size_t i) const { return section_radius(&velocity_x[i * dim]); }
  bool on_wall(std::size_t i) const { return (flags[i] & flags::symmetry(dim - 1)) != 0; }

 private:
  double section_radius(const double* x) const {
    return dim == 2 ? x[0] : std::sqrt(x[0] * x[0] + x[1] * x[1]);
  }
};

template <int Dim, class Mem>
Outline make_outline(const StressPoints<Dim, Mem>& sp, const VelocityPoints<Dim, Mem>& vp) {
  auto sx = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sp.x);
  auto vx = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), vp.x);
  auto eps = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sp.eps_p);
  auto rho = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sp.rho);
  auto p = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sp.p);
  auto T = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sp.T);
  auto f = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sp.flags);
  Outline out;
  out.dim = Dim;
  for (std::size_t i = 0; i < sx.extent(0); ++i) {
    for (int a = 0; a < Dim; ++a) out.stress_x.push_back(sx(i, a));
    out.eps_p.push_back(eps(i));
    out.rho.push_back(rho(i));
    out.pressure.push_back(p(i));
    out.temperature.push_back(T(i));
    out.flags.push_back(f(i));
  }
  for (std::size_t i = 0; i < vx.extent(0); ++i)
    for (int a = 0; a < Dim; ++a) out.velocity_x.push_back(vx(i, a));
  return out;
}

// Axial extent of the stress points; NaN without points.
inline double rod_length(const Outline& o) {
  if (o.n_stress() == 0) return std::numeric_limits<double>::quiet_NaN();
  double lo = o.z(0), hi = o.z(0);
  for (std::size_t i = 1; i < o.n_stress(); ++i) {
    lo = std::min(lo, o.z(i));
    hi = std::max(hi, o.z(i));
  }
  return hi - lo;
}

// Largest radius of a stress point on the wall; NaN when none is.
inline double footprint_radius(const Outline& o) {
  double r = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < o.n_stress(); ++i)
    if (o.on_wall(i)) r = std::isnan(r) ? o.radius(i) : std::max(r, o.radius(i));
  return r;
}

inline double max_plastic_strain(const Outline& o) {
  double m = 0.0;
  for (double e : o.eps_p) m = std::max(m, e);
  return m;
}

}  // namespace hullpoint::taylor
