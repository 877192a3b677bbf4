#pragma once
// J2 radial return at one stress point (METHOD.md 6.3, G7) and the adiabatic
// heating of its plastic work (G9).
//
// Given the trial deviator S* (S^n + dt * rate, or a predictor-corrector stage
// value) with sigma_eq* = sqrt(3/2 S*:S*):
//   implicit: if sigma_eq* <= Y(eps_p, 0, T) the step is elastic; otherwise
//     d solves f(d) = sigma_eq* - 3G d - Y(eps_p + d, d / dt, T) = 0 on
//     [0, (sigma_eq* - Y(eps_p, 0, T)) / (3G)] (f decreasing, f(0) > 0 >= f(hi)
//     because Y is non-decreasing in eps_p and rate), by Newton steps in ln d
//     kept in the bracket, and bisection where one leaves it or stalls, until
//     |f| <= tolerance * sigma_eq*;
//   explicit_yield: Y = Y(eps_p, eq_strain_rate, T), d = (sigma_eq* - Y) / (3G);
//   then S = (1 - 3G d / sigma_eq*) S* (Wilkins), sigma_eq = sigma_eq* - 3G d,
//   plastic work per unit volume W_p = sigma_eq d, dT = chi W_p / (rho c_p).
// The round-off trace of S* is removed first (enforce_traceless: rz resets
// S_tt = -(S_rr + S_zz), 3D subtracts tr/3).

#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/kernels/materials/deviatoric_stress.hpp>
#include <hullpoint/kernels/materials/flow_stress.hpp>
#include <hullpoint/kernels/materials/j2_plasticity.hpp>

namespace hullpoint {

template <class Geometry>
struct RadialReturnResult {
  typename Geometry::Stress S;  // returned deviator
  double d_eps_p;               // equivalent plastic strain increment (>= 0)
  double sigma_eq;              // sigma_eq of S
  double plastic_work;          // sigma_eq d_eps_p, per unit volume (Mbar)
  double dT;                    // adiabatic temperature increment, K
  int iterations;               // evaluations of Y after the yield check (0: elastic or explicit)
  bool converged;               // implicit: |f| <= tolerance * sigma_eq* (or bracket at round-off)
};

// dT = chi W_p / (rho c_p) (G9).
KOKKOS_INLINE_FUNCTION double adiabatic_temperature_increment(double plastic_work, double rho, double c_p,
                                                              double chi) {
  return chi * plastic_work / (rho * c_p);
}

namespace detail {

// Residual f(d) and df/dd of the implicit return.
template <class Flow>
struct ReturnResidual {
  Flow flow;
  double sigma_trial, three_G, eps_p, T, dt;

  KOKKOS_INLINE_FUNCTION void operator()(double d, double& f, double& df) const {
    const FlowStressSlopes y = flow.flow_stress_slopes(eps_p + d, d / dt, T);
    f = sigma_trial - three_G * d - y.Y;
    df = -three_G - y.dY_deps_p - y.dY_drate / dt;
  }
};

// Root of the decreasing f on [0, hi] with f(0) > 0 >= f(hi), by Newton steps
// in x = ln d, d <- d exp(-f / (d f')), from hi. For Johnson-Cook, Y(e^x)
// is convex in x (a product of positive, increasing, convex factors), so
// f(e^x) is concave and these steps approach the root from above without
// overshoot, also where the rate term's log makes f steep near d = 0 (Newton
// in d overshoots there). A step that leaves the bracket, or one after a
// step that failed to halve |f|, is replaced by bisection: any flow stress
// that is non-decreasing in eps_p and rate converges.
template <class Flow>
KOKKOS_INLINE_FUNCTION double solve_return(const ReturnResidual<Flow>& res, double hi, double abs_tol,
                                           int max_iterations, int& iterations, bool& converged) {
  double lo = 0.0;
  double d = hi, f, df;
  res(d, f, df);
  iterations = 1;
  converged = math::abs(f) <= abs_tol;
  double f_before = 0.0;
  bool newton = false;
  while (!converged && iterations < max_iterations) {
    if (f > 0.0)
      lo = d;
    else
      hi = d;
    const bool stalled = newton && math::abs(f) > 0.5 * f_before;
    const double step = d * math::exp(-f / (d * df));
    newton = !stalled && step > lo && step < hi;  // false for a NaN step too
    d = newton ? step : 0.5 * (lo + hi);
    f_before = math::abs(f);
    res(d, f, df);
    ++iterations;
    converged = math::abs(f) <= abs_tol || hi - lo <= 4.0e-16 * hi;
  }
  return d;
}

}  // namespace detail

// S_trial: trial deviator; eps_p, T: start-of-step plastic strain and
// temperature; dt > 0 the step the trial rate was integrated over;
// eq_strain_rate: sqrt(2/3 D':D'), used by ReturnMapping::explicit_yield only.
template <class Geometry, class Flow>
KOKKOS_INLINE_FUNCTION RadialReturnResult<Geometry> radial_return(const typename Geometry::Stress& S_trial,
                                                                  double eps_p, double T, double rho, double dt,
                                                                  double eq_strain_rate,
                                                                  const J2Plasticity<Flow>& m) {
  RadialReturnResult<Geometry> out;
  out.S = S_trial;
  enforce_traceless<Geometry>(out.S);
  out.d_eps_p = 0.0;
  out.plastic_work = 0.0;
  out.dT = 0.0;
  out.iterations = 0;
  out.converged = true;
  const double sigma_trial = equivalent_stress<Geometry>(out.S);
  out.sigma_eq = sigma_trial;
  const double three_G = 3.0 * m.G;

  double d = 0.0;
  if (m.mapping == ReturnMapping::explicit_yield) {
    const double Y = m.flow.flow_stress(eps_p, eq_strain_rate, T);
    if (sigma_trial <= Y) return out;
    d = (sigma_trial - Y) / three_G;
  } else {
    const double Y0 = m.flow.flow_stress(eps_p, 0.0, T);
    if (sigma_trial <= Y0) return out;
    const detail::ReturnResidual<Flow> res{m.flow, sigma_trial, three_G, eps_p, T, dt};
    d = detail::solve_return(res, (sigma_trial - Y0) / three_G, m.tolerance * sigma_trial, m.max_iterations,
                             out.iterations, out.converged);
  }
  const double scale = math::max(1.0 - three_G * d / sigma_trial, 0.0);
  for (int k = 0; k < Geometry::stress_components; ++k) out.S.c[k] *= scale;
  out.d_eps_p = d;
  out.sigma_eq = scale * sigma_trial;
  out.plastic_work = out.sigma_eq * d;
  out.dT = adiabatic_temperature_increment(out.plastic_work, rho, m.c_p, m.chi);
  return out;
}

// The fluid: no deviator, no plastic work.
template <class Geometry>
KOKKOS_INLINE_FUNCTION RadialReturnResult<Geometry> radial_return(const typename Geometry::Stress&, double, double,
                                                                  double, double, double, const NoStrength&) {
  RadialReturnResult<Geometry> out;
  for (int k = 0; k < Geometry::stress_components; ++k) out.S.c[k] = 0.0;
  out.d_eps_p = 0.0;
  out.sigma_eq = 0.0;
  out.plastic_work = 0.0;
  out.dT = 0.0;
  out.iterations = 0;
  out.converged = true;
  return out;
}

}  // namespace hullpoint
