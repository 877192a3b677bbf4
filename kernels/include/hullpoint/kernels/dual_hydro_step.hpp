#pragma once
// One time step of the dual-particle Lagrangian scheme: the two-step
// predictor-corrector (G13) with neighbors refreshed once at its start, the
// time step (V9) with a growth cap, and the rate evaluation in the order of
// METHOD.md 6.6:
//   1. u_s: MLS intercept (M10), u_a = 0 on symmetry planes; stress points
//      on a plane fit over their neighbours and the neighbours' mirror
//      images (METHOD 2.5, detail/symmetry_mirrors.hpp), here and in 2., 4.
//      and the time step
//   2. L_s: MLS gradient through u_s (M8)
//   3. p, c: equation of state (longitudinal c for solids)
//   4. Q: tensor viscosity (V2, V5), with the bulk c
//   5. Sigma = sigma - Q with the symmetry and free-surface conditions
//   6. velocity points: rho_v (M6) and the divergence of Sigma (M5, M13),
//      plus the hourglass damping from the residuals of the fits of 1.-2.
//      (HourglassParams, detail/hourglass_damping.hpp), whose work heats
//      the stress points in 7.
//   7. stress-point rates (G2, G4, G6)
// The stepper owns its workspace; a failed step throws hullpoint::Error
// naming the step, the particle and the quantity, and leaves the state of
// the last good step untouched. A step fails on a non-finite field or fit,
// a density that is not positive, a point that crossed a symmetry plane of
// params.symmetry_planes (detail/state_checks.hpp), a time step below
// params.dt_floor (naming the stress point that sets it), or a neighbour
// selection that overflows its candidate capacity.

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/kernels/detail/compatible_stress_force.hpp>
#include <hullpoint/kernels/detail/dual_hydro_rates.hpp>
#include <hullpoint/kernels/detail/hourglass_damping.hpp>
#include <hullpoint/kernels/detail/state_checks.hpp>
#include <hullpoint/kernels/detail/symmetry_mirrors.hpp>
#include <hullpoint/kernels/dual_hydro.hpp>
#include <hullpoint/kernels/dual_neighbors.hpp>
#include <hullpoint/kernels/materials/radial_return.hpp>
#include <hullpoint/kernels/mls_divergence.hpp>
#include <hullpoint/kernels/mls_gradient.hpp>
#include <hullpoint/kernels/tensor_viscosity.hpp>
#include <hullpoint/kernels/viscous_time_step.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>

namespace hullpoint {

// Time derivatives of the evolved fields at one stage.
template <int Dim, class Mem>
struct DualRates {
  VectorView<Mem> xv, uv;  // velocity points: dx/dt = u, du/dt = a
  VectorView<Mem> xs;      // stress points: dx/dt = u_s
  ScalarView<Mem> rho, e;
  TensorView<Mem> S;

  DualRates() = default;
  DualRates(int n_s, int n_v, int nc, const std::string& label)
      : xv(label + "::xv", n_v, Dim),
        uv(label + "::uv", n_v, Dim),
        xs(label + "::xs", n_s, Dim),
        rho(label + "::rho", n_s),
        e(label + "::e", n_s),
        S(label + "::S", n_s, nc) {}
};

// The rates by cause (DualHydroStepper::rate_parts): the velocity points'
// du/dt, (n_v, Dim) each, and the stress points' de/dt, (n_s), from the
// pressure, the deviatoric stress, the viscosity and the hourglass damping.
template <int Dim, class Mem>
struct RateParts {
  VectorView<Mem> a_pressure, a_deviator, a_viscosity, a_hourglass;
  ScalarView<Mem> de_pressure, de_deviator, de_viscosity, de_hourglass;

