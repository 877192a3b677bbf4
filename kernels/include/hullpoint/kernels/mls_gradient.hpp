#pragma once
// MLS velocity gradients (METHOD.md 4.2, 4.3, 4.6). Geometry is one of
// Planar2D, Axisymmetric2D, Cartesian3D; L is written as
// L(i, a * dim + b) = du_a/dx_b, and for Axisymmetric2D L(i, 4) = u_r / r
// (the hoop rate D_tt), with the on-axis limit L_rr (M12) where
// |r| <= coincident_tolerance * (largest neighbour distance).
//
// Every call overwrites status(i) with neighbor_status bits:
//   too_few     fewer usable neighbours than the fit needs (dim for a fit
//               through the own value, dim + 1 for an unconstrained one)
//   degenerate  a coincident neighbour was excluded (METHOD.md 2.8), or the
//               fit matrix has rank < dim or condition > max_condition: the
//               pseudo-inverse then zeroes the unresolved directions (2.6)
//   not_finite  NaN/Inf in the inputs or results, or a neighbour index out of
//               range: the particle's outputs are zero
// Outputs never hold NaN.

#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/core/views.hpp>
#include <hullpoint/kernels/detail/mls_arguments.hpp>
#include <hullpoint/kernels/detail/mls_gradient_impl.hpp>
#include <hullpoint/kernels/mls_weights.hpp>

#include <type_traits>

namespace hullpoint {

// L on stress points from their velocity-point neighbours and the stress
// point's own velocity: the fit through (x_s, u_s), (M7)-(M9).
//   stress_x, stress_u (n_s, dim); vel_x, vel_u (n_v, dim);
//   stress_to_vel: n_s lists of velocity-point indices;
//   L (n_s, Geometry::gradient_components); status (n_s) uint32.
template <class Geometry, class ExecSpace, class SX, class SU, class VX, class VU, class Mem, class LOut,
          class StatusOut>
void mls_velocity_gradient(const ExecSpace& space, const SX& stress_x, const SU& stress_u, const VX& vel_x,
                           const VU& vel_u, const NeighborList<Mem>& stress_to_vel, const MlsParams& params,
                           const LOut& L, const StatusOut& status) {
  static_assert(is_geometry<Geometry>::value, "hullpoint: Geometry must be Planar2D, Axisymmetric2D or Cartesian3D");
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, SX);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, SU);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, VX);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, VU);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, decltype(stress_to_vel.offsets));
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, LOut);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, StatusOut);
  ScopedRegion region("hullpoint::mls_velocity_gradient");
  constexpr const char* fn = "mls_velocity_gradient";
  constexpr int D = Geometry::dim;
  const std::size_t n_s = stress_x.extent(0), n_v = vel_x.extent(0);
  detail::require_shape(stress_x, n_s, D, fn, "stress_x");
  detail::require_shape(stress_u, n_s, D, fn, "stress_u");
  detail::require_shape(vel_x, n_v, D, fn, "vel_x");
  detail::require_shape(vel_u, n_v, D, fn, "vel_u");
  detail::require_list(stress_to_vel, n_s, fn, "stress_to_vel");
  detail::require_shape(L, n_s, Geometry::gradient_components, fn, "L");
  detail::require_shape(status, n_s, -1, fn, "status");
  using Kernel = detail::VelocityGradientKernel<Geometry, true, SX, SU, VX, VU, decltype(stress_to_vel.offsets),
                                                decltype(stress_to_vel.indices), LOut, StatusOut>;
  Kokkos::parallel_for("hullpoint::mls_velocity_gradient",
                       Kokkos::RangePolicy<ExecSpace>(space, 0, static_cast<int>(n_s)),
                       Kernel{stress_x, stress_u, vel_x, vel_u, stress_to_vel.offsets, stress_to_vel.indices, params, L,
                              status, false});
}

