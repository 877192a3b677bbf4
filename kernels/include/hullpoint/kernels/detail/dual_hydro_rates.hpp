#pragma once
// Per-point pieces of one rate evaluation of the dual scheme (METHOD.md
// 6.1, 6.6, 7): boundary conditions on u_s and on the acting stress,
// the equation of state, and the stress-point rates (G2, G4, G6).

#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/particle_flags.hpp>
#include <hullpoint/kernels/materials/deviatoric_stress.hpp>
#include <hullpoint/kernels/materials/hypoelastic.hpp>
#include <hullpoint/kernels/materials/j2_plasticity.hpp>
#include <hullpoint/kernels/materials/velocity_gradient.hpp>

namespace hullpoint::detail {

// Heun's predictor-corrector (G13): the predictor adds dt R0, the corrector
// dt/2 (R0 + R1); the predictor never reads R1 (it may hold a stale stage).
KOKKOS_INLINE_FUNCTION double heun_increment(double dt, bool corrector, double r0, double r1) {
  return corrector ? 0.5 * dt * (r0 + r1) : dt * r0;
}

// u_a = 0 on the symmetry plane x_a = 0 (the axis r = 0 in rz).
template <int Dim, class Flags, class U>
KOKKOS_INLINE_FUNCTION void symmetry_velocity(const Flags& flags, const U& u, int s) {
  for (int a = 0; a < Dim; ++a)
    if (flags(s) & flags::symmetry(a)) u(s, a) = 0.0;
}

// Outward normal of a free-surface point (N10): away from its neighbors.
// A point also on the symmetry plane x_a = 0 has its free surface normal to
// that plane (METHOD 2.5: "use the boundary geometry when it is known"), so
// n_a = 0: the neighbours, all on one side of the plane, would otherwise
// tilt n toward -e_a, and P Sigma P would halve the normal stress on the
// plane and create the shear the symmetry condition removes.
template <int Dim, class SX, class VX, class Offsets, class Indices>
KOKKOS_INLINE_FUNCTION Vec<Dim> outward_normal(const SX& sx, const VX& vx, const Offsets& off, const Indices& idx,
                                               int s, std::uint32_t symmetry_flags = 0u) {
  Vec<Dim> n = Vec<Dim>::zero();
  for (int k = off(s); k < off(s + 1); ++k) {
    const int v = idx(k);
    Vec<Dim> d;
    for (int a = 0; a < Dim; ++a) d[a] = vx(v, a) - sx(s, a);
    const double r = norm(d);
    if (r > 0.0) n -= (1.0 / r) * d;
  }
  for (int a = 0; a < Dim; ++a)
    if (symmetry_flags & flags::symmetry(a)) n[a] = 0.0;
  const double len = norm(n);
  if (len > 0.0) n *= 1.0 / len;
  return n;
}

// Acting stress Sigma = sigma - Q = -p I + S - Q with the boundary
// conditions of METHOD 7: no shear across a symmetry plane (on the rz axis
// also sigma_rr = sigma_tt), and zero traction on a free surface by the
// projection Sigma <- P Sigma P, P = I - n n.
template <class Geometry>
struct ActingStress {
  static constexpr int D = Geometry::dim;
  static constexpr int nc = Geometry::stress_components;

  template <class PView, class SView, class QView, class Flags, class SX, class VX, class Offsets, class Indices,
            class Out>
  KOKKOS_INLINE_FUNCTION static void compute(int s, const PView& p, const SView& S_dev, const QView& Qv, const Flags& flags,
                                             const SX& sx, const VX& vx, const Offsets& off, const Indices& idx,
                                             const Out& out) {
    double c[nc];
    for (int k = 0; k < nc; ++k) c[k] = S_dev(s, k) - Qv(s, k);
    for (int a = 0; a < D; ++a) c[a] -= p(s);
    if constexpr (Geometry::axisymmetric) c[3] -= p(s);
    const std::uint32_t f = flags(s);
    // Symmetry planes: zero the shear components across x_a = 0.
    for (int a = 0; a < D; ++a) {
      if (!(f & flags::symmetry(a))) continue;
      for (int b = 0; b < D; ++b)
        if (b != a) c[sym_index<D>(a, b)] = 0.0;
      if constexpr (Geometry::axisymmetric) {
        if (a == 0) c[0] = c[3] = 0.5 * (c[0] + c[3]);  // on the axis sigma_rr = sigma_tt
      }
    }
    if (f & flags::free_surface) {
      const Vec<D> n = outward_normal<D>(sx, vx, off, idx, s, f);
      Mat<D> m;
      for (int a = 0; a < D; ++a)
        for (int b = 0; b < D; ++b) m(a, b) = c[sym_index<D>(a, b)];
      Mat<D> proj = Mat<D>::identity();
      add_outer(proj, -1.0, n, n);
      const Mat<D> pm = proj * m * proj;
      for (int a = 0; a < D; ++a)
        for (int b = a; b < D; ++b) c[sym_index<D>(a, b)] = pm(a, b);
    }
    for (int k = 0; k < nc; ++k) out(s, k) = c[k];
  }
};

// Sigma : D, the hoop term included in rz (packed Sigma, L as MLS writes it).
template <class Geometry>
KOKKOS_INLINE_FUNCTION double stress_power(const double* sigma, const VelocityGradient<Geometry>& L) {
  constexpr int D = Geometry::dim;
  double w = 0.0;
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) w += sigma[sym_index<D>(a, b)] * 0.5 * (L(a, b) + L(b, a));
  if constexpr (Geometry::axisymmetric) w += sigma[3] * L.hoop();
  return w;
}

}  // namespace hullpoint::detail