  void resize(int n_s, int n_v) {
    const std::string l = "hullpoint::dual_hydro::rate_parts";
    if (a_pressure.extent(0) != static_cast<std::size_t>(n_v)) {
      a_pressure = VectorView<Mem>(l + "::a_pressure", n_v, Dim);
      a_deviator = VectorView<Mem>(l + "::a_deviator", n_v, Dim);
      a_viscosity = VectorView<Mem>(l + "::a_viscosity", n_v, Dim);
      a_hourglass = VectorView<Mem>(l + "::a_hourglass", n_v, Dim);
    }
    if (de_pressure.extent(0) != static_cast<std::size_t>(n_s)) {
      de_pressure = ScalarView<Mem>(l + "::de_pressure", n_s);
      de_deviator = ScalarView<Mem>(l + "::de_deviator", n_s);
      de_viscosity = ScalarView<Mem>(l + "::de_viscosity", n_s);
      de_hourglass = ScalarView<Mem>(l + "::de_hourglass", n_s);
    }
  }
};

template <class Geometry, class Material, class ExecSpace>
class DualHydroStepper {
 public:
  static constexpr int D = Geometry::dim;
  static constexpr int nc = Geometry::stress_components;
  static constexpr int ng = Geometry::gradient_components;
  using Mem = typename ExecSpace::memory_space;
  using State = DualHydroState<Geometry, Mem>;

  DualHydroStepper(const ExecSpace& space, const State& state, const Material& material,
                   const DualHydroParams& params)
      : space_(space), material_(material), params_(params) {
    const int n_s = state.stress.size(), n_v = state.velocity.size();
    const std::string l = "hullpoint::dual_hydro";
    u_s_ = VectorView<Mem>(l + "::u_s", n_s, D);
    L_ = TensorView<Mem>(l + "::L", n_s, ng);
    Q_ = TensorView<Mem>(l + "::Q", n_s, nc);
    sigma_ = TensorView<Mem>(l + "::sigma", n_s, nc);
    rho_v_ = TensorView<Mem>(l + "::rho_v", n_v, 1);
    div_ = VectorView<Mem>(l + "::div", n_v, D);
    status_s_ = Kokkos::View<std::uint32_t*, Mem>(l + "::status_s", n_s);
    status_v_ = Kokkos::View<std::uint32_t*, Mem>(l + "::status_v", n_v);
    r0_ = DualRates<D, Mem>(n_s, n_v, nc, l + "::rates0");
    r1_ = DualRates<D, Mem>(n_s, n_v, nc, l + "::rates1");
    y0_ = make_stress_points<Geometry, Mem>(n_s, l + "::stress0");
    v0_ = VelocityPoints<D, Mem>(n_v, l + "::velocity0");
    d_eps_ = ScalarView<Mem>(l + "::d_eps_p", n_s);
    dT_ = ScalarView<Mem>(l + "::dT", n_s);
    // Q1 takes the bulk sound speed (METHOD 5.3); a solid's time step the
    // longitudinal one (5.6), which is what the stress points' c holds.
    if (solid_) c_bulk_ = ScalarView<Mem>(l + "::c_bulk", n_s);
  }

  // Advances state by one step, at most to t_end; returns the step taken.
  double step(State& state, double t_end) {
    ScopedRegion region("hullpoint::dual_hydro_step");
    const std::string at = "step " + std::to_string(state.steps + 1) + " (t = " + std::to_string(state.t) + " us)";
    // The lists the last good step ended with: a failed step puts them back,
    // since the restart file holds them and a resumed run refreshes from them.
    const auto stress_to_vel = state.stress_to_vel;
    const auto vel_to_stress = state.vel_to_stress;
    refresh_dual_neighbors(space_, state, params_, at);  // leaves the state as it was when it throws
    save_start(state);
    try {
      evaluate_rates(state, r0_, at);
      const double dt = time_step(state, t_end, at);
      advance(state, dt, false);  // predictor: Y* = Y^n + dt R(Y^n)
      evaluate_rates(state, r1_, at);
      advance(state, dt, true);   // corrector: Y^n+1 = Y^n + dt/2 (R(Y^n) + R(Y*))
      detail::require_valid_state<Geometry>(space_, state, at);
      detail::require_inside_domain(space_, state, params_.symmetry_planes, at);
      finish_state(state);
      state.t = (t_end - state.t <= dt) ? t_end : state.t + dt;
      state.steps += 1;
      state.dt_last = dt;
      return dt;
    } catch (...) {
      // The last good state stays, for its snapshot and restart file: the
      // evolved fields, the lists, and p, c as finish_state left them (the
      // rates overwrote them with those of a stage).
      restore_start(state);
      state.stress_to_vel = stress_to_vel;
      state.vel_to_stress = vel_to_stress;
      equation_of_state(state.stress);
      space_.fence();
      throw;
    }
  }

