// The per-step candidate walk (METHOD 2.1, N1): neighbors_of_neighbors over
// the dual lists, both directions, as refresh_dual_neighbors runs it once a
// step. The lists are the interior-hull selections of a staggered lattice
// (the Noh layout: stress points at the nodes, velocity points at the cell
// centres) with every point jittered by up to 0.2 spacings, so they vary as
// a deforming run's do.
//
// candidate_walk/2d (Planar2D, about 2.6e5 points) and candidate_walk/3d
// (Cartesian3D, about 1.3e5 points); particles_per_second counts stress plus
// velocity points per walk of both directions.
#include "common.hpp"

#include <hullpoint/kernels/candidate_evolution.hpp>
#include <hullpoint/kernels/dual_neighbors.hpp>
#include <hullpoint/kernels/problems/noh_setup.hpp>

#include <string>

namespace {

template <class Geometry>
void candidate_walk(benchmark::State& state, int cells) {
  using Space = Kokkos::DefaultExecutionSpace;
  using Mem = Space::memory_space;
  const Space space;
  const int n = hullpoint::bench::smoke() ? 4 : cells;
  hullpoint::noh::Setup setup;
  setup.spacing = 1.0;
  setup.extent = n;
  hullpoint::DualHydroState<Geometry, Mem> y;
  {
    auto init = hullpoint::noh::initial_state<Geometry>(space, setup);
    y.stress = init.stress;
    y.velocity = init.velocity;
  }
  hullpoint::bench::jitter(y.stress.x, y.stress.flags, 0, 0.2);
  hullpoint::bench::jitter(y.velocity.x, y.velocity.flags, 1L << 40, 0.2);
  hullpoint::DualHydroParams params;
  for (int a = 0; a < Geometry::dim; ++a) params.symmetry_planes |= hullpoint::flags::symmetry(a);
  try {
    hullpoint::initialize_dual_neighbors(space, y, params, setup.spacing);
  } catch (const hullpoint::Error& e) {
    state.SkipWithError(e.what());
    return;
  }
  long nnz = 0;
  for (auto _ : state) {
    hullpoint::bench::time_iteration(state, [&] {
      const auto stress_candidates = hullpoint::neighbors_of_neighbors(space, y.stress_to_vel, y.vel_to_stress);
      const auto velocity_candidates = hullpoint::neighbors_of_neighbors(space, y.vel_to_stress, y.stress_to_vel);
      nnz = stress_candidates.nnz() + velocity_candidates.nnz();
    });
  }
  const double points = static_cast<double>(y.stress.size()) + y.velocity.size();
  state.counters["points"] = points;
  state.counters["candidates_per_point"] = static_cast<double>(nnz) / points;
  hullpoint::bench::set_rates(state, points);
}

void register_all() {
  benchmark::RegisterBenchmark("candidate_walk/2d",
                               [](benchmark::State& s) { candidate_walk<hullpoint::Planar2D>(s, 360); })
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("candidate_walk/3d",
                               [](benchmark::State& s) { candidate_walk<hullpoint::Cartesian3D>(s, 40); })
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
}

const bool registered = (register_all(), true);

}  // namespace
