#pragma once
// Deviatoric stress update at every stress point, for a strength model given
// as a template parameter (J2Plasticity<Flow> or NoStrength) and copied by
// value into the kernels (METHOD.md 6.2, 6.3, 6.6).
//
// The two halves are separate so that a predictor-corrector can call them per
// stage (G13):
//   deviatoric_stress_rate: dS/dt (Jaumann, G6) from L and S;
//   apply_radial_return:    the J2 return (G7-G9) of a trial deviator, giving
//                           S, d_eps_p and dT (accumulate them in the corrector
//                           only);
// and update_deviatoric_stress does one forward-Euler step of both.
//
// Views: L (n, Geometry::gradient_components) as the MLS gradient writes it;
// S, S_trial, S_rate, S_out (n, Geometry::stress_components); eps_p, T, rho
// and the increments (n). Outputs may alias inputs of the same role (S_out =
// S_trial, eps_p_out = eps_p, T_out = T): each point reads before it writes.

#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/views.hpp>
#include <hullpoint/kernels/detail/stress_update_checks.hpp>
#include <hullpoint/kernels/materials/deviatoric_stress.hpp>
#include <hullpoint/kernels/materials/hypoelastic.hpp>
#include <hullpoint/kernels/materials/j2_plasticity.hpp>
#include <hullpoint/kernels/materials/radial_return.hpp>
#include <hullpoint/kernels/materials/velocity_gradient.hpp>

#include <cstddef>
#include <string>

namespace hullpoint {

// S_rate = 2G D' + W S - S W at every stress point.
template <class Geometry, class ExecSpace, class LView, class SView, class Strength, class RateView>
void deviatoric_stress_rate(const ExecSpace& space, const LView& L, const SView& S, const Strength& strength,
                            const RateView& S_rate) {
  ScopedRegion region("hullpoint::deviatoric_stress_rate");
  static_assert(is_geometry<Geometry>::value, "hullpoint: Geometry is Planar2D, Axisymmetric2D or Cartesian3D");
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, LView);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, SView);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, RateView);
  static_assert(LView::rank == 2 && SView::rank == 2 && RateView::rank == 2,
                "hullpoint: L, S and S_rate are rank-2 (n, components) Views");
  static_assert(detail::writable_view<RateView>(), "hullpoint: S_rate must be writable");
  const std::string what = "deviatoric_stress_rate";
  const std::size_t n = S.extent(0);
  detail::check_strength(strength, what);
  detail::check_stress_update_view(L, n, Geometry::gradient_components, what, "L");
  detail::check_stress_update_view(S, n, Geometry::stress_components, what, "S");
  detail::check_stress_update_view(S_rate, n, Geometry::stress_components, what, "S_rate");
  Kokkos::parallel_for(
      "hullpoint::deviatoric_stress_rate", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i) {
        const auto Li = load_velocity_gradient<Geometry>(L, i);
        const auto Si = load_stress<Geometry>(S, i);
        store_stress<Geometry>(S_rate, i, deviatoric_rate<Geometry>(Li, Si, strength));
      });
}

// Radial return of the trial deviators S_trial with the start-of-step eps_p
// and T: S_out, and where given (non-empty) d_eps_p_out and dT_out. L is
// read only by ReturnMapping::explicit_yield (its equivalent strain rate) and
// may be empty otherwise. dt is the step the trial rate was integrated over.
template <class Geometry, class ExecSpace, class STrialView, class EpsView, class TView, class RhoView, class LView,
          class Strength, class SOutView, class DEpsView, class DTView>
