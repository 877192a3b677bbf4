#pragma once
// Parameters of the tensor artificial viscosity Q = Q1 + Q2 (METHOD.md
// section 5), shared by tensor_viscosity, viscous_dissipation and
// viscous_time_step. Units cm, g, us.

#include <limits>

namespace hullpoint {

// Second-order (quadratic) part, METHOD 5.2. Every form uses the switch
//   pair approaching  <=>  x_ij . u_ij < -switch_tolerance |x_ij| |u_ij|.
enum class Q2Form {
  // (V2), the default: a2 rho sum w u(x)u / sum w over approaching pairs,
  // w = (x.u)^4 / |x|^4 = |u|^4 cos^4; 0 when no pair approaches. Jumps when
  // a single neighbour starts to approach (it takes the whole average).
  normalized,
  // Variant B: a2 rho sum_approaching w u(x)u / (sum_all |u|^4 + eps_u^4).
  // Same as (V2) when every pair approaches head-on; continuous.
  continuous,
  // Variant C: a2 rho sum_approaching cos^4 u(x)u. Continuous, but scales
  // with the neighbour count; 1-D calibration a2 = 2 <-> von Neumann-Richtmyer 1.
  plain_sum,
};

// First-order (linear) part, METHOD 5.3, no switch, no normalisation.
enum class Q1Form {
  // (V5), the default: -a1 rho c sum sym(n (x) u); zero for rigid rotation on
  // isotropic neighbourhoods.
  symmetrized,
  // (V4): -a1 rho c sum n_a u_b, not symmetric (-a1 rho c G L^T for a linear
  // field). Only tensor_viscosity_full can write it.
  literal,
};

struct ViscosityParams {
  double a1 = 0.75;  // first-order coefficient
  double a2 = 4.0;   // second-order coefficient ((V2): 4 <-> VNR 1 in 1-D)
  Q2Form q2 = Q2Form::normalized;
  Q1Form q1 = Q1Form::symmetrized;
  // eps_s of the approach switch, relative (dimensionless): round-off in rigid
  // rotation gives x.u ~ 1e-16 |x||u| with random sign.
  double switch_tolerance = 1e-8;
  // eps_u of Variant B, ABSOLUTE, in velocity units (cm/us). It only guards
  // the denominator sum_all |u|^4 against 0 and underflow; Variant B is
  // continuous without it (its numerator is bounded by |u|^6). At the default
  // 1e-12 cm/us (1e-8 m/s) it changes Q2 by a relative 1e-48 at 1 cm/us.
  double velocity_floor = 1e-12;
  // Axisymmetric only: add the hoop term Q1_tt = -a1 rho c g D_tt (METHOD
  // 5.7) with D_tt = u_r / r of the stress point and g = tr(G) / 2,
  // G = sum_j r_ij n_ij (x) n_ij (g = sqrt(2) Delta on the staggered square),
  // but g <= r, and g >= the smallest principal value of G: within g of the
  // axis the hoop direction is alike to the radial one, whose spacing Q_rr
  // sees (on an isotropic set g is unchanged). Off by default: Q_tt = 0.
  bool hoop_q1 = false;
  // Axisymmetric only: add Q2_tt = a2 rho h^2 D_tt^2 where D_tt < 0, with
  // h^2 = mean_j |x_ij|^2 / 2 (the in-plane (V2) diagonal under uniform
  // compression: Delta^2 / 4 on the staggered square), bounded like g: at
  // most r^2, at least the smallest principal value of mean_j x_ij x_ij^T.
  // Without a hoop Q the in-plane Q_rr meets Q_tt = 0 in the hoop term
  // (Sigma_rr - Sigma_tt) / r of (M13), a force toward the axis that grows
  // like 1 / r. With either hoop term on, a point on the axis takes
  // Q_tt = Q_rr. Off by default.
  bool hoop_q2 = false;
  // Smoothness limiter on Q2 (METHOD 5.4: Q should vanish under self-similar
  // compression, which (V2) does not; Caramana, Shashkov and Whalen). The
  // whole Q2 (and the rz hoop Q2) is scaled by (1 - phi)^2, phi the (V2)-
  // weighted mean over the approaching pairs of
  //   phi_ij = r^2,  r = min(g_i / g_j, g_j / g_i)  when g_i g_j > 0, else 0,
  //   g = x_ij . L x_ij  (in-plane) with L_i of the stress point and L_j of
  //   the velocity point (the mean over its stress neighbours):
  // where both ends see the same gradient along the pairs (smooth flow, the
  // cold gas ahead of a shock) Q2 fades; across a shock's edge, where one end
  // sees no compression, it stays whole. One factor per point keeps the
  // (V2) tensor's shape (scaling each pair apart let a refined Noh run grow
  // a checkerboard); the square, rather than van Leer's 2r / (1 + r), keeps
  // Q2 inside a shock smeared over a few points. Q1 is not limited. Needs
  // Q2Form::normalized and the gradients (tensor_viscosity's
  // Q2LimiterGradients overload). Off by default.
  bool q2_limiter = false;
  // Smoothness limiter on Q1, the first-order part meant for noise (METHOD
  // 5.3): without it Q1 is a Landshoff viscosity a1 rho c g D on every
  // smooth flow, which in a solid's plastic flow adds to the flow stress.
  // The whole Q1 (and the rz hoop Q1) is scaled by (1 - phi)^2, phi the
  // |u_ij|-weighted mean over all pairs of
  //   phi_ij = r^2,  r = max(0, a . b) / max(|a|^2, |b|^2),
  //   a = L_i x_ij, b = L_j x_ij  (in-plane, L as for q2_limiter):
  // the relative velocity that each end's gradient predicts for the pair
  // (vectors, so that shear along a pair counts too; r = 1 for equal ones).
  // Smooth flow keeps little Q1; a sawtooth or checkerboard, where the
  // neighbours' gradients disagree, keeps it whole. Less damped noise costs
  // energy conservation, and Noh needs Q1 whole (README, Taylor anvil).
  // Needs the gradients (the Q2LimiterGradients overload). Off by default.
  bool q1_limiter = false;
};

// What viscous_time_step returns when no stress point constrains the step
// (no neighbours, or c = 0 and nothing moves): the largest double, never NaN.
constexpr double unlimited_time_step = std::numeric_limits<double>::max();

}  // namespace hullpoint
