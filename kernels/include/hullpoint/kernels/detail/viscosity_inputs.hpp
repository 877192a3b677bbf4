#pragma once
// Host-side checks shared by the viscosity entry points: parameters, and
// every View's extents against the stress and velocity point counts, with a
// message that names the argument.

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/format_number.hpp>
#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/core/views.hpp>
#include <hullpoint/kernels/detail/q2_limiter.hpp>
#include <hullpoint/kernels/viscosity_params.hpp>

#include <cmath>
#include <string>
#include <type_traits>

namespace hullpoint::detail {

template <class View>
void require_extents(const View& v, std::size_t n0, std::size_t n1, const std::string& what, const char* name) {
  if (v.extent(0) != n0 || (View::rank > 1 && v.extent(1) != n1))
    throw Error(what + ": " + name + " is (" + std::to_string(v.extent(0)) +
                (View::rank > 1 ? ", " + std::to_string(v.extent(1)) : std::string()) + "), expected (" +
                std::to_string(n0) + (View::rank > 1 ? ", " + std::to_string(n1) : std::string()) + ")");
}

// Stress-point and velocity-point positions and velocities, and the
// stress -> velocity list (one row per stress point; its indices are trusted
// to lie in [0, n_v), as the neighbour kernels write them).
template <int Dim, class SX, class SU, class VX, class VU, class Mem>
void check_point_sets(const SX& stress_x, const SU& stress_u, const VX& vel_x, const VU& vel_u,
                      const NeighborList<Mem>& stress_to_vel, const std::string& what) {
  static_assert(SX::rank == 2 && SU::rank == 2 && VX::rank == 2 && VU::rank == 2,
                "hullpoint: positions and velocities are rank-2 (n, dim) Views");
  const std::size_t ns = stress_x.extent(0), nv = vel_x.extent(0);
  require_extents(stress_x, ns, Dim, what, "stress_x");
  require_extents(stress_u, ns, Dim, what, "stress_u");
  require_extents(vel_x, nv, Dim, what, "vel_x");
  require_extents(vel_u, nv, Dim, what, "vel_u");
  if (static_cast<std::size_t>(stress_to_vel.size()) != ns)
    throw Error(what + ": stress_to_vel has " + std::to_string(stress_to_vel.size()) + " rows, expected " +
                std::to_string(ns) + " (one per stress point)");
}

inline void check_viscosity_params(const ViscosityParams& p, const std::string& what) {
  auto bad = [&](const char* name, double v) {
    return Error(what + ": ViscosityParams::" + name + " = " + format_number(v) + " must be finite and >= 0");
  };
  if (!(std::isfinite(p.a1) && p.a1 >= 0.0)) throw bad("a1", p.a1);
  if (!(std::isfinite(p.a2) && p.a2 >= 0.0)) throw bad("a2", p.a2);
  if (!(std::isfinite(p.switch_tolerance) && p.switch_tolerance >= 0.0))
    throw bad("switch_tolerance", p.switch_tolerance);
  if (!(std::isfinite(p.velocity_floor) && p.velocity_floor >= 0.0)) throw bad("velocity_floor", p.velocity_floor);
}

template <class Geometry, class ExecSpace, class SX, class SU, class Rho, class C, class VX, class VU, class Mem,
          class QOut>
void check_tensor_viscosity_args(const SX& stress_x, const SU& stress_u, const Rho& rho, const C& sound_speed,
                                 const VX& vel_x, const VU& vel_u, const NeighborList<Mem>& stress_to_vel,
                                 const ViscosityParams& params, const QOut& Q, int q_components,
                                 const std::string& what) {
  static_assert(is_geometry<Geometry>::value, "hullpoint: Geometry is Planar2D, Axisymmetric2D or Cartesian3D");
  using Offsets = Kokkos::View<int*, Mem>;
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, SX);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, SU);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, Rho);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, C);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, VX);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, VU);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, Offsets);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, QOut);
  static_assert(Rho::rank == 1 && C::rank == 1, "hullpoint: rho and sound_speed are rank-1 Views");
  static_assert(QOut::rank == 2, "hullpoint: Q is a rank-2 (n_s, components) View");
  static_assert(!std::is_const<typename QOut::value_type>::value, "hullpoint: Q must be writable");
  check_viscosity_params(params, what);
  check_point_sets<Geometry::dim>(stress_x, stress_u, vel_x, vel_u, stress_to_vel, what);
  const std::size_t ns = stress_x.extent(0);
  require_extents(rho, ns, 1, what, "rho");
  require_extents(sound_speed, ns, 1, what, "sound_speed");
  require_extents(Q, ns, static_cast<std::size_t>(q_components), what, "Q");
}

// The limiters' gradients, when ViscosityParams::q2_limiter or q1_limiter
// asks for them.
template <class Geometry, class Mem>
void check_limiter_args(const Q2LimiterGradients<Mem>& g, std::size_t ns, std::size_t nv,
                        const ViscosityParams& params, const std::string& what) {
  if (!params.q2_limiter && !params.q1_limiter) return;
  if (params.q2_limiter && params.q2 != Q2Form::normalized)
    throw Error(what + ": ViscosityParams::q2_limiter needs Q2Form::normalized (V2)");
  const std::string which = params.q2_limiter ? "q2_limiter" : "q1_limiter";
  if (!g.stress.data() || !g.velocity.data())
    throw Error(what + ": ViscosityParams::" + which +
                " needs the stress- and velocity-point gradients (the Q2LimiterGradients overload)");
  const auto nc = static_cast<std::size_t>(Geometry::gradient_components);
  require_extents(g.stress, ns, nc, what, "Q2LimiterGradients::stress");
  require_extents(g.velocity, nv, nc, what, "Q2LimiterGradients::velocity");
}

}  // namespace hullpoint::detail
