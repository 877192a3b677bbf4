#pragma once
// Hypo-elastic deviatoric stress rate with the Jaumann (co-rotational)
// derivative (METHOD.md 6.2, G6), at one stress point:
//   dS/dt = 2G (D - tr(D)/3 I) + W S - S W,   W = (L - L^T) / 2
// 2D (planar and rz) has the single spin W_xy = W_rz:
//   rate_xx = 2G D'_xx + 2 W_xy S_xy,  rate_yy = 2G D'_yy - 2 W_xy S_xy,
//   rate_xy = 2G D'_xy + W_xy (S_yy - S_xx)
// rz adds the hoop rate 2G (D_tt - theta/3), evaluated as
// -(rate_rr + rate_zz) (equal in exact arithmetic), so S_tt = -(S_rr + S_zz)
// holds to round-off. Planar 2D is plane strain: the implied S_zz rate
// 2G D'_zz = -(rate_xx + rate_yy) needs no storage.

#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/kernels/materials/deviatoric_stress.hpp>
#include <hullpoint/kernels/materials/j2_plasticity.hpp>
#include <hullpoint/kernels/materials/velocity_gradient.hpp>

namespace hullpoint {

template <class Geometry>
KOKKOS_INLINE_FUNCTION typename Geometry::Stress deviatoric_rate(const VelocityGradient<Geometry>& L,
                                                                 const typename Geometry::Stress& S, double G) {
  typename Geometry::Stress r = deviatoric_strain_rate(L);
  for (int k = 0; k < Geometry::stress_components; ++k) r.c[k] *= 2.0 * G;
  if constexpr (Geometry::dim == 2) {
    const double w = L.spin(0, 1);
    r.c[0] += 2.0 * w * S.c[2];
    r.c[1] -= 2.0 * w * S.c[2];
    r.c[2] += w * (S.c[1] - S.c[0]);
    if constexpr (Geometry::axisymmetric) r.c[3] = -(r.c[0] + r.c[1]);
  } else {
    // (W S - S W)_ab = W_ac S_cb + W_bc S_ca (S symmetric, W antisymmetric)
    for (int a = 0; a < 3; ++a)
      for (int b = a; b < 3; ++b) {
        double t = 0.0;
        for (int c = 0; c < 3; ++c) t += L.spin(a, c) * S(c, b) + L.spin(b, c) * S(c, a);
        r(a, b) += t;
      }
  }
  return r;
}

// The same rate for a strength model: its shear modulus; a fluid's is 0.
template <class Geometry, class Flow>
KOKKOS_INLINE_FUNCTION typename Geometry::Stress deviatoric_rate(const VelocityGradient<Geometry>& L,
                                                                 const typename Geometry::Stress& S,
                                                                 const J2Plasticity<Flow>& strength) {
  return deviatoric_rate<Geometry>(L, S, strength.G);
}
template <class Geometry>
KOKKOS_INLINE_FUNCTION typename Geometry::Stress deviatoric_rate(const VelocityGradient<Geometry>&,
                                                                 const typename Geometry::Stress&, const NoStrength&) {
  typename Geometry::Stress r;
  for (int k = 0; k < Geometry::stress_components; ++k) r.c[k] = 0.0;
  return r;
}

// Longitudinal (P-wave) speed of an elastic solid: sqrt(c^2 + 4G / (3 rho)),
// for the time step of a material with strength.
KOKKOS_INLINE_FUNCTION double longitudinal_sound_speed(double c_bulk, double G, double rho) {
  return math::sqrt(c_bulk * c_bulk + 4.0 * G / (3.0 * rho));
}

}  // namespace hullpoint
