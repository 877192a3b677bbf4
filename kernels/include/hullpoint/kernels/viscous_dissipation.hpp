#pragma once
// Viscous dissipation rate per stress point, out_i = -Q_i : D_i with
// D = sym(L) (energy per volume per time, Mbar/us); internal energy receives
// -Q:D / rho (METHOD 5.4). Not clipped: Q2 can give -Q:D < 0 where rotation
// and compression mix, or in pure strain (METHOD 5.4); report it.
//
// Q is either packed symmetric (n_s, Geometry::stress_components), as
// tensor_viscosity writes it, or full (n_s, Geometry::gradient_components),
// as tensor_viscosity_full writes it (then only sym(Q) does work on D); the
// two widths differ in every geometry, so Q.extent(1) tells which.
// L is (n_s, Geometry::gradient_components) as the MLS kernels write it:
// L_ab = du_a/dx_b at a * dim + b, in rz the hoop rate u_r / r in column 4.

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/views.hpp>
#include <hullpoint/kernels/detail/viscosity_inputs.hpp>
#include <hullpoint/kernels/detail/viscous_dissipation_impl.hpp>

#include <string>
#include <type_traits>

namespace hullpoint {

template <class Geometry, class ExecSpace, class QView, class LView, class Out>
void viscous_dissipation(const ExecSpace& space, const QView& Q, const LView& L, const Out& out) {
  ScopedRegion region("hullpoint::viscous_dissipation");
  static_assert(is_geometry<Geometry>::value, "hullpoint: Geometry is Planar2D, Axisymmetric2D or Cartesian3D");
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, QView);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, LView);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, Out);
  static_assert(QView::rank == 2 && LView::rank == 2 && Out::rank == 1,
                "hullpoint: Q and L are rank-2 Views, out is rank-1");
  static_assert(!std::is_const<typename Out::value_type>::value, "hullpoint: out must be writable");
  static_assert(Geometry::stress_components != Geometry::gradient_components, "packed and full Q must differ");
  const std::string what = "viscous_dissipation";
  const std::size_t ns = Q.extent(0);
  const bool full = Q.extent(1) == static_cast<std::size_t>(Geometry::gradient_components);
  if (!full && Q.extent(1) != static_cast<std::size_t>(Geometry::stress_components))
    throw Error(what + ": Q has " + std::to_string(Q.extent(1)) + " columns, expected " +
                std::to_string(Geometry::stress_components) + " (packed) or " +
                std::to_string(Geometry::gradient_components) + " (full) for " + Geometry::name);
  detail::require_extents(L, ns, Geometry::gradient_components, what, "L");
  detail::require_extents(out, ns, 1, what, "out");
  const Kokkos::RangePolicy<ExecSpace> policy(space, 0, static_cast<int>(ns));
  if (full)
    Kokkos::parallel_for("hullpoint::viscous_dissipation", policy,
                         detail::ViscousDissipationKernel<Geometry, true, QView, LView, Out>{Q, L, out});
  else
    Kokkos::parallel_for("hullpoint::viscous_dissipation", policy,
                         detail::ViscousDissipationKernel<Geometry, false, QView, LView, Out>{Q, L, out});
}

}  // namespace hullpoint
