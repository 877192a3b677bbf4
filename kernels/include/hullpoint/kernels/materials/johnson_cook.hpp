#pragma once
// Johnson-Cook flow stress (METHOD.md 6.3, G8), code units (Mbar, 1/us, K):
//   Y = [A + B eps_p^n] [1 + C ln rate*] [1 - (T*)^m]
//   rate* = max(eps_rate / rate0, 1),  T* = clamp((T - T_room) / (T_melt - T_room), 0, 1)
// The clamps make Y continuous: no rate softening below rate0, no thermal
// hardening below T_room, Y = 0 at and above T_melt.

#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/kernels/materials/flow_stress.hpp>

namespace hullpoint {

struct JohnsonCook {
  double A;       // initial yield stress, Mbar
  double B;       // hardening modulus, Mbar
  double n;       // hardening exponent
  double C;       // strain-rate coefficient
  double m;       // thermal-softening exponent
  double rate0;   // reference plastic strain rate, 1/us (1/s = 1e-6 /us)
  double T_room;  // K
  double T_melt;  // K

  KOKKOS_INLINE_FUNCTION double homologous_temperature(double T) const {
    return math::min(math::max((T - T_room) / (T_melt - T_room), 0.0), 1.0);
  }

  KOKKOS_INLINE_FUNCTION double flow_stress(double eps_p, double eps_rate, double T) const {
    const double eps = math::max(eps_p, 0.0);
    const double hardening = A + B * math::pow(eps, n);
    const double rate = math::max(eps_rate / rate0, 1.0);
    return hardening * (1.0 + C * math::log(rate)) * thermal_factor(T);
  }

  KOKKOS_INLINE_FUNCTION FlowStressSlopes flow_stress_slopes(double eps_p, double eps_rate, double T) const {
    const double eps = math::max(eps_p, 0.0);
    const double eps_n = math::pow(eps, n);
    const double hardening = A + B * eps_n;
    const double rate = eps_rate / rate0;
    const bool rate_active = rate > 1.0;
    const double rate_factor = 1.0 + C * (rate_active ? math::log(rate) : 0.0);
    const double theta = thermal_factor(T);
    // d(B eps^n)/d eps = B n eps^(n-1), unbounded at eps = 0 for n < 1.
    double dh = 0.0;
    if (B != 0.0) {
      if (eps > 0.0)
        dh = B * n * eps_n / eps;
      else
        dh = n < 1.0 ? flow_stress_slope_unbounded : (n == 1.0 ? B : 0.0);
    }
    FlowStressSlopes out;
    out.Y = hardening * rate_factor * theta;
    out.dY_deps_p = dh * rate_factor * theta;
    out.dY_drate = rate_active ? hardening * C / eps_rate * theta : 0.0;
    return out;
  }

  KOKKOS_INLINE_FUNCTION double thermal_factor(double T) const {
    const double ts = homologous_temperature(T);
    return 1.0 - (ts > 0.0 ? math::pow(ts, m) : 0.0);
  }
};

}  // namespace hullpoint
