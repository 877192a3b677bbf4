#pragma once
// Ideal-gas equation of state (METHOD.md 6.4, G10), code units (cm, g, us):
//   p = (gamma - 1) rho e,   c = sqrt(gamma p / rho) = sqrt(gamma (gamma - 1) e).
// Cold gas (e = 0, the Noh inflow) has p = c = 0; a negative e (round-off
// behind a strong expansion) gives a negative p but c = 0, never NaN.
//
// A small struct copied by value into kernels, with the same shape as
// MieGruneisen: pressure(rho, e) and sound_speed(rho, e).

#include <hullpoint/core/kokkos_compat.hpp>

namespace hullpoint {

struct IdealGas {
  double gamma = 5.0 / 3.0;  // ratio of specific heats, > 1

  KOKKOS_INLINE_FUNCTION double pressure(double rho, double e) const { return (gamma - 1.0) * rho * e; }

  KOKKOS_INLINE_FUNCTION double sound_speed(double /*rho*/, double e) const {
    return math::sqrt(gamma * (gamma - 1.0) * math::max(e, 0.0));
  }
};

}  // namespace hullpoint
