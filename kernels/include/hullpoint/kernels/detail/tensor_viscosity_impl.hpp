#pragma once
// Per-stress-point evaluation of Q = Q1 + Q2 (METHOD 5.2, 5.3, 5.7): one
// thread per stress point, one pass over its velocity neighbours. The forms
// are template parameters, so the pair loop carries no runtime dispatch.

#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/mat.hpp>
#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/core/sym_eigen.hpp>
#include <hullpoint/core/sym_tensor.hpp>
#include <hullpoint/core/vec.hpp>
#include <hullpoint/kernels/detail/q2_limiter.hpp>
#include <hullpoint/kernels/viscosity_params.hpp>

#include <type_traits>

namespace hullpoint::detail {

// The host parameters as the kernels see them (squares precomputed).
struct ViscosityCoefficients {
  double a1;
  double a2;
  double switch_tol2;  // eps_s^2
  double floor4;       // eps_u^4
  bool hoop_q1;
  bool hoop_q2;
  bool q2_limiter;
  bool q1_limiter;

  static ViscosityCoefficients from(const ViscosityParams& p) {
    const double f2 = p.velocity_floor * p.velocity_floor;
    return ViscosityCoefficients{p.a1,      p.a2,      p.switch_tolerance * p.switch_tolerance, f2 * f2,
                                 p.hoop_q1, p.hoop_q2, p.q2_limiter, p.q1_limiter};
  }
};

// x.u < -eps |x||u| without a square root; false whenever x or u is 0.
KOKKOS_INLINE_FUNCTION bool approaching(double xu, double xx, double uu, double switch_tol2) {
  return xu < 0.0 && xu * xu > switch_tol2 * xx * uu;
}

// The rz hoop Q's length (squared, for Q2) from the pairs' in-plane moment
// A (G = sum |x| n n^T for Q1, mean x x^T for Q2): its mean principal value
// tr(A) / 2, but at most `cap` (r, or r^2) and never below the smallest
// principal value. Beside the axis the hoop direction is the radial one
// turned (on it Q_tt = Q_rr), so it takes the radial spacing that Q_rr
// sees: where cells are thin in r (spherical Noh's cold inflow beside the
// axis) the mean made Q_tt about 3 Q_rr, and the hoop force
// (Q_tt - Q_rr) / r pushed the inflow off the axis. On an isotropic set both
// principal values are the mean.
KOKKOS_INLINE_FUNCTION double hoop_length(const Mat<2>& A, double cap) {
  return math::max(sym_eigenvalues(A)[1], math::min(0.5 * trace(A), cap));
}

// Q of one stress point: the in-plane/3-D tensor (full, Q1 possibly not
// symmetric) and the hoop component (rz only, else 0).
template <int D>
struct PointViscosity {
  Mat<D> q;
  double q_tt;
};

template <class Geometry, Q2Form F2, Q1Form F1, class SX, class SU, class Rho, class C, class VX, class VU, class Mem>
struct ViscosityEvaluator {
  static constexpr int D = Geometry::dim;
  SX sx;
  SU su;
  Rho rho;
  C c;
  VX vx;
  VU vu;
  NeighborList<Mem> nl;
  ViscosityCoefficients k;
  Q2Limiter<Geometry::dim, Mem> limiter;

  KOKKOS_INLINE_FUNCTION PointViscosity<D> operator()(int i) const {
    Vec<D> xs, us;
    for (int a = 0; a < D; ++a) {
      xs[a] = sx(i, a);
      us[a] = su(i, a);
    }
    double s2[D][D];  // sum w u (x) u, upper triangle
    double m1[D][D];  // sum n (x) u
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) s2[a][b] = m1[a][b] = 0.0;
    double w_sum = 0.0;   // (V2) denominator
    double phi_sum = 0.0;  // sum w phi, the Q2 limiter's (V2)-weighted mean numerator
    double phi1_sum = 0.0, speed_sum = 0.0;  // the Q1 limiter's sum |u| phi and sum |u|
    const Mat<D> L_s = (k.q2_limiter || k.q1_limiter) ? limiter.stress_gradient(i) : Mat<D>::zero();
    double u4_sum = 0.0;  // Variant B denominator
    // rz: the moments of the hoop lengths (hoop_length) over the n_dir
    // neighbours with a direction
    [[maybe_unused]] Mat<D> G = Mat<D>::zero(), xx_moment = Mat<D>::zero();
    [[maybe_unused]] int n_dir = 0;

