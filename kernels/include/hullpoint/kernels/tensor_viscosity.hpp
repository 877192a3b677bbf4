#pragma once
// Tensor artificial viscosity Q = Q1 + Q2 at stress points over their
// velocity neighbours (METHOD.md 5.2, 5.3, 5.7), positive in compression and
// entering the momentum and energy equations as sigma - Q.
//
//   x_ij = x_v - x_s,  u_ij = u_v - u_s   (u_s: the stress point's
//                                          interpolated velocity, METHOD 4.3)
//   Q2 (V2 / Variant B / Variant C, ViscosityParams::q2), over pairs with
//      x_ij . u_ij < -eps_s |x_ij| |u_ij|
//   Q1 = -a1 rho c sum_j n_ij (x) u_ij  (V4, literal) or its symmetric part
//      (V5, the default), over every neighbour, no switch, no normalisation
//   rz: Q is built from in-plane vectors, Q_tt = 0, unless hoop_q1 adds
//      Q1_tt = -a1 rho c g u_r / r with g = tr(G) / 2 and hoop_q2 adds
//      Q2_tt = a2 rho h^2 (u_r / r)^2 in hoop compression (h^2 = mean |x|^2 / 2),
//      g at most r and h^2 at most r^2, but not below the smallest principal
//      values of G and of the mean x x^T (the radial ones beside the axis);
//      with either on, points on the axis (r <= 0) take Q_tt = Q_rr.
//
// Pairs with x_ij = 0 (coincident points) contribute nothing. A stress point
// with no neighbours gets Q = 0.
//
// Also here (their own headers): viscous_dissipation (-Q:D per stress point)
// and viscous_time_step (the (V9) limit with the kinematic cap).

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/core/views.hpp>
#include <hullpoint/kernels/detail/tensor_viscosity_impl.hpp>
#include <hullpoint/kernels/detail/viscosity_inputs.hpp>
#include <hullpoint/kernels/viscosity_params.hpp>
#include <hullpoint/kernels/viscous_dissipation.hpp>
#include <hullpoint/kernels/viscous_time_step.hpp>

#include <string>
#include <type_traits>