  // Rates of the current state (exposed for tests and diagnostics).
  void evaluate_rates(const State& y, DualRates<D, Mem>& r, const std::string& at) {
    const auto& s = y.stress;
    const auto& v = y.velocity;
    const int n_s = s.size(), n_v = v.size();
    const MlsParams mls = params_.mls;
    // Velocity neighbours of the stress points with the mirror images.
    detail::build_symmetry_mirrors<D>(space_, y.stress_to_vel, s.flags, params_.symmetry_planes, n_v, mirrors_);
    detail::update_symmetry_mirrors<D>(space_, mirrors_, v.x, v.u);
    const auto& mx = mirrors_.x;
    const auto& mu = mirrors_.u;
    const auto& s2v = mirrors_.list;
    // 1.-2. stress-point velocity and velocity gradient
    mls_stress_point_velocity<Geometry>(space_, s.x, mx, mu, s2v, mls, u_s_, status_s_);
    detail::require_fit(space_, status_s_, at, "stress point", "velocity intercept (M10)");
    const auto u_s = u_s_;
    const auto flags = s.flags;
    Kokkos::parallel_for(
        "hullpoint::dual_hydro::symmetry_velocity", Kokkos::RangePolicy<ExecSpace>(space_, 0, n_s),
        KOKKOS_LAMBDA(int i) { detail::symmetry_velocity<D>(flags, u_s, i); });
    mls_velocity_gradient<Geometry>(space_, s.x, u_s_, mx, mu, s2v, mls, L_, status_s_);
    detail::require_fit(space_, status_s_, at, "stress point", "velocity gradient (M8)");
    // 3. equation of state
    equation_of_state(s);
    const auto material = material_;
    const auto rho = s.rho, p = s.p, c = s.c;
    // Hourglass damping from the residuals of the fits of 1.-2.
    const bool hourglass = hourglass_on();
    const bool compatible = params_.stress_force == StressForce::compatible;
    if (hourglass || compatible) detail::build_mirror_transpose(space_, mirrors_, transpose_);
    if (hourglass) {
      detail::hourglass_forces<D>(space_, s.x, u_s_, L_, c, s.mass, mirrors_, mls, params_.hourglass, hg_);
    }
    // 4.-5. viscosity and the acting stress
    const auto c_q = solid_ ? c_bulk_ : c;
    tensor_viscosity<Geometry>(space_, s.x, u_s_, rho, c_q, mx, mu, s2v, params_.viscosity,
                               limiter_gradients(y), Q_);
    detail::require_finite_rows(space_, Q_, at, "stress point", "viscosity Q");
    detail::require_finite(space_, s.p, at, "stress point", "pressure");
    detail::require_finite(space_, s.c, at, "stress point", "sound speed");
    detail::require_finite_rows(space_, L_, at, "stress point", "velocity gradient");
    acting_stress(y, p, s.S, Q_);
    // 6. velocity points: density and divergence of the acting stress, or
    // the compatible force
    stress_acceleration(y, r, at);
    if (hourglass) detail::add_entry_acceleration<D>(space_, mirrors_, transpose_, hg_.edge_force, v.mass, r.uv);
    // 7. stress-point rates
    {
      const auto L = L_, sigma = sigma_, S = s.S;
      const auto xs = r.xs, dS = r.S;
      const auto drho = r.rho, de = r.e;
      const auto heat = hg_.heat;
      Kokkos::parallel_for(
          "hullpoint::dual_hydro::stress_rates", Kokkos::RangePolicy<ExecSpace>(space_, 0, n_s),
          KOKKOS_LAMBDA(int i) {
            const auto Li = load_velocity_gradient<Geometry>(L, i);
            double sig[nc];
            for (int k = 0; k < nc; ++k) sig[k] = sigma(i, k);
            for (int a = 0; a < D; ++a) xs(i, a) = u_s(i, a);
            drho(i) = -rho(i) * velocity_divergence(Li);
            de(i) = detail::stress_power<Geometry>(sig, Li) / rho(i) + (hourglass ? heat(i) : 0.0);
            store_stress<Geometry>(dS, i, deviatoric_rate<Geometry>(Li, load_stress<Geometry>(S, i), material.strength));
          });
    }
  }

