#pragma once
// The Q2 smoothness limiter of ViscosityParams::q2_limiter: the fraction
// phi of one stress point -> velocity point pair's relative velocity that a
// smooth (linear) flow explains, from the velocity gradients at both ends.

#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/vec.hpp>
#include <hullpoint/core/views.hpp>

namespace hullpoint {

// Velocity gradients at both ends of the stress -> velocity pairs, in the
// layout of mls_velocity_gradient, (n, Geometry::gradient_components): one
// row per stress point, and one per velocity point of the set that
// tensor_viscosity sees (mean_stress_gradient fills it from the first).
template <class Mem>
struct Q2LimiterGradients {
  TensorView<Mem> stress;
  TensorView<Mem> velocity;
};

}  // namespace hullpoint

namespace hullpoint::detail {

template <int D, class Mem>
struct Q2Limiter {
  TensorView<Mem> stress, velocity;  // empty when the limiter is off

  // x . L x over the in-plane / 3-D block of row i.
  KOKKOS_INLINE_FUNCTION static double along(const TensorView<Mem>& L, int i, const Vec<D>& x) {
    double g = 0.0;
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) g += x[a] * L(i, a * D + b) * x[b];
    return g;
  }

  // phi = r^2 with r = min(g_i / g_j, g_j / g_i) where both ends see the
  // same sign along x, else 0 (also when either sees nothing).
  KOKKOS_INLINE_FUNCTION double phi(int i, int j, const Vec<D>& x) const {
    const double gi = along(stress, i, x), gj = along(velocity, j, x);
    if (!((gi > 0.0 && gj > 0.0) || (gi < 0.0 && gj < 0.0))) return 0.0;
    const double r = math::min(gi / gj, gj / gi);
    return r * r;
  }
};

}  // namespace hullpoint::detail
