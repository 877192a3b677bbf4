#pragma once
// What a flow-stress model hands the radial return (radial_return.hpp):
//   double flow_stress(eps_p, eps_rate, T) const                Y
//   FlowStressSlopes flow_stress_slopes(eps_p, eps_rate, T) const
// both KOKKOS_INLINE_FUNCTION, with Y non-decreasing in eps_p and eps_rate
// (the implicit return brackets its root on that). johnson_cook.hpp is one.

#include <hullpoint/core/kokkos_compat.hpp>

namespace hullpoint {

// Y and its partial derivatives, for the Newton step of the implicit return.
// An unbounded derivative (eps_p^(n-1) at eps_p = 0) is reported as
// flow_stress_slope_unbounded; the return's bisection safeguard copes.
constexpr double flow_stress_slope_unbounded = 1.0e300;

struct FlowStressSlopes {
  double Y;
  double dY_deps_p;
  double dY_drate;  // per unit equivalent plastic strain rate (us)
};

}  // namespace hullpoint
