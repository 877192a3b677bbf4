#pragma once
// Neighbor lists of the dual scheme, both directions (METHOD.md 2.1, 2.9):
// found once from a radius search on the first step, then refreshed every
// step from the neighbors-of-neighbors walk through the previous lists.
// Stress points flagged boundary are shielded by the boundary stress points
// the walk reaches (N8) and by the ghost of (N9).

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/kernels/candidate_evolution.hpp>
#include <hullpoint/kernels/candidate_search.hpp>
#include <hullpoint/kernels/detail/dual_shielding.hpp>
#include <hullpoint/kernels/dual_hydro.hpp>
#include <hullpoint/kernels/interior_hull.hpp>

#include <string>

namespace hullpoint {

namespace detail {

// Candidate capacity per target: the 3D walk reaches up to 64 velocity
// points around a body-centred stress point, more once the lattice deforms:
// in the 3D Noh octant's converging inflow, stress points near an axis
// reach 161 at 24 us (25 neighbours each), so 3D holds 256.
template <int Dim>
constexpr int dual_max_candidates() {
  return Dim == 2 ? 64 : 256;
}

template <class Geometry, class ExecSpace, class Mem>
void select_dual_neighbors(const ExecSpace& space, DualHydroState<Geometry, Mem>& state,
                           const DualHydroParams& params, const NeighborList<Mem>& stress_candidates,
                           const NeighborList<Mem>& vel_candidates, bool use_previous, std::string at = {}) {
  constexpr int MaxC = dual_max_candidates<Geometry::dim>();
  InteriorHullParams to_vel = params.hull;
  to_vel.rank = RankRequirement::linear;  // velocity gradient through u_s (M8)
  if (params.free_surface_affine) {
    to_vel.affine_target_flags = flags::free_surface;
    // A point near (not on) a plane fits with its real neighbours only.
    to_vel.rank_images_on_plane_only = true;
  }
  InteriorHullParams to_stress = params.hull;
  to_stress.rank = RankRequirement::affine;  // stress divergence, centred fit (M5)

  InteriorHullInputs<Mem> stress_inputs;
  stress_inputs.target_flags = state.stress.flags;
  stress_inputs.symmetry_planes = params.symmetry_planes;
  if (use_previous) {
    stress_inputs.previous = state.stress_to_vel;
    stress_inputs.shielding = boundary_shielding(space, state.stress_to_vel, state.vel_to_stress, state.stress.flags);
  }
  // Velocity points are interior (stress points form every boundary layer).
  InteriorHullInputs<Mem> vel_inputs;
  if (use_previous) vel_inputs.previous = state.vel_to_stress;

  NeighborList<Mem> s2v, v2s;
  select_interior_hull<MaxC>(space, state.stress.x, state.velocity.x, stress_candidates, to_vel, stress_inputs, s2v);
  select_interior_hull<MaxC>(space, state.velocity.x, state.stress.x, vel_candidates, to_stress, vel_inputs, v2s);
  if (at.empty()) at = "step " + std::to_string(state.steps);
  require_status_clear(s2v, neighbor_status::errors, at + ": stress point neighbors");
  require_status_clear(v2s, neighbor_status::errors, at + ": velocity point neighbors");
  state.stress_to_vel = s2v;
  state.vel_to_stress = v2s;
}

}  // namespace detail

// First neighbors: the other set within initial_radius_factor * spacing,
// selected isotropically, then once more with that result as the previous
// set (the anisotropic blend needs one).
template <class Geometry, class ExecSpace, class Mem>
void initialize_dual_neighbors(const ExecSpace& space, DualHydroState<Geometry, Mem>& state,
                               const DualHydroParams& params, double spacing) {
  ScopedRegion region("hullpoint::initialize_dual_neighbors");
  if (!(spacing > 0.0)) throw Error("initialize_dual_neighbors: spacing must be > 0");
  const double radius = params.initial_radius_factor * spacing;
  const auto sc = radius_candidates(space, state.stress.x, state.velocity.x, radius, false);
  const auto vc = radius_candidates(space, state.velocity.x, state.stress.x, radius, false);
  detail::select_dual_neighbors(space, state, params, sc, vc, false);
  detail::select_dual_neighbors(space, state, params, sc, vc, true);
}

// Once per step: candidates from the walk through the previous lists (N1),
// then the selection with the previous lists' anisotropy. `at` starts an
// overflow's message (default "step <state.steps>").
template <class Geometry, class ExecSpace, class Mem>
void refresh_dual_neighbors(const ExecSpace& space, DualHydroState<Geometry, Mem>& state,
                            const DualHydroParams& params, const std::string& at = {}) {
  ScopedRegion region("hullpoint::refresh_dual_neighbors");
  const auto sc = neighbors_of_neighbors(space, state.stress_to_vel, state.vel_to_stress);
  const auto vc = neighbors_of_neighbors(space, state.vel_to_stress, state.stress_to_vel);
  detail::select_dual_neighbors(space, state, params, sc, vc, true, at);
}

}  // namespace hullpoint