  // Step 6 of the paper's scheme: rho_v (M6) and the divergence of the
  // acting stress (M5, M13) at the velocity points.
  void velocity_divergence_rates(const State& y, DualRates<D, Mem>& r, const std::string& at) {
    const auto& s = y.stress;
    const auto& v = y.velocity;
    const int n_s = s.size(), n_v = v.size();
    const MlsParams mls = params_.mls;
    const auto rho = s.rho;
    using Unmanaged2D = Kokkos::View<double**, Kokkos::LayoutLeft, Mem, Kokkos::MemoryTraits<Kokkos::Unmanaged>>;
    const Unmanaged2D rho_field(rho.data(), static_cast<std::size_t>(n_s), 1);
    mls_interpolate<Geometry>(space_, v.x, s.x, rho_field, y.vel_to_stress, mls, rho_v_, status_v_);
    detail::require_fit(space_, status_v_, at, "velocity point", "density interpolation (M6)");
    mls_stress_divergence<Geometry>(space_, v.x, s.x, sigma_, y.vel_to_stress, mls, div_, status_v_);
    detail::require_fit(space_, status_v_, at, "velocity point", "stress divergence (M5)");
    {
      // The intercept of a linear density field lies between its neighbors'
      // values; clamping to that range keeps rho_v positive where the field
      // is far from linear (a shock reaching the origin) without changing
      // the linear-exact result.
      const auto rho_v = rho_v_, div = div_, u = v.u, xv = r.xv, uv = r.uv;
      const auto off = y.vel_to_stress.offsets, idx = y.vel_to_stress.indices;
      Kokkos::parallel_for(
          "hullpoint::dual_hydro::velocity_rates", Kokkos::RangePolicy<ExecSpace>(space_, 0, n_v),
          KOKKOS_LAMBDA(int i) {
            double lo = 0.0, hi = 0.0;
            for (int k = off(i); k < off(i + 1); ++k) {
              const double rj = rho(idx(k));
              lo = (k == off(i)) ? rj : math::min(lo, rj);
              hi = (k == off(i)) ? rj : math::max(hi, rj);
            }
            rho_v(i, 0) = math::min(math::max(rho_v(i, 0), lo), hi);
            for (int a = 0; a < D; ++a) {
              xv(i, a) = u(i, a);
              uv(i, a) = div(i, a) / rho_v(i, 0);
            }
          });
    }
    detail::require_positive(space_, Kokkos::subview(rho_v_, Kokkos::ALL, 0), at, "velocity point",
                             "interpolated density");
  }

  // Step 5: the acting stress -p I + S - Q (any of them may be a zero View)
  // with the symmetry and free-surface conditions, into sigma_.
  template <class P, class S, class Q>
  void acting_stress(const State& y, const P& p, const S& S_dev, const Q& Q_visc) {
    const auto flags = y.stress.flags;
    const auto sx = y.stress.x, vx = y.velocity.x;
    const auto sigma = sigma_;
    const auto off = y.stress_to_vel.offsets, idx = y.stress_to_vel.indices;
    Kokkos::parallel_for(
        "hullpoint::dual_hydro::acting_stress", Kokkos::RangePolicy<ExecSpace>(space_, 0, y.stress.size()),
        KOKKOS_LAMBDA(int i) {
          detail::ActingStress<Geometry>::compute(i, p, S_dev, Q_visc, flags, sx, vx, off, idx, sigma);
        });
  }

