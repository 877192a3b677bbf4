#pragma once
// The velocity gradient at one stress point, packed as the MLS kernel writes
// it: a row of an (n, Geometry::gradient_components) View with
// L_ab = du_a/dx_b at a * dim + b, and in rz a 5th entry, the hoop rate
// u_r / r (L_rr on the axis, METHOD.md M12). Planar2D is plane strain
// (D_zz = 0).
//
// Strain-rate measures derived from it, in the packed stress layout of the
// geometry (sym_tensor.hpp: xx, yy, xy | rr, zz, rz, tt | xx, yy, zz, yz, xz, xy).

#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/kernels/materials/deviatoric_stress.hpp>

#include <type_traits>

namespace hullpoint {

template <class Geometry>
struct VelocityGradient {
  static_assert(is_geometry<Geometry>::value, "hullpoint: Geometry is Planar2D, Axisymmetric2D or Cartesian3D");
  static constexpr int dim = Geometry::dim;
  static constexpr int ncomp = Geometry::gradient_components;
  double c[ncomp];

  // du_a/dx_b (in-plane in rz).
  KOKKOS_INLINE_FUNCTION double operator()(int a, int b) const { return c[a * dim + b]; }
  KOKKOS_INLINE_FUNCTION double& operator()(int a, int b) { return c[a * dim + b]; }
  // D_tt = u_r / r; rz only.
  KOKKOS_INLINE_FUNCTION double hoop() const { return c[ncomp - 1]; }

  // W_ab = (L_ab - L_ba) / 2.
  KOKKOS_INLINE_FUNCTION double spin(int a, int b) const { return 0.5 * ((*this)(a, b) - (*this)(b, a)); }
};

// Row i of an (n, Geometry::gradient_components) View.
template <class Geometry, class View>
KOKKOS_INLINE_FUNCTION VelocityGradient<Geometry> load_velocity_gradient(const View& L, int i) {
  VelocityGradient<Geometry> g;
  for (int k = 0; k < Geometry::gradient_components; ++k) g.c[k] = L(i, k);
  return g;
}

// div u = tr D, plus u_r / r in rz (METHOD.md G2, M11).
template <class Geometry>
KOKKOS_INLINE_FUNCTION double velocity_divergence(const VelocityGradient<Geometry>& L) {
  double t = 0.0;
  for (int a = 0; a < Geometry::dim; ++a) t += L(a, a);
  if constexpr (Geometry::axisymmetric) t += L.hoop();
  return t;
}

// D' = D - (tr D / 3) I, packed like the stress of the geometry; in planar
// 2D the out-of-plane D'_zz = -(D'_xx + D'_yy) is implied.
template <class Geometry>
KOKKOS_INLINE_FUNCTION typename Geometry::Stress deviatoric_strain_rate(const VelocityGradient<Geometry>& L) {
  const double third = velocity_divergence(L) / 3.0;
  typename Geometry::Stress d;
  if constexpr (Geometry::axisymmetric) {
    d.c[0] = L(0, 0) - third;
    d.c[1] = L(1, 1) - third;
    d.c[2] = 0.5 * (L(0, 1) + L(1, 0));
    d.c[3] = L.hoop() - third;
  } else {
    for (int a = 0; a < Geometry::dim; ++a) {
      d(a, a) = L(a, a) - third;
      for (int b = a + 1; b < Geometry::dim; ++b) d(a, b) = 0.5 * (L(a, b) + L(b, a));
    }
  }
  return d;
}

// sqrt(2/3 D':D'), the equivalent (von Mises) strain rate.
template <class Geometry>
KOKKOS_INLINE_FUNCTION double equivalent_strain_rate(const VelocityGradient<Geometry>& L) {
  return math::sqrt(2.0 / 3.0 * deviator_contraction<Geometry>(deviatoric_strain_rate(L)));
}

}  // namespace hullpoint
