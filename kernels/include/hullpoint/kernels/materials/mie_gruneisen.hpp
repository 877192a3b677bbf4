#pragma once
// Mie-Grueneisen equation of state with a linear Us-up Hugoniot reference
// (METHOD.md 6.4, G11 and G12), in code units (cm, g, us; Mbar):
//   mu = rho / rho0 - 1
//   mu >= 0: p = rho0 c0^2 mu [1 + (1 - gamma0/2) mu] / [1 - (s - 1) mu]^2 + gamma0 rho0 e
//   mu <  0: p = rho0 c0^2 mu + gamma0 rho0 e
//   c^2 = A'(mu) / rho0 + gamma0 rho0 p / rho^2   (isentropic dp/drho)
// which is p_H(eta) (1 - gamma0 eta / 2) + gamma0 rho0 e with
// p_H = rho0 c0^2 eta / (1 - s eta)^2, eta = 1 - rho0 / rho.
//
// Guard: 1 - s eta > 0 is 1 - (s - 1) mu > 0, so mu is capped at
// compression_cap / (s - 1) (s > 1); beyond it the pressure stays at its
// (very large) cap value plus the thermal term, and the sound speed uses the
// stiffness there. c^2 is floored at 0 (deep tension with e < 0).
//
// A small struct copied by value into kernels; an EOS is any type with
// pressure(rho, e) and sound_speed(rho, e) like this one.

#include <hullpoint/core/kokkos_compat.hpp>

namespace hullpoint {

struct MieGruneisen {
  double rho0;    // reference density, g/cm^3
  double c0;      // bulk sound speed (Hugoniot intercept), cm/us
  double s;       // Us-up slope
  double gamma0;  // Grueneisen parameter at rho0 (gamma rho = gamma0 rho0)
  double compression_cap = 0.999;  // fraction of the singular compression 1/(s - 1)

  // mu = rho / rho0 - 1, capped below the Hugoniot singularity.
  KOKKOS_INLINE_FUNCTION double compression(double rho) const {
    const double mu = rho / rho0 - 1.0;
    return s > 1.0 ? math::min(mu, compression_cap / (s - 1.0)) : mu;
  }

  // Cold (reference) part A(mu) of the pressure and its derivative dA/dmu.
  KOKKOS_INLINE_FUNCTION double reference_pressure(double mu) const {
    const double k = rho0 * c0 * c0;
    if (mu < 0.0) return k * mu;
    const double den = 1.0 - (s - 1.0) * mu;
    return k * mu * (1.0 + (1.0 - 0.5 * gamma0) * mu) / (den * den);
  }
  KOKKOS_INLINE_FUNCTION double reference_stiffness(double mu) const {
    const double k = rho0 * c0 * c0;
    if (mu < 0.0) return k;
    const double den = 1.0 - (s - 1.0) * mu;
    return k * ((1.0 + (2.0 - gamma0) * mu) * den + 2.0 * (s - 1.0) * mu * (1.0 + (1.0 - 0.5 * gamma0) * mu)) /
           (den * den * den);
  }

  KOKKOS_INLINE_FUNCTION double pressure(double rho, double e) const {
    return reference_pressure(compression(rho)) + gamma0 * rho0 * e;
  }

  KOKKOS_INLINE_FUNCTION double sound_speed(double rho, double e) const {
    const double p = pressure(rho, e);
    const double c2 = reference_stiffness(compression(rho)) / rho0 + gamma0 * rho0 * p / (rho * rho);
    return math::sqrt(math::max(c2, 0.0));
  }

  // Hugoniot pressure p_H(rho) = rho0 c0^2 eta / (1 - s eta)^2 (rho >= rho0),
  // reached with e = p_H eta / (2 rho0).
  KOKKOS_INLINE_FUNCTION double hugoniot_pressure(double rho) const {
    const double eta = 1.0 - rho0 / rho;
    const double den = 1.0 - s * eta;
    return rho0 * c0 * c0 * eta / (den * den);
  }
};

}  // namespace hullpoint
