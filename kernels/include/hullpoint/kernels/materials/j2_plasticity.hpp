#pragma once
// A hypo-elastic, J2 (von Mises) plastic solid: the strength model the stress
// update takes as a template parameter and copies by value into its kernels.
// FlowStress is any flow_stress.hpp model (JohnsonCook).
//
//   J2Plasticity<JohnsonCook> cu{G, jc, c_p};           // chi 0.9, implicit return
//   J2Plasticity<JohnsonCook> cu{G, jc, c_p, 1.0, ReturnMapping::explicit_yield};
//
// NoStrength is the fluid: S stays 0.

namespace hullpoint {

// How the radial return finds the plastic strain increment (METHOD.md 6.3):
//   implicit:        solve sigma_eq* - 3G d = Y(eps_p + d, d / dt, T) (G7);
//   explicit_yield:  Y at the start state (eps_p, sqrt(2/3 D':D'), T), one scaling.
enum class ReturnMapping { implicit, explicit_yield };

template <class FlowStress>
struct J2Plasticity {
  using flow_stress_type = FlowStress;
  double G;             // shear modulus, Mbar
  FlowStress flow;      // Y(eps_p, eps_rate, T)
  double c_p;           // specific heat, (cm/us)^2 / K
  double chi = 0.9;     // Taylor-Quinney fraction of plastic work into heat (G9)
  ReturnMapping mapping = ReturnMapping::implicit;
  double tolerance = 1e-10;  // |f| <= tolerance * sigma_eq* ends the implicit return
  int max_iterations = 100;  // Newton / bisection steps; 100 bisections reach round-off
};

struct NoStrength {};

}  // namespace hullpoint