// Stress-point velocity u_s as the intercept of the unconstrained linear fit
// of the neighbours' velocities (M10). u_out (n_s, dim).
template <class Geometry, class ExecSpace, class SX, class VX, class VU, class Mem, class UOut, class StatusOut>
void mls_stress_point_velocity(const ExecSpace& space, const SX& stress_x, const VX& vel_x, const VU& vel_u,
                               const NeighborList<Mem>& stress_to_vel, const MlsParams& params, const UOut& u_out,
                               const StatusOut& status) {
  static_assert(is_geometry<Geometry>::value, "hullpoint: Geometry must be Planar2D, Axisymmetric2D or Cartesian3D");
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, SX);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, VX);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, VU);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, decltype(stress_to_vel.offsets));
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, UOut);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, StatusOut);
  ScopedRegion region("hullpoint::mls_stress_point_velocity");
  constexpr const char* fn = "mls_stress_point_velocity";
  constexpr int D = Geometry::dim;
  const std::size_t n_s = stress_x.extent(0), n_v = vel_x.extent(0);
  detail::require_shape(stress_x, n_s, D, fn, "stress_x");
  detail::require_shape(vel_x, n_v, D, fn, "vel_x");
  detail::require_shape(vel_u, n_v, D, fn, "vel_u");
  detail::require_list(stress_to_vel, n_s, fn, "stress_to_vel");
  detail::require_shape(u_out, n_s, D, fn, "u_out");
  detail::require_shape(status, n_s, -1, fn, "status");
  using Kernel = detail::InterceptVelocityKernel<Geometry, SX, VX, VU, decltype(stress_to_vel.offsets),
                                                 decltype(stress_to_vel.indices), UOut, StatusOut>;
  Kokkos::parallel_for("hullpoint::mls_stress_point_velocity",
                       Kokkos::RangePolicy<ExecSpace>(space, 0, static_cast<int>(n_s)),
                       Kernel{stress_x, vel_x, vel_u, stress_to_vel.offsets, stress_to_vel.indices, params, u_out,
                              status});
}

// Which fit the collocated gradient uses.
enum class MlsCollocatedFit {
  constrained,  // through the particle's own value (M7-M9): needs dim usable neighbours
  centred       // unconstrained fit of the neighbours alone (M4-M5), the own value unused: dim + 1
};

// Collocation variant: one particle set carries x and u; the neighbours come
// from the same set (the particle itself is skipped if listed). With the
// constrained fit this is the standard least-squares gradient on u_j - u_i;
// the centred fit is what the dual scheme does at velocity points, and
// differs from it where u_i is not the fitted value (e.g. boundary data).
// For Axisymmetric2D the hoop rate always uses the particle's own u_r.
//   x, u (n, dim); neighbors: n lists into the same set; L (n, gradient_components).
template <class Geometry, class ExecSpace, class X, class U, class Mem, class LOut, class StatusOut>
void mls_gradient_collocated(const ExecSpace& space, const X& x, const U& u, const NeighborList<Mem>& neighbors,
                             const MlsParams& params, const LOut& L, const StatusOut& status,
                             MlsCollocatedFit fit = MlsCollocatedFit::constrained) {
  static_assert(is_geometry<Geometry>::value, "hullpoint: Geometry must be Planar2D, Axisymmetric2D or Cartesian3D");
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, X);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, U);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, decltype(neighbors.offsets));
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, LOut);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, StatusOut);
  ScopedRegion region("hullpoint::mls_gradient_collocated");
  constexpr const char* fn = "mls_gradient_collocated";
  constexpr int D = Geometry::dim;
  const std::size_t n = x.extent(0);
  detail::require_shape(x, n, D, fn, "x");
  detail::require_shape(u, n, D, fn, "u");
  detail::require_list(neighbors, n, fn, "neighbors");
  detail::require_shape(L, n, Geometry::gradient_components, fn, "L");
  detail::require_shape(status, n, -1, fn, "status");
  using Offsets = decltype(neighbors.offsets);
  using Indices = decltype(neighbors.indices);
  const Kokkos::RangePolicy<ExecSpace> policy(space, 0, static_cast<int>(n));
  if (fit == MlsCollocatedFit::constrained) {
    using Kernel = detail::VelocityGradientKernel<Geometry, true, X, U, X, U, Offsets, Indices, LOut, StatusOut>;
    Kokkos::parallel_for("hullpoint::mls_gradient_collocated::constrained", policy,
                         Kernel{x, u, x, u, neighbors.offsets, neighbors.indices, params, L, status, true});
  } else {
    using Kernel = detail::VelocityGradientKernel<Geometry, false, X, U, X, U, Offsets, Indices, LOut, StatusOut>;
    Kokkos::parallel_for("hullpoint::mls_gradient_collocated::centred", policy,
                         Kernel{x, u, x, u, neighbors.offsets, neighbors.indices, params, L, status, true});
  }
}

}  // namespace hullpoint