void apply_radial_return(const ExecSpace& space, const STrialView& S_trial, const EpsView& eps_p, const TView& T,
                         const RhoView& rho, const LView& L, double dt, const Strength& strength,
                         const SOutView& S_out, const DEpsView& d_eps_p_out, const DTView& dT_out) {
  ScopedRegion region("hullpoint::apply_radial_return");
  static_assert(is_geometry<Geometry>::value, "hullpoint: Geometry is Planar2D, Axisymmetric2D or Cartesian3D");
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, STrialView);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, EpsView);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, TView);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, RhoView);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, LView);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, SOutView);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, DEpsView);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, DTView);
  static_assert(STrialView::rank == 2 && SOutView::rank == 2 && LView::rank == 2,
                "hullpoint: S_trial, S_out and L are rank-2 (n, components) Views");
  static_assert(EpsView::rank == 1 && TView::rank == 1 && RhoView::rank == 1 && DEpsView::rank == 1 &&
                    DTView::rank == 1,
                "hullpoint: eps_p, T, rho, d_eps_p_out and dT_out are rank-1 Views");
  static_assert(detail::writable_view<SOutView>() && detail::writable_view<DEpsView>() &&
                    detail::writable_view<DTView>(),
                "hullpoint: S_out, d_eps_p_out and dT_out must be writable");
  const std::string what = "apply_radial_return";
  const std::size_t n = S_trial.extent(0);
  detail::check_time_step(dt, what);
  detail::check_strength(strength, what);
  detail::check_stress_update_view(S_trial, n, Geometry::stress_components, what, "S_trial");
  detail::check_stress_update_view(eps_p, n, 1, what, "eps_p");
  detail::check_stress_update_view(T, n, 1, what, "T");
  detail::check_stress_update_view(rho, n, 1, what, "rho");
  const bool use_L = detail::needs_velocity_gradient(strength);
  detail::check_stress_update_view(L, n, Geometry::gradient_components, what, "L", !use_L);
  detail::check_stress_update_view(S_out, n, Geometry::stress_components, what, "S_out");
  detail::check_stress_update_view(d_eps_p_out, n, 1, what, "d_eps_p_out", true);
  detail::check_stress_update_view(dT_out, n, 1, what, "dT_out", true);
  const bool write_d_eps = d_eps_p_out.extent(0) == n;
  const bool write_dT = dT_out.extent(0) == n;
  Kokkos::parallel_for(
      "hullpoint::apply_radial_return", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i) {
        const double rate = use_L ? equivalent_strain_rate(load_velocity_gradient<Geometry>(L, i)) : 0.0;
        const auto r = radial_return<Geometry>(load_stress<Geometry>(S_trial, i), eps_p(i), T(i), rho(i), dt, rate,
                                               strength);
        store_stress<Geometry>(S_out, i, r.S);
        if (write_d_eps) d_eps_p_out(i) = r.d_eps_p;
        if (write_dT) dT_out(i) = r.dT;
      });
}

// One forward-Euler step: S_trial = S + dt * rate(L, S), then the radial
// return; eps_p_out = eps_p + d_eps_p, T_out = T + dT.
template <class Geometry, class ExecSpace, class LView, class SView, class EpsView, class TView, class RhoView,
          class Strength, class SOutView, class EpsOutView, class TOutView>
void update_deviatoric_stress(const ExecSpace& space, const LView& L, const SView& S, const EpsView& eps_p,
                              const TView& T, const RhoView& rho, double dt, const Strength& strength,
                              const SOutView& S_out, const EpsOutView& eps_p_out, const TOutView& T_out) {
  ScopedRegion region("hullpoint::update_deviatoric_stress");
  static_assert(is_geometry<Geometry>::value, "hullpoint: Geometry is Planar2D, Axisymmetric2D or Cartesian3D");
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, LView);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, SView);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, EpsView);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, TView);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, RhoView);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, SOutView);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, EpsOutView);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, TOutView);
  static_assert(LView::rank == 2 && SView::rank == 2 && SOutView::rank == 2,
                "hullpoint: L, S and S_out are rank-2 (n, components) Views");
  static_assert(EpsView::rank == 1 && TView::rank == 1 && RhoView::rank == 1 && EpsOutView::rank == 1 &&
                    TOutView::rank == 1,
                "hullpoint: eps_p, T, rho, eps_p_out and T_out are rank-1 Views");
  static_assert(detail::writable_view<SOutView>() && detail::writable_view<EpsOutView>() &&
                    detail::writable_view<TOutView>(),
                "hullpoint: S_out, eps_p_out and T_out must be writable");
  const std::string what = "update_deviatoric_stress";
  const std::size_t n = S.extent(0);
  detail::check_time_step(dt, what);
  detail::check_strength(strength, what);
  detail::check_stress_update_view(L, n, Geometry::gradient_components, what, "L");
  detail::check_stress_update_view(S, n, Geometry::stress_components, what, "S");
  detail::check_stress_update_view(eps_p, n, 1, what, "eps_p");
  detail::check_stress_update_view(T, n, 1, what, "T");
  detail::check_stress_update_view(rho, n, 1, what, "rho");
  detail::check_stress_update_view(S_out, n, Geometry::stress_components, what, "S_out");
  detail::check_stress_update_view(eps_p_out, n, 1, what, "eps_p_out");
  detail::check_stress_update_view(T_out, n, 1, what, "T_out");
  Kokkos::parallel_for(
      "hullpoint::update_deviatoric_stress", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i) {
        const auto Li = load_velocity_gradient<Geometry>(L, i);
        auto Si = load_stress<Geometry>(S, i);
        const auto rate = deviatoric_rate<Geometry>(Li, Si, strength);
        for (int k = 0; k < Geometry::stress_components; ++k) Si.c[k] += dt * rate.c[k];
        const auto r = radial_return<Geometry>(Si, eps_p(i), T(i), rho(i), dt, equivalent_strain_rate(Li), strength);
        store_stress<Geometry>(S_out, i, r.S);
        eps_p_out(i) = eps_p(i) + r.d_eps_p;
        T_out(i) = T(i) + r.dT;
      });
}

}  // namespace hullpoint
