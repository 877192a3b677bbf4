#pragma once
// The smoothness limiters of ViscosityParams::q2_limiter and q1_limiter:
// the fraction phi of one stress point -> velocity point pair's relative
// velocity that a smooth (linear) flow explains, from the velocity
// gradients at both ends.

#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/mat.hpp>
#include <hullpoint/core/vec.hpp>
#include <hullpoint/core/views.hpp>

namespace hullpoint {

// Velocity gradients at both ends of the stress -> velocity pairs (for
// either limiter; the name is the first one's), in the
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
  Q2LimiterGradients<Mem> gradients;  // empty Views when the limiter is off

  // The in-plane / 3-D block of row i.
  KOKKOS_INLINE_FUNCTION static Mat<D> block(const TensorView<Mem>& L, int i) {
    Mat<D> m;
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) m(a, b) = L(i, a * D + b);
    return m;
  }

  KOKKOS_INLINE_FUNCTION Mat<D> stress_gradient(int i) const { return block(gradients.stress, i); }

  // phi = r^2 with r = min(g_s / g_v, g_v / g_s), g = x . L x, where both
  // ends see the same sign along x, else 0 (also when either sees nothing).
  // L_s: stress_gradient(i), read once per stress point.
  KOKKOS_INLINE_FUNCTION double phi(const Mat<D>& L_s, int j, const Vec<D>& x) const {
    const double gs = dot(x, L_s * x), gv = dot(x, block(gradients.velocity, j) * x);
    if (!((gs > 0.0 && gv > 0.0) || (gs < 0.0 && gv < 0.0))) return 0.0;
    const double r = math::min(gs / gv, gv / gs);
    return r * r;
  }

  // (1 - phi)^2, the fraction of Q that a limiter keeps, for the weighted
  // mean phi = phi_sum / weight_sum (weight_sum > 0).
  KOKKOS_INLINE_FUNCTION static double kept_fraction(double phi_sum, double weight_sum) {
    const double keep = 1.0 - phi_sum / weight_sum;
    return keep * keep;
  }

  // Q1's phi = r^2 with r = max(0, a . b) / max(|a|^2, |b|^2) for the
  // predicted relative velocities a = L_s x, b = L_j x: 1 when they are
  // equal, 0 when they are not alike or either end predicts nothing.
  KOKKOS_INLINE_FUNCTION double phi_vector(const Mat<D>& L_s, int j, const Vec<D>& x) const {
    const Vec<D> a = L_s * x, b = block(gradients.velocity, j) * x;
    const double ab = dot(a, b), largest = math::max(dot(a, a), dot(b, b));
    if (!(ab > 0.0)) return 0.0;
    const double r = ab / largest;
    return r * r;
  }
};

}  // namespace hullpoint::detail