    const int end = nl.offsets(i + 1);
    // (V2) is a weighted mean, so its weights may be scaled freely: measured
    // in units of the largest relative speed they neither underflow (|u|^4
    // of a round-off velocity is subnormal, and a2 rho / sum w then inf)
    // nor overflow.
    double inv_u2_max = 1.0;
    if (F2 == Q2Form::normalized) {
      double u2_max = 0.0;
      for (int p = nl.offsets(i); p < end; ++p) {
        const int j = nl.indices(p);
        double uu = 0.0;
        for (int a = 0; a < D; ++a) uu += (vu(j, a) - us[a]) * (vu(j, a) - us[a]);
        u2_max = math::max(u2_max, uu);
      }
      // Relative speeds below 1e-140 are round-off: no second-order part.
      inv_u2_max = u2_max > 1e-280 ? 1.0 / u2_max : 0.0;
    }
    for (int p = nl.offsets(i); p < end; ++p) {
      const int j = nl.indices(p);
      Vec<D> x, u;
      for (int a = 0; a < D; ++a) {
        x[a] = vx(j, a) - xs[a];
        u[a] = vu(j, a) - us[a];
      }
      const double xx = dot(x, x), uu = dot(u, u), xu = dot(x, u);
      if (F2 == Q2Form::continuous) u4_sum += uu * uu;
      if (!(xx > 0.0)) continue;  // coincident points have no direction
      const double inv_r = 1.0 / math::sqrt(xx);
      if constexpr (Geometry::axisymmetric) {
        add_outer(G, inv_r, x, x);
        add_outer(xx_moment, 1.0, x, x);
        ++n_dir;
      }
      for (int a = 0; a < D; ++a)
        for (int b = 0; b < D; ++b) m1[a][b] += inv_r * x[a] * u[b];
      if (k.q1_limiter) {  // weighted like the pair's share of Q1, |n (x) u| = |u|
        const double speed = math::sqrt(uu);
        phi1_sum += speed * limiter.phi_vector(L_s, j, x);
        speed_sum += speed;
      }
      if (approaching(xu, xx, uu, k.switch_tol2)) {
        const double xu_r = xu * inv_r;
        const double t = xu_r * xu_r * inv_u2_max;  // |u|^2 cos^2, in units of max |u|^2 for (V2)
        double w;
        if (F2 == Q2Form::plain_sum) {
          const double cos2 = t / uu;
          w = cos2 * cos2;
        } else {
          w = t * t;
        }
        w_sum += w;
        if (k.q2_limiter) phi_sum += w * limiter.phi(L_s, j, x);  // (V2) only, checked on the host
        for (int a = 0; a < D; ++a)
          for (int b = a; b < D; ++b) s2[a][b] += w * u[a] * u[b];
      }
    }

    double scale2 = 0.0;
    const double rho_i = rho(i);
    if (F2 == Q2Form::normalized) {
      // A subnormal sum comes only from pairs ~1e-75 times slower than the
      // fastest one, whose Q2 ~ a2 rho |u|^2 is zero in double anyway.
      if (w_sum > 1e-290) scale2 = k.a2 * rho_i / w_sum;
    } else if (F2 == Q2Form::continuous) {
      const double den = u4_sum + k.floor4;
      if (den > 0.0) scale2 = k.a2 * rho_i / den;
    } else {
      scale2 = k.a2 * rho_i;
    }
    // The limiter scales the whole Q2, keeping the (V2) tensor's shape.
    const double keep2 = (k.q2_limiter && w_sum > 1e-290) ? limiter.kept_fraction(phi_sum, w_sum) : 1.0;
    scale2 *= keep2;
    double scale1 = -k.a1 * rho_i * c(i);
    if (k.q1_limiter && speed_sum > 0.0) scale1 *= limiter.kept_fraction(phi1_sum, speed_sum);  // and the hoop Q1