  // Step 6 without the hourglass damping: r.xv = u and r.uv = the
  // acceleration by sigma_, its divergence or the compatible force.
  void stress_acceleration(const State& y, DualRates<D, Mem>& r, const std::string& at) {
    if (params_.stress_force != StressForce::compatible) {
      velocity_divergence_rates(y, r, at);
      return;
    }
    const auto& s = y.stress;
    const std::size_t nnz = mirrors_.list.nnz();
    if (entry_force_.extent(0) != nnz)
      entry_force_ = VectorView<Mem>(
          Kokkos::view_alloc(space_, Kokkos::WithoutInitializing, "hullpoint::dual_hydro::entry_force"), nnz, D);
    detail::compatible_entry_forces<Geometry>(space_, s.x, sigma_, s.mass, s.rho, s.flags, mirrors_, params_.mls,
                                              entry_force_);
    const auto u = y.velocity.u, xv = r.xv, uv = r.uv;
    Kokkos::parallel_for(
        "hullpoint::dual_hydro::velocity_rates", Kokkos::RangePolicy<ExecSpace>(space_, 0, y.velocity.size()),
        KOKKOS_LAMBDA(int i) {
          for (int a = 0; a < D; ++a) {
            xv(i, a) = u(i, a);
            uv(i, a) = 0.0;
          }
        });
    detail::add_entry_acceleration<D>(space_, mirrors_, transpose_, entry_force_, y.velocity.mass, r.uv);
  }

  // de/dt = Sigma : D / rho of sigma_ and the last L_ (step 7 without the
  // damping's heat).
  void stress_heating(const State& y, const ScalarView<Mem>& de) const {
    const auto L = L_, sigma = sigma_;
    const auto rho = y.stress.rho;
    Kokkos::parallel_for(
        "hullpoint::dual_hydro::stress_heating", Kokkos::RangePolicy<ExecSpace>(space_, 0, y.stress.size()),
        KOKKOS_LAMBDA(int i) {
          double sig[nc];
          for (int k = 0; k < nc; ++k) sig[k] = sigma(i, k);
          de(i) = detail::stress_power<Geometry>(sig, load_velocity_gradient<Geometry>(L, i)) / rho(i);
        });
  }

  // Diagnostics: the rates at state y split by cause. Each of the pressure,
  // the deviatoric stress and the viscosity, as its share of the acting
  // stress under the same conditions, moves the velocity points (divergence
  // or compatible force) and heats the stress points (its stress power);
  // the hourglass damping does both too. All of it is linear in the stress,
  // so the parts sum to du/dt and de/dt of evaluate_rates(y). Costs one rate
  // evaluation and three accelerations; the state and the steps that follow
  // are unchanged (every step evaluates its rates afresh).
  void rate_parts(const State& y, RateParts<D, Mem>& parts, const std::string& at = "rate_parts") {
    const int n_s = y.stress.size(), n_v = y.velocity.size();
    const std::string l = "hullpoint::dual_hydro::rate_parts";
    DualRates<D, Mem> r(n_s, n_v, nc, l + "::rates");
    evaluate_rates(y, r, at);
    parts.resize(n_s, n_v);
    const ScalarView<Mem> no_p(l + "::zero_p", n_s);
    const TensorView<Mem> no_tensor(l + "::zero_tensor", n_s, nc);
    auto part = [&](const auto& p, const auto& S_dev, const auto& Q_visc, const VectorView<Mem>& a,
                    const ScalarView<Mem>& de) {
      acting_stress(y, p, S_dev, Q_visc);
      stress_acceleration(y, r, at);
      Kokkos::deep_copy(space_, a, r.uv);
      stress_heating(y, de);
    };
    part(y.stress.p, no_tensor, no_tensor, parts.a_pressure, parts.de_pressure);
    part(no_p, y.stress.S, no_tensor, parts.a_deviator, parts.de_deviator);
    part(no_p, no_tensor, Q_, parts.a_viscosity, parts.de_viscosity);
    Kokkos::deep_copy(space_, parts.a_hourglass, 0.0);  // add_entry_acceleration adds
    if (hourglass_on()) {
      detail::add_entry_acceleration<D>(space_, mirrors_, transpose_, hg_.edge_force, y.velocity.mass,
                                        parts.a_hourglass);
      Kokkos::deep_copy(space_, parts.de_hourglass, hg_.heat);
    } else {
      Kokkos::deep_copy(space_, parts.de_hourglass, 0.0);
    }
    space_.fence();
  }