namespace hullpoint {

namespace detail {

// Both entry points: the argument checks, then the launch of the chosen forms.
template <class Geometry, bool Full, class ExecSpace, class SX, class SU, class Rho, class C, class VX, class VU,
          class Mem, class QOut>
void checked_tensor_viscosity(const std::string& what, const ExecSpace& space, const SX& stress_x,
                              const SU& stress_u, const Rho& rho, const C& sound_speed, const VX& vel_x,
                              const VU& vel_u, const NeighborList<Mem>& stress_to_vel, const ViscosityParams& params,
                              const Q2LimiterGradients<Mem>& gradients, const QOut& Q) {
  check_tensor_viscosity_args<Geometry, ExecSpace>(
      stress_x, stress_u, rho, sound_speed, vel_x, vel_u, stress_to_vel, params, Q,
      Full ? Geometry::gradient_components : Geometry::stress_components, what);
  check_limiter_args<Geometry>(gradients, stress_x.extent(0), vel_x.extent(0), params, what);
  if (!Full && params.q1 == Q1Form::literal)
    throw Error(what + ": Q1Form::literal is not symmetric and has no packed form; call tensor_viscosity_full");
  dispatch_tensor_viscosity<Geometry, Full>(params.q2, params.q1, space, stress_x, stress_u, rho, sound_speed, vel_x,
                                            vel_u, stress_to_vel, ViscosityCoefficients::from(params),
                                            Q2Limiter<Geometry::dim, Mem>{gradients}, Q);
}

}  // namespace detail

// Packed symmetric Q, (n_s, Geometry::stress_components) in the Voigt order
// of geometry.hpp: xx, yy, xy | rr, zz, rz, tt | xx, yy, zz, yz, xz, xy.
// Throws hullpoint::Error for params.q1 == Q1Form::literal, which is not
// symmetric: use tensor_viscosity_full for it. With params.q2_limiter or
// params.q1_limiter, pass the gradients at both ends of the pairs
// (Q2LimiterGradients overload).
template <class Geometry, class ExecSpace, class SX, class SU, class Rho, class C, class VX, class VU, class Mem,
          class QOut>
void tensor_viscosity(const ExecSpace& space, const SX& stress_x, const SU& stress_u, const Rho& rho,
                      const C& sound_speed, const VX& vel_x, const VU& vel_u, const NeighborList<Mem>& stress_to_vel,
                      const ViscosityParams& params, const Q2LimiterGradients<Mem>& gradients, const QOut& Q) {
  ScopedRegion region("hullpoint::tensor_viscosity");
  detail::checked_tensor_viscosity<Geometry, false>("tensor_viscosity", space, stress_x, stress_u, rho, sound_speed,
                                                    vel_x, vel_u, stress_to_vel, params, gradients, Q);
}

template <class Geometry, class ExecSpace, class SX, class SU, class Rho, class C, class VX, class VU, class Mem,
          class QOut>
void tensor_viscosity(const ExecSpace& space, const SX& stress_x, const SU& stress_u, const Rho& rho,
                      const C& sound_speed, const VX& vel_x, const VU& vel_u, const NeighborList<Mem>& stress_to_vel,
                      const ViscosityParams& params, const QOut& Q) {
  tensor_viscosity<Geometry>(space, stress_x, stress_u, rho, sound_speed, vel_x, vel_u, stress_to_vel, params,
                             Q2LimiterGradients<Mem>{}, Q);
}

// Full Q, (n_s, Geometry::gradient_components): Q_ab at a * dim + b (the
// layout of the MLS velocity gradient L), in rz Q_tt in column 4. Any Q1Form;
// with Q1Form::literal the antisymmetric part is -a1 rho c skew(G L^T).
template <class Geometry, class ExecSpace, class SX, class SU, class Rho, class C, class VX, class VU, class Mem,
          class QOut>
void tensor_viscosity_full(const ExecSpace& space, const SX& stress_x, const SU& stress_u, const Rho& rho,
                           const C& sound_speed, const VX& vel_x, const VU& vel_u,
                           const NeighborList<Mem>& stress_to_vel, const ViscosityParams& params,
                           const Q2LimiterGradients<Mem>& gradients, const QOut& Q) {
  ScopedRegion region("hullpoint::tensor_viscosity_full");
  detail::checked_tensor_viscosity<Geometry, true>("tensor_viscosity_full", space, stress_x, stress_u, rho,
                                                   sound_speed, vel_x, vel_u, stress_to_vel, params, gradients, Q);
}

template <class Geometry, class ExecSpace, class SX, class SU, class Rho, class C, class VX, class VU, class Mem,
          class QOut>
void tensor_viscosity_full(const ExecSpace& space, const SX& stress_x, const SU& stress_u, const Rho& rho,
                           const C& sound_speed, const VX& vel_x, const VU& vel_u,
                           const NeighborList<Mem>& stress_to_vel, const ViscosityParams& params, const QOut& Q) {
  tensor_viscosity_full<Geometry>(space, stress_x, stress_u, rho, sound_speed, vel_x, vel_u, stress_to_vel, params,
                                  Q2LimiterGradients<Mem>{}, Q);
}

// Velocity-point gradients for the limiter: row j of L_v is the mean of L_s
// over the stress neighbours of velocity point j (vel_to_stress), 0 for a
// point without any. Both (n, Geometry::gradient_components).
template <class Geometry, class ExecSpace, class Mem, class LS, class LV>
void mean_stress_gradient(const ExecSpace& space, const NeighborList<Mem>& vel_to_stress, const LS& L_s,
                          const LV& L_v) {
  ScopedRegion region("hullpoint::mean_stress_gradient");
  const std::string what = "mean_stress_gradient";
  const int ncomp = Geometry::gradient_components;
  detail::require_extents(L_s, L_s.extent(0), ncomp, what, "L_s");
  detail::require_extents(L_v, static_cast<std::size_t>(vel_to_stress.size()), ncomp, what, "L_v");
  Kokkos::parallel_for(
      "hullpoint::mean_stress_gradient", Kokkos::RangePolicy<ExecSpace>(space, 0, vel_to_stress.size()),
      KOKKOS_LAMBDA(int j) {
        const int begin = vel_to_stress.offsets(j), end = vel_to_stress.offsets(j + 1);
        const double inv_n = end > begin ? 1.0 / (end - begin) : 0.0;
        for (int k = 0; k < ncomp; ++k) {
          double sum = 0.0;
          for (int p = begin; p < end; ++p) sum += L_s(vel_to_stress.indices(p), k);
          L_v(j, k) = sum * inv_n;
        }
      });
}

}  // namespace hullpoint
