#pragma once
// Viscous time-step limit (METHOD 5.6, (V9) with the kinematic cap):
//
//   dt = min_i min( CFL ell_i / (c_i + 2 a1 c_i + a2 mu_i),  0.5 ell_i / max_j |u_ij| )
//
//   ell_i  the minimum distance between two neighbours of stress point i,
//          taken literally: min over neighbour pairs (j, k) of |x_j - x_k|
//          (Delta x in 1-D, Delta on the 2-D staggered square and on the 3-D
//          body-centred cube, as METHOD states; 2 min_j |x_ij| would give
//          sqrt(2) Delta and sqrt(3) Delta instead)
//   mu_i   max |u_ij| over the pairs the Q2 switch calls approaching
//   u_ij   u_v - u_s, as in tensor_viscosity
//
// The kinematic term is per stress point (ell_i over the same point's largest
// |u_ij|) and carries no CFL factor, as METHOD writes it; it is what limits
// cold gas (c = 0). A stress point with fewer than two neighbours, or where
// both denominators vanish, sets no limit; with none at all the result is
// unlimited_time_step (never NaN or infinity). Coincident neighbours give
// ell_i = 0 and so dt = 0: the caller's sign of degenerate neighbours.
// In rz the signal term's ell_i is shortened for the hoop rate u_r / r
// (detail::hoop_limited_length): to ell_i / 2 on the axis, by under 1 %
// beyond r = 3.6 ell_i, a departure from METHOD's (V9) that keeps the
// near-axis modes of an undamped solid stable at CFL 0.8.
// For solids pass the longitudinal c_L = sqrt(c_B^2 + 4G/(3 rho)) as
// sound_speed. The growth cap (x1.1 per step) belongs to the integrator.
// The a2 mu term is calibrated for (V2)/Variant B; for Variant C (twice the
// 1-D response) pass a smaller cfl.

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/format_number.hpp>
#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/core/views.hpp>
#include <hullpoint/kernels/detail/state_checks.hpp>
#include <hullpoint/kernels/detail/viscosity_inputs.hpp>
#include <hullpoint/kernels/detail/viscous_time_step_impl.hpp>
#include <hullpoint/kernels/viscosity_params.hpp>

#include <cmath>
#include <string>

namespace hullpoint {

template <class Geometry, class ExecSpace, class SX, class SU, class C, class VX, class VU, class Mem>
double viscous_time_step(const ExecSpace& space, const SX& stress_x, const SU& stress_u, const C& sound_speed,
                         const VX& vel_x, const VU& vel_u, const NeighborList<Mem>& stress_to_vel,
                         const ViscosityParams& params, double cfl) {
  ScopedRegion region("hullpoint::viscous_time_step");
  static_assert(is_geometry<Geometry>::value, "hullpoint: Geometry is Planar2D, Axisymmetric2D or Cartesian3D");
  using Offsets = Kokkos::View<int*, Mem>;
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, SX);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, SU);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, C);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, VX);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, VU);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, Offsets);
  static_assert(C::rank == 1, "hullpoint: sound_speed is a rank-1 View");
  const std::string what = "viscous_time_step";
  detail::check_viscosity_params(params, what);
  if (!(std::isfinite(cfl) && cfl > 0.0)) throw Error(what + ": cfl = " + format_number(cfl) + " must be finite and > 0");
  detail::check_point_sets<Geometry::dim>(stress_x, stress_u, vel_x, vel_u, stress_to_vel, what);
  const int ns = static_cast<int>(stress_x.extent(0));
  detail::require_extents(sound_speed, static_cast<std::size_t>(ns), 1, what, "sound_speed");
  const double tol = params.switch_tolerance;
  return detail::least_limit(space, ns,
                             detail::ViscousTimeStepKernel<Geometry, SX, SU, C, VX, VU, Mem>{
                                 stress_x, stress_u, sound_speed, vel_x, vel_u, stress_to_vel, params.a1, params.a2,
                                 tol * tol, cfl},
                             unlimited_time_step);
}

}  // namespace hullpoint
