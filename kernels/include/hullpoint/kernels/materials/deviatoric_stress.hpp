#pragma once
// Packed deviatoric stress at one stress point (Geometry::Stress, in the
// layout of sym_tensor.hpp: xx, yy, xy | rr, zz, rz, tt | xx, yy, zz, yz, xz,
// xy), its loads and stores, and the J2 measures.
//
// Planar2D is plane strain: the out-of-plane deviator S_zz = -(S_xx + S_yy)
// is implied, not stored, and enters S:S and sigma_eq. In rz the hoop
// component is stored and kept at S_tt = -(S_rr + S_zz).

#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/kokkos_compat.hpp>

namespace hullpoint {

// Row i of an (n, Geometry::stress_components) View.
template <class Geometry, class View>
KOKKOS_INLINE_FUNCTION typename Geometry::Stress load_stress(const View& S, int i) {
  typename Geometry::Stress s;
  for (int k = 0; k < Geometry::stress_components; ++k) s.c[k] = S(i, k);
  return s;
}

template <class Geometry, class View>
KOKKOS_INLINE_FUNCTION void store_stress(const View& S, int i, const typename Geometry::Stress& s) {
  for (int k = 0; k < Geometry::stress_components; ++k) S(i, k) = s.c[k];
}

// S:S of a deviator, with the implied S_zz in planar 2D.
template <class Geometry>
KOKKOS_INLINE_FUNCTION double deviator_contraction(const typename Geometry::Stress& s) {
  if constexpr (Geometry::axisymmetric) {
    return s.c[0] * s.c[0] + s.c[1] * s.c[1] + 2.0 * s.c[2] * s.c[2] + s.c[3] * s.c[3];
  } else if constexpr (Geometry::dim == 2) {
    const double zz = s.c[0] + s.c[1];
    return s.c[0] * s.c[0] + s.c[1] * s.c[1] + zz * zz + 2.0 * s.c[2] * s.c[2];
  } else {
    double r = 0.0;
    for (int k = 0; k < 6; ++k) r += (k < 3 ? 1.0 : 2.0) * s.c[k] * s.c[k];
    return r;
  }
}

// sigma_eq = sqrt(3/2 S:S).
template <class Geometry>
KOKKOS_INLINE_FUNCTION double equivalent_stress(const typename Geometry::Stress& s) {
  return math::sqrt(1.5 * deviator_contraction<Geometry>(s));
}

// Remove the round-off trace that a stored diagonal accumulates: rz sets
// S_tt = -(S_rr + S_zz), 3D subtracts tr(S)/3; planar 2D stores no trace.
template <class Geometry>
KOKKOS_INLINE_FUNCTION void enforce_traceless(typename Geometry::Stress& s) {
  if constexpr (Geometry::axisymmetric) {
    s.c[3] = -(s.c[0] + s.c[1]);
  } else if constexpr (Geometry::dim == 3) {
    const double third = (s.c[0] + s.c[1] + s.c[2]) / 3.0;
    for (int a = 0; a < 3; ++a) s.c[a] -= third;
  }
}

}  // namespace hullpoint