  const TensorView<Mem>& viscosity() const { return Q_; }
  const VectorView<Mem>& stress_point_velocity() const { return u_s_; }
  const TensorView<Mem>& velocity_gradient() const { return L_; }

  // The members below are public only because nvcc does not allow extended
  // lambdas in private member functions; they are not part of the API.

  // The gradients at both ends of the viscosity's pairs when a limiter is
  // on (L_ of this evaluation, the velocity points' mean of it, mirrored
  // onto the augmented set); empty Views otherwise.
  Q2LimiterGradients<Mem> limiter_gradients(const State& y) {
    if (!params_.viscosity.q2_limiter && !params_.viscosity.q1_limiter) return {};
    const int ng = Geometry::gradient_components;
    const std::size_t n_v = y.velocity.size(), n_aug = mirrors_.x.extent(0);
    if (L_v_.extent(0) != n_v) L_v_ = TensorView<Mem>("hullpoint::dual_hydro::L_v", n_v, ng);
    if (L_v_mirrored_.extent(0) != n_aug)
      L_v_mirrored_ = TensorView<Mem>("hullpoint::dual_hydro::L_v_mirrored", n_aug, ng);
    mean_stress_gradient<Geometry>(space_, y.vel_to_stress, L_, L_v_);
    detail::mirror_tensor_field<D>(space_, mirrors_, L_v_, L_v_mirrored_);
    return {L_, L_v_mirrored_};
  }

  // p, c (longitudinal for solids) of the stress points from their rho, e;
  // for solids also the bulk c, for the viscosity.
  void equation_of_state(const StressPoints<D, Mem>& s) const {
    const auto material = material_;
    const auto rho = s.rho, e = s.e, p = s.p, c = s.c, c_bulk = c_bulk_;
    const double G = shear_modulus(material.strength);
    const bool solid = solid_;
    Kokkos::parallel_for(
        "hullpoint::dual_hydro::eos", Kokkos::RangePolicy<ExecSpace>(space_, 0, s.size()), KOKKOS_LAMBDA(int i) {
          p(i) = material.eos.pressure(rho(i), e(i));
          const double cb = material.eos.sound_speed(rho(i), e(i));
          c(i) = solid ? math::sqrt(cb * cb + 4.0 * G / (3.0 * rho(i))) : cb;
          if (solid) c_bulk(i) = cb;
        });
  }

  // The derived stress-point fields of the new state, for output: u_s (M10
  // with the symmetry condition) and p, c; the rates never read them.
  void finish_state(State& y) {
    detail::update_symmetry_mirrors<D>(space_, mirrors_, y.velocity.x, y.velocity.u);
    mls_stress_point_velocity<Geometry>(space_, y.stress.x, mirrors_.x, mirrors_.u, mirrors_.list, params_.mls,
                                        y.stress.u, status_s_);
    const auto u = y.stress.u;
    const auto flags = y.stress.flags;
    Kokkos::parallel_for(
        "hullpoint::dual_hydro::symmetry_velocity", Kokkos::RangePolicy<ExecSpace>(space_, 0, y.stress.size()),
        KOKKOS_LAMBDA(int i) { detail::symmetry_velocity<D>(flags, u, i); });
    equation_of_state(y.stress);
  }

