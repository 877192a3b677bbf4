// One full DualHydroStepper step (neighbour refresh, both predictor-corrector
// stages, time step, state checks) on the Noh implosion (METHOD.md 8.2), with
// the scheme of apps/noh/noh-rz.toml and noh-sph-3d.toml: symmetry planes
// x_a = 0, a1 = 0.75, a2 = 4, the Q2 limiter, the hoop viscosity in rz,
// affine free-surface fits in 3D, hourglass damping 1, cfl 0.8.
//
// noh_step/rz/N and noh_step/3d/N, N ~ the number of stress plus velocity
// points: (n + 1)^dim stress and n^dim velocity points for n cells per axis
// on a 100 cm quadrant / octant, n chosen so the total is nearest N.
// particles_per_second counts particle-steps (stress + velocity points per
// step). No bytes_per_second: a step is many kernels (hull neighbour search,
// MLS, viscosity, EOS) with no single traffic model.
//
// Every iteration times the same step, the first of the run: the initial
// state (with its first neighbour lists) is kept and copied back before each
// timed step, outside the timed region. So the figure does not drift as the
// implosion evolves, and it stays measurable where a run fails a few steps
// in. The lattice is jittered by up to kJitter spacings per axis (points
// stay on their symmetry planes): on the exact lattice the hull meets
// distance ties that no later step has, and the step would cost what no
// run's step costs. The first step differs from later ones only in having
// no growth cap on dt.

#include "common.hpp"

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/geometry.hpp>
#include <hullpoint/kernels/dual_hydro_step.hpp>
#include <hullpoint/kernels/materials/ideal_gas.hpp>
#include <hullpoint/kernels/problems/noh_setup.hpp>

#include <cmath>
#include <string>

namespace {

constexpr double kJitter = 0.05;

// Cells per axis whose (n + 1)^dim + n^dim points come nearest to target.
int cells_for(long target, int dim) {
  int best = 2;
  double best_err = 1e300;
  for (int n = 2; n <= 2000; ++n) {
    const double total = std::pow(n + 1.0, dim) + std::pow(static_cast<double>(n), dim);
    const double err = std::abs(total - static_cast<double>(target));
    if (err < best_err) {
      best_err = err;
      best = n;
    }
    if (total > target) break;
  }
  return best;
}

// Copies of the evolving state: every field of both point sets and the
// neighbour lists (a step refreshes them from the current ones).
template <class View>
View clone(const View& v) {
  View c(Kokkos::view_alloc(Kokkos::WithoutInitializing, v.label()), v.layout());
  Kokkos::deep_copy(c, v);
  return c;
}

template <class Mem>
hullpoint::NeighborList<Mem> clone(const hullpoint::NeighborList<Mem>& l) {
  return {clone(l.offsets), clone(l.indices), clone(l.status)};
}

template <class Geometry, class Mem>
hullpoint::DualHydroState<Geometry, Mem> clone(const hullpoint::DualHydroState<Geometry, Mem>& y) {
  hullpoint::DualHydroState<Geometry, Mem> c = y;  // scalars; every View is replaced below
  auto& s = c.stress;
  for (auto* v : {&s.x, &s.u}) *v = clone(*v);
  for (auto* v : {&s.rho, &s.e, &s.p, &s.c, &s.eps_p, &s.T, &s.volume, &s.mass}) *v = clone(*v);
  s.S = clone(s.S);
  s.flags = clone(s.flags);
  auto& v = c.velocity;
  v.x = clone(v.x);
  v.u = clone(v.u);
  v.mass = clone(v.mass);
  v.flags = clone(v.flags);
  c.stress_to_vel = clone(y.stress_to_vel);
  c.vel_to_stress = clone(y.vel_to_stress);
  return c;
}

template <class Geometry>
void noh_step(benchmark::State& state, long target_points) {
  using Space = Kokkos::DefaultExecutionSpace;
  using Mem = Space::memory_space;
  using Gas = hullpoint::Material<hullpoint::IdealGas>;
  const Space space;
  const int n = hullpoint::bench::smoke() ? 4 : cells_for(target_points, Geometry::dim);
  hullpoint::noh::Setup setup;
  setup.extent = 100.0;
  setup.spacing = setup.extent / n;

  hullpoint::DualHydroParams params;
  params.viscosity.a1 = 0.75;
  params.viscosity.a2 = 4.0;
  params.viscosity.q2_limiter = true;
  params.viscosity.hoop_q1 = params.viscosity.hoop_q2 = Geometry::axisymmetric;
  params.free_surface_affine = Geometry::dim == 3;
  params.hourglass.linear = 1.0;
  params.cfl = 0.8;
  for (int a = 0; a < Geometry::dim; ++a) params.symmetry_planes |= hullpoint::flags::symmetry(a);

  hullpoint::DualHydroState<Geometry, Mem> y;
  {
    auto init = hullpoint::noh::initial_state<Geometry>(space, setup);
    y.stress = init.stress;
    y.velocity = init.velocity;
  }
  hullpoint::bench::jitter(y.stress.x, y.stress.flags, 0, kJitter * setup.spacing);
  hullpoint::bench::jitter(y.velocity.x, y.velocity.flags, 1L << 40, kJitter * setup.spacing);
  const double particles = static_cast<double>(y.stress.size()) + y.velocity.size();
  const double t_end = 1e30;  // never reached: every step is a full one
  try {
    hullpoint::initialize_dual_neighbors(space, y, params, setup.spacing);
    hullpoint::DualHydroStepper<Geometry, Gas, Space> stepper(space, y, Gas{hullpoint::IdealGas{setup.gamma}}, params);
    const auto start = clone(y);
    for (auto _ : state) {
      y = clone(start);  // untimed: manual time covers the step alone
      hullpoint::bench::time_iteration(state, [&] { stepper.step(y, t_end); });
    }
  } catch (const hullpoint::Error& e) {
    state.SkipWithError(e.what());
    return;
  }
  state.counters["cells_per_axis"] = n;
  state.counters["points"] = particles;
  hullpoint::bench::set_rates(state, particles);
}

void register_all() {
  for (long N : {10000L, 100000L, 1000000L}) {
    const std::string size = std::to_string(N);
    benchmark::RegisterBenchmark(("noh_step/rz/" + size).c_str(),
                                 [N](benchmark::State& s) { noh_step<hullpoint::Axisymmetric2D>(s, N); })
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("noh_step/3d/" + size).c_str(),
                                 [N](benchmark::State& s) { noh_step<hullpoint::Cartesian3D>(s, N); })
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
  }
}

const bool registered = (register_all(), true);

}  // namespace