    PointViscosity<D> out;
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) {
        const double q2 = scale2 * (a <= b ? s2[a][b] : s2[b][a]);
        const double q1 = (F1 == Q1Form::literal) ? m1[a][b] : 0.5 * (m1[a][b] + m1[b][a]);
        out.q(a, b) = q2 + scale1 * q1;
      }
    out.q_tt = 0.0;
    if constexpr (Geometry::axisymmetric) {
      if (!(xs[0] > 0.0)) {
        if (k.hoop_q1 || k.hoop_q2) out.q_tt = out.q(0, 0);  // on the axis the hoop and radial directions are alike
      } else {
        const double r_s = xs[0], d_tt = us[0] / r_s;
        // Q1_tt = -a1 rho c g D_tt, g = tr(G) / 2 (hoop_length beside the axis).
        if (k.hoop_q1) out.q_tt += scale1 * hoop_length(G, r_s) * d_tt;
        // Q2_tt = a2 rho h^2 D_tt^2 in hoop compression, h^2 = mean |x|^2 / 2
        // (hoop_length beside the axis): under uniform compression it equals
        // the in-plane diagonal of (V2).
        if (k.hoop_q2 && d_tt < 0.0 && n_dir > 0) {
          xx_moment *= 1.0 / n_dir;
          out.q_tt += keep2 * k.a2 * rho_i * hoop_length(xx_moment, r_s * r_s) * d_tt * d_tt;
        }
      }
    }
    return out;
  }
};

// Writes packed symmetric Q: (n_s, Geometry::stress_components).
template <class Geometry, class Evaluator, class QOut>
struct PackedViscosityKernel {
  static constexpr int D = Geometry::dim;
  Evaluator eval;
  QOut q;

  KOKKOS_INLINE_FUNCTION void operator()(int i) const {
    const PointViscosity<D> v = eval(i);
    for (int a = 0; a < D; ++a)
      for (int b = a; b < D; ++b) q(i, sym_index<D>(a, b)) = v.q(a, b);
    if (Geometry::axisymmetric) q(i, 3) = v.q_tt;
  }
};

// Writes the full tensor: (n_s, Geometry::gradient_components), Q_ab at
// a * dim + b, and in rz Q_tt in column 4 (the layout of the MLS L).
template <class Geometry, class Evaluator, class QOut>
struct FullViscosityKernel {
  static constexpr int D = Geometry::dim;
  Evaluator eval;
  QOut q;

  KOKKOS_INLINE_FUNCTION void operator()(int i) const {
    const PointViscosity<D> v = eval(i);
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) q(i, a * D + b) = v.q(a, b);
    if (Geometry::axisymmetric) q(i, D * D) = v.q_tt;
  }
};

template <class Geometry, Q2Form F2, Q1Form F1, bool Full, class ExecSpace, class SX, class SU, class Rho, class C,
          class VX, class VU, class Mem, class QOut>
void launch_tensor_viscosity(const ExecSpace& space, const SX& sx, const SU& su, const Rho& rho, const C& c,
                             const VX& vx, const VU& vu, const NeighborList<Mem>& nl,
                             const ViscosityCoefficients& k, const Q2Limiter<Geometry::dim, Mem>& limiter,
                             const QOut& q) {
  using Evaluator = ViscosityEvaluator<Geometry, F2, F1, SX, SU, Rho, C, VX, VU, Mem>;
  const Evaluator eval{sx, su, rho, c, vx, vu, nl, k, limiter};
  const Kokkos::RangePolicy<ExecSpace> policy(space, 0, static_cast<int>(sx.extent(0)));
  if constexpr (Full) {
    Kokkos::parallel_for("hullpoint::tensor_viscosity_full", policy,
                         FullViscosityKernel<Geometry, Evaluator, QOut>{eval, q});
  } else {
    Kokkos::parallel_for("hullpoint::tensor_viscosity", policy,
                         PackedViscosityKernel<Geometry, Evaluator, QOut>{eval, q});
  }
}

// The runtime forms chosen once, outside every loop.
template <class Geometry, bool Full, class ExecSpace, class... Args>
void dispatch_tensor_viscosity(Q2Form q2, Q1Form q1, const ExecSpace& space, const Args&... args) {
  auto with_q1 = [&](auto f2) {
    constexpr Q2Form F2 = decltype(f2)::value;
    if (q1 == Q1Form::literal)
      launch_tensor_viscosity<Geometry, F2, Q1Form::literal, Full>(space, args...);
    else
      launch_tensor_viscosity<Geometry, F2, Q1Form::symmetrized, Full>(space, args...);
  };
  switch (q2) {
    case Q2Form::continuous: with_q1(std::integral_constant<Q2Form, Q2Form::continuous>{}); break;
    case Q2Form::plain_sum: with_q1(std::integral_constant<Q2Form, Q2Form::plain_sum>{}); break;
    default: with_q1(std::integral_constant<Q2Form, Q2Form::normalized>{}); break;
  }
}

}  // namespace hullpoint::detail
