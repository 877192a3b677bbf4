#pragma once
// MLS stress divergence and interpolation at velocity points from their
// stress-point neighbours (METHOD.md 4.1, 4.3, 4.6): the unconstrained linear
// fit in centred form, since nothing is known at the velocity point itself.
// Status bits as in mls_gradient.hpp; the fit needs dim + 1 affinely
// independent usable neighbours. A target whose neighbours all coincide with
// it takes their mean as its intercept (METHOD.md 2.8), with a zero gradient.
// Outputs never hold NaN.

#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/core/views.hpp>
#include <hullpoint/kernels/detail/mls_arguments.hpp>
#include <hullpoint/kernels/detail/mls_divergence_impl.hpp>
#include <hullpoint/kernels/mls_weights.hpp>

#include <type_traits>

namespace hullpoint {

// Divergence of a packed symmetric stress field (pass sigma - Q, METHOD.md
// 4.1) at velocity points, (M4)-(M5). For Axisymmetric2D the hoop terms of
// (M13) use the MLS intercepts (M6) of sigma at x_v; within
// coincident_tolerance * (largest neighbour distance) of the axis they take
// the limits (sigma_rr - sigma_tt)/r -> d_r(sigma_rr - sigma_tt) and
// sigma_rz/r -> d_r sigma_rz.
//   vel_x (n_v, dim); stress_x (n_s, dim);
//   stress (n_s, Geometry::stress_components), packed in Voigt order;
//   vel_to_stress: n_v lists of stress-point indices; div_out (n_v, dim).
template <class Geometry, class ExecSpace, class VX, class SX, class SF, class Mem, class DivOut, class StatusOut>
void mls_stress_divergence(const ExecSpace& space, const VX& vel_x, const SX& stress_x, const SF& stress,
                           const NeighborList<Mem>& vel_to_stress, const MlsParams& params, const DivOut& div_out,
                           const StatusOut& status) {
  static_assert(is_geometry<Geometry>::value, "hullpoint: Geometry must be Planar2D, Axisymmetric2D or Cartesian3D");
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, VX);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, SX);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, SF);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, decltype(vel_to_stress.offsets));
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, DivOut);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, StatusOut);
  ScopedRegion region("hullpoint::mls_stress_divergence");
  constexpr const char* fn = "mls_stress_divergence";
  constexpr int D = Geometry::dim;
  const std::size_t n_v = vel_x.extent(0), n_s = stress_x.extent(0);
  detail::require_shape(vel_x, n_v, D, fn, "vel_x");
  detail::require_shape(stress_x, n_s, D, fn, "stress_x");
  detail::require_shape(stress, n_s, Geometry::stress_components, fn, "stress");
  detail::require_list(vel_to_stress, n_v, fn, "vel_to_stress");
  detail::require_shape(div_out, n_v, D, fn, "div_out");
  detail::require_shape(status, n_v, -1, fn, "status");
  using Kernel = detail::StressDivergenceKernel<Geometry, VX, SX, SF, decltype(vel_to_stress.offsets),
                                                decltype(vel_to_stress.indices), DivOut, StatusOut>;
  Kokkos::parallel_for("hullpoint::mls_stress_divergence",
                       Kokkos::RangePolicy<ExecSpace>(space, 0, static_cast<int>(n_v)),
                       Kernel{vel_x, stress_x, stress, vel_to_stress.offsets, vel_to_stress.indices, params, div_out,
                              status});
}

// Intercepts (M6) at velocity points of any stress-point fields (density,
// stress, ...): fields (n_s, k) -> values_out (n_v, k), k >= 0. The same fit
// as the divergence, so Axisymmetric2D needs nothing special here.
template <class Geometry, class ExecSpace, class VX, class SX, class SF, class Mem, class VOut, class StatusOut>
void mls_interpolate(const ExecSpace& space, const VX& vel_x, const SX& stress_x, const SF& fields,
                     const NeighborList<Mem>& vel_to_stress, const MlsParams& params, const VOut& values_out,
                     const StatusOut& status) {
  static_assert(is_geometry<Geometry>::value, "hullpoint: Geometry must be Planar2D, Axisymmetric2D or Cartesian3D");
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, VX);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, SX);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, SF);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, decltype(vel_to_stress.offsets));
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, VOut);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, StatusOut);
  static_assert(std::decay_t<SF>::rank == 2 && std::decay_t<VOut>::rank == 2,
                "hullpoint: mls_interpolate takes (n, k) fields and values");
  ScopedRegion region("hullpoint::mls_interpolate");
  constexpr const char* fn = "mls_interpolate";
  constexpr int D = Geometry::dim;
  const std::size_t n_v = vel_x.extent(0), n_s = stress_x.extent(0);
  const long nf = static_cast<long>(fields.extent(1));
  detail::require_shape(vel_x, n_v, D, fn, "vel_x");
  detail::require_shape(stress_x, n_s, D, fn, "stress_x");
  detail::require_shape(fields, n_s, nf, fn, "fields");
  detail::require_list(vel_to_stress, n_v, fn, "vel_to_stress");
  detail::require_shape(values_out, n_v, nf, fn, "values_out");
  detail::require_shape(status, n_v, -1, fn, "status");
  using Kernel = detail::InterpolateKernel<D, VX, SX, SF, decltype(vel_to_stress.offsets),
                                           decltype(vel_to_stress.indices), VOut, StatusOut>;
  Kokkos::parallel_for("hullpoint::mls_interpolate", Kokkos::RangePolicy<ExecSpace>(space, 0, static_cast<int>(n_v)),
                       Kernel{vel_x, stress_x, fields, vel_to_stress.offsets, vel_to_stress.indices, params, values_out,
                              status});
}

}  // namespace hullpoint