  // (V9) and the hourglass damping's stable step at the start state, capped
  // in growth and clipped to t_end; call right after evaluate_rates of that
  // state (it reuses u_s, the mirrors and the damping's coefficients).
  double time_step(const State& y, double t_end, const std::string& at) const {
    const double dt_v9 = viscous_time_step<Geometry>(space_, y.stress.x, u_s_, y.stress.c, mirrors_.x, mirrors_.u,
                                                     mirrors_.list, params_.viscosity, params_.cfl);
    const double dt_hg = hourglass_on() ? detail::least_limit(space_, y.velocity.size(), hourglass_limit(y),
                                                              unlimited_time_step)
                                        : unlimited_time_step;
    double dt = std::min({dt_v9, dt_hg, params_.dt_max});
    if (y.dt_last > 0.0) dt = std::min(dt, params_.growth_cap * y.dt_last);
    const double left = t_end - y.t;
    if (!(dt >= params_.dt_floor) && !(left < params_.dt_floor)) {
      const std::string who = dt_hg < dt_v9
                                  ? "the hourglass damping at velocity point " + std::to_string(hourglass_limiter(y))
                                  : "stress point " + std::to_string(time_step_limiter(y));
      throw Error(at + ": time step " + detail::short_number(dt) + " us fell below the floor " +
                  detail::short_number(params_.dt_floor) + " us (dt_floor); " + who + " sets it");
    }
    return std::min(dt, left);
  }

  bool hourglass_on() const { return params_.hourglass.linear > 0.0 || params_.hourglass.quadratic > 0.0; }

  // The damping's own step per velocity point (detail::HourglassStepLimit).
  auto hourglass_limit(const State& y) const {
    return detail::hourglass_step_limit(transpose_, hg_, y.velocity.mass, params_.cfl);
  }

  // The stress point whose own (V9) limit is the step of time_step (the
  // smallest index among equal limits); same preconditions.
  int time_step_limiter(const State& y) const {
    const detail::ViscousTimeStepKernel<Geometry, VectorView<Mem>, VectorView<Mem>, ScalarView<Mem>, VectorView<Mem>,
                                        VectorView<Mem>, Mem>
        limit{y.stress.x,  u_s_, y.stress.c, mirrors_.x, mirrors_.u, mirrors_.list, params_.viscosity.a1,
              params_.viscosity.a2, params_.viscosity.switch_tolerance * params_.viscosity.switch_tolerance,
              params_.cfl};
    return detail::smallest_limit_point(space_, y.stress.size(), limit, unlimited_time_step);
  }

  // The velocity point whose own hourglass limit is the least; same
  // preconditions.
  int hourglass_limiter(const State& y) const {
    return detail::smallest_limit_point(space_, y.velocity.size(), hourglass_limit(y), unlimited_time_step);
  }

  // Predictor Y^n + dt R0, or corrector Y^n + dt/2 (R0 + R1), from the
  // saved start state; then the plastic return, where only the corrector
  // accumulates plastic strain and heating (G13).
  void advance(State& y, double dt, bool corrector) {
    const auto xv0 = v0_.x, uv0 = v0_.u, xv = y.velocity.x, uv = y.velocity.u;
    const auto axv = r0_.xv, auv = r0_.uv, bxv = r1_.xv, buv = r1_.uv;
    Kokkos::parallel_for(
        "hullpoint::dual_hydro::advance_velocity_points",
        Kokkos::RangePolicy<ExecSpace>(space_, 0, y.velocity.size()), KOKKOS_LAMBDA(int i) {
          for (int a = 0; a < D; ++a) {
            xv(i, a) = xv0(i, a) + detail::heun_increment(dt, corrector, axv(i, a), bxv(i, a));
            uv(i, a) = uv0(i, a) + detail::heun_increment(dt, corrector, auv(i, a), buv(i, a));
          }
        });
    const auto s0 = y0_;
    const auto s = y.stress;
    const auto axs = r0_.xs, bxs = r1_.xs, aS = r0_.S, bS = r1_.S;
    const auto arho = r0_.rho, brho = r1_.rho, ae = r0_.e, be = r1_.e;
    Kokkos::parallel_for(
        "hullpoint::dual_hydro::advance_stress_points", Kokkos::RangePolicy<ExecSpace>(space_, 0, s.size()),
        KOKKOS_LAMBDA(int i) {
          for (int a = 0; a < D; ++a) s.x(i, a) = s0.x(i, a) + detail::heun_increment(dt, corrector, axs(i, a), bxs(i, a));
          s.rho(i) = s0.rho(i) + detail::heun_increment(dt, corrector, arho(i), brho(i));
          s.e(i) = s0.e(i) + detail::heun_increment(dt, corrector, ae(i), be(i));
          for (int k = 0; k < nc; ++k) s.S(i, k) = s0.S(i, k) + detail::heun_increment(dt, corrector, aS(i, k), bS(i, k));
        });
    if constexpr (!std::is_same_v<std::decay_t<decltype(material_.strength)>, NoStrength>) {
      const auto material = material_;
      const auto d_eps = d_eps_, dT = dT_;
      const auto L = L_;
      Kokkos::parallel_for(
          "hullpoint::dual_hydro::plastic_return", Kokkos::RangePolicy<ExecSpace>(space_, 0, s.size()),
          KOKKOS_LAMBDA(int i) {
            const double rate = equivalent_strain_rate(load_velocity_gradient<Geometry>(L, i));
            const auto ret = radial_return<Geometry>(load_stress<Geometry>(s.S, i), s0.eps_p(i), s0.T(i), s.rho(i), dt,
                                                     rate, material.strength);
            store_stress<Geometry>(s.S, i, ret.S);
            d_eps(i) = ret.d_eps_p;
            dT(i) = ret.dT;
          });
      if (corrector) {
        Kokkos::parallel_for(
            "hullpoint::dual_hydro::plastic_accumulate", Kokkos::RangePolicy<ExecSpace>(space_, 0, s.size()),
            KOKKOS_LAMBDA(int i) {
              s.eps_p(i) = s0.eps_p(i) + d_eps(i);
              s.T(i) = s0.T(i) + dT(i);
            });
      }
    }
  }

