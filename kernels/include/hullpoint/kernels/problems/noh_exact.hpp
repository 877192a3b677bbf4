#pragma once
// Exact solution of the Noh implosion (METHOD.md 8.2, E1-E3; ExactPack's
// noh1): cold ideal gas of density rho0 streaming at u0 toward the origin
// (planar k = 1, cylindrical k = 2, spherical k = 3). A shock leaves the
// origin at D = (gamma - 1) u0 / 2:
//   R < r_s(t) = D t:  rho = rho0 ((gamma+1)/(gamma-1))^k, u = 0, e = u0^2/2, p = (gamma-1) rho e
//   R > r_s(t):        rho = rho0 (1 + u0 t / R)^(k-1),    u = -u0, e = p = 0
// For gamma = 5/3 the plateau is 4, 16, 64 and its pressure 4/3, 16/3, 64/3.
// A point exactly on the shock counts as pre-shock. Host and device.

#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/kokkos_compat.hpp>

#include <type_traits>

namespace hullpoint::noh {

struct Exact {
  int k = 3;                 // 1 planar, 2 cylindrical, 3 spherical
  double gamma = 5.0 / 3.0;  // > 1
  double rho0 = 1.0;         // g/cm^3
  double u0 = 1.0;           // inflow speed toward the origin, cm/us

  KOKKOS_INLINE_FUNCTION double shock_speed() const { return 0.5 * (gamma - 1.0) * u0; }
  KOKKOS_INLINE_FUNCTION double shock_radius(double t) const { return shock_speed() * t; }
  // Strong-shock compression (gamma + 1) / (gamma - 1).
  KOKKOS_INLINE_FUNCTION double compression() const { return (gamma + 1.0) / (gamma - 1.0); }

  KOKKOS_INLINE_FUNCTION double post_shock_density() const { return rho0 * power(compression(), k); }
  KOKKOS_INLINE_FUNCTION double post_shock_energy() const { return 0.5 * u0 * u0; }
  KOKKOS_INLINE_FUNCTION double post_shock_pressure() const {
    return (gamma - 1.0) * post_shock_density() * post_shock_energy();
  }
  // Density just ahead of the shock, rho0 compression^(k-1), at every t > 0.
  KOKKOS_INLINE_FUNCTION double pre_shock_density() const { return rho0 * power(compression(), k - 1); }

  KOKKOS_INLINE_FUNCTION bool shocked(double R, double t) const { return R < shock_radius(t); }

  KOKKOS_INLINE_FUNCTION double density(double R, double t) const {
    if (shocked(R, t)) return post_shock_density();
    if (t == 0.0) return rho0;  // also covers R = 0 at t = 0
    return rho0 * power(1.0 + u0 * t / R, k - 1);
  }
  KOKKOS_INLINE_FUNCTION double energy(double R, double t) const { return shocked(R, t) ? post_shock_energy() : 0.0; }
  KOKKOS_INLINE_FUNCTION double pressure(double R, double t) const {
    return shocked(R, t) ? post_shock_pressure() : 0.0;
  }
  // Radial velocity (negative: toward the origin).
  KOKKOS_INLINE_FUNCTION double velocity(double R, double t) const { return shocked(R, t) ? 0.0 : -u0; }

 private:
  KOKKOS_INLINE_FUNCTION static double power(double x, int n) {
    double r = 1.0;
    for (int i = 0; i < n; ++i) r *= x;
    return r;
  }
};

// Symmetry factor k of the Noh problem a geometry runs: the rz quadrant and
// the 3D octant run the spherical problem, the planar x-y quadrant the
// cylindrical one.
template <class Geometry>
constexpr int symmetry_factor() {
  static_assert(is_geometry<Geometry>::value, "hullpoint: not a geometry tag");
  return std::is_same_v<Geometry, Planar2D> ? 2 : 3;
}

}  // namespace hullpoint::noh