  void save_start(const State& y) {
    Kokkos::deep_copy(space_, v0_.x, y.velocity.x);
    Kokkos::deep_copy(space_, v0_.u, y.velocity.u);
    Kokkos::deep_copy(space_, y0_.x, y.stress.x);
    Kokkos::deep_copy(space_, y0_.rho, y.stress.rho);
    Kokkos::deep_copy(space_, y0_.e, y.stress.e);
    Kokkos::deep_copy(space_, y0_.S, y.stress.S);
    Kokkos::deep_copy(space_, y0_.eps_p, y.stress.eps_p);
    Kokkos::deep_copy(space_, y0_.T, y.stress.T);
  }

  void restore_start(State& y) {
    Kokkos::deep_copy(space_, y.velocity.x, v0_.x);
    Kokkos::deep_copy(space_, y.velocity.u, v0_.u);
    Kokkos::deep_copy(space_, y.stress.x, y0_.x);
    Kokkos::deep_copy(space_, y.stress.rho, y0_.rho);
    Kokkos::deep_copy(space_, y.stress.e, y0_.e);
    Kokkos::deep_copy(space_, y.stress.S, y0_.S);
    Kokkos::deep_copy(space_, y.stress.eps_p, y0_.eps_p);
    Kokkos::deep_copy(space_, y.stress.T, y0_.T);
    space_.fence();
  }

 private:
  ExecSpace space_;
  Material material_;
  DualHydroParams params_;
  VectorView<Mem> u_s_, div_;
  VectorView<Mem> entry_force_;  // StressForce::compatible: -c_k per augmented entry
  detail::MirrorTranspose<Mem> transpose_;  // for the hourglass and compatible forces
  detail::HourglassWork<Mem> hg_;
  TensorView<Mem> L_, Q_, sigma_, rho_v_;
  TensorView<Mem> L_v_, L_v_mirrored_;  // the limiters' velocity-point gradients
  Kokkos::View<std::uint32_t*, Mem> status_s_, status_v_;
  DualRates<D, Mem> r0_, r1_;
  StressPoints<D, Mem> y0_;
  VelocityPoints<D, Mem> v0_;
  ScalarView<Mem> d_eps_, dT_;
  bool solid_ = shear_modulus(material_.strength) > 0.0;  // c is then longitudinal
  ScalarView<Mem> c_bulk_;  // solids only (empty for a gas, whose c is bulk)
  detail::SymmetryMirrors<Mem> mirrors_;
};

}  // namespace hullpoint
