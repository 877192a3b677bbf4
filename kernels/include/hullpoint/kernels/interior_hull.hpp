#pragma once
// Interior-Hull neighbor selection (METHOD 2): for every target i, the
// candidates whose inverted, anisotropically scaled images lie on the convex
// hull (N7), with boundary augmentation, symmetry mirrors and the rank
// fallback. Batched, one thread per target, Dim = 2 and 3.
//
//   hullpoint::NeighborList<Mem> neighbors;
//   hullpoint::select_interior_hull(space, targets_x, sources_x, candidates, params, inputs, neighbors);
//
// targets_x (n_t, Dim) and sources_x (n_s, Dim) are rank-2 Views of any
// layout; candidates holds, per target, source indices. Collocated use
// passes the same View twice (a target is then never its own neighbor).
// Output: per target the selected source indices sorted ascending, and a
// status word (neighbor_status bits): overflow (more candidates than
// MaxCandidates, or more hull points than MaxHullPoints; nothing selected),
// not_finite (non-finite input skipped; a non-finite target selects
// nothing), degenerate (coincident, duplicate, collinear or coplanar input),
// too_few (the selection cannot carry the fit of params.rank), fallback_used
// (the rank fallback added candidates), surface (i is not enclosed by its
// candidates: the mapped origin lies on or outside their hull).
// The result depends on positions only: not on the order of any list, nor
// on the backend or the thread count.

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/core/views.hpp>
#include <hullpoint/kernels/detail/interior_hull_output.hpp>
#include <hullpoint/kernels/detail/interior_hull_select.hpp>
#include <hullpoint/kernels/interior_hull_params.hpp>

#include <cmath>
#include <string>
#include <type_traits>

namespace hullpoint {

namespace detail::hull {

inline void validate_params(const InteriorHullParams& p) {
  auto bad = [](const std::string& what) { throw Error("select_interior_hull: " + what); };
  if (!(p.power > 1.0) || !std::isfinite(p.power)) bad("power must be finite and > 1, got " + std::to_string(p.power));
  if (!(p.blend >= 0.0 && p.blend <= 1.0)) bad("blend must lie in [0, 1], got " + std::to_string(p.blend));
  if (!(p.tolerance >= 0.0 && p.tolerance < 1.0)) bad("tolerance must lie in [0, 1), got " + std::to_string(p.tolerance));
  if (!(p.ghost_distance_factor > 0.0) || !std::isfinite(p.ghost_distance_factor))
    bad("ghost_distance_factor must be finite and > 0, got " + std::to_string(p.ghost_distance_factor));
  if (!(p.coincident_tolerance >= 0.0 && p.coincident_tolerance < 1.0))
    bad("coincident_tolerance must lie in [0, 1), got " + std::to_string(p.coincident_tolerance));
  if (!(p.scale_floor > 0.0 && p.scale_floor <= 1.0)) bad("scale_floor must lie in (0, 1], got " + std::to_string(p.scale_floor));
  if (!(p.symmetry_distance_factor >= 0.0)) bad("symmetry_distance_factor must be >= 0");
  if (!(p.max_condition >= 1.0)) bad("max_condition must be >= 1, got " + std::to_string(p.max_condition));
}

template <class ExecSpace, class Mem>
void check_indices(const ExecSpace& space, const NeighborList<Mem>& list, int bound, const char* name) {
  const int n = list.size();
  if (n == 0) return;
  int first = n;
  Kokkos::parallel_reduce("hullpoint::select_interior_hull::check_indices", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
                          FirstBadIndex<Mem>{list, bound}, Kokkos::Min<int>(first));
  if (first < n)
    throw Error(std::string("select_interior_hull: ") + name + " of particle " + std::to_string(first) +
                " holds an index outside [0, " + std::to_string(bound) + ")");
}

template <int Dim, int MaxC, int Cap, class ExecSpace, class TargetX, class SourceX, class Mem>
void run_interior_hull(const ExecSpace& space, const TargetX& targets_x, const SourceX& sources_x,
                       const NeighborList<Mem>& candidates, const InteriorHullParams& params,
                       const InteriorHullInputs<Mem>& inputs, NeighborList<Mem>& neighbors_out) {
  const int n = static_cast<int>(targets_x.extent(0));
  constexpr int words = (MaxC + 63) / 64;
  SelectionMask<Mem> mask(Kokkos::view_alloc(space, Kokkos::WithoutInitializing, "hullpoint::interior_hull::mask"), n,
                          words);
  Kokkos::View<std::uint32_t*, Mem> status(
      Kokkos::view_alloc(space, Kokkos::WithoutInitializing, "hullpoint::interior_hull::status"), n);
  SelectInteriorHull<Dim, MaxC, Cap, TargetX, SourceX, Mem> select{targets_x,
                                                                   sources_x,
                                                                   candidates,
                                                                   inputs.previous,
                                                                   inputs.shielding,
                                                                   inputs.target_flags,
                                                                   inputs.outward_normals,
                                                                   inputs.symmetry_planes,
                                                                   params,
                                                                   static_cast<const void*>(targets_x.data()) ==
                                                                       static_cast<const void*>(sources_x.data()),
                                                                   inputs.previous.size() > 0,
                                                                   inputs.target_flags.extent(0) > 0,
                                                                   inputs.shielding.size() > 0,
                                                                   inputs.outward_normals.extent(0) > 0,
                                                                   mask,
                                                                   status};
  Kokkos::parallel_for("hullpoint::interior_hull::select", Kokkos::RangePolicy<ExecSpace>(space, 0, n), select);
  neighbors_out = build_neighbor_list(space, n, MaskCount<Mem>{mask}, MaskFill<Mem>{mask, candidates},
                                      "hullpoint::interior_hull::neighbors");
  neighbors_out.status = status;
}

}  // namespace detail::hull

// MaxCandidates bounds the candidates of one target; MaxHullPoints bounds
// everything its hull sees (candidates, mirror images, shielding points,
// ghosts). Exceeding either sets `overflow` and selects nothing.
template <int MaxCandidates = 64, int MaxHullPoints = MaxCandidates + MaxCandidates / 2, class ExecSpace,
          class TargetX, class SourceX, class Mem>
void select_interior_hull(const ExecSpace& space, const TargetX& targets_x, const SourceX& sources_x,
                          const NeighborList<Mem>& candidates, const InteriorHullParams& params,
                          const InteriorHullInputs<Mem>& inputs, NeighborList<Mem>& neighbors_out) {
  static_assert(MaxCandidates >= 1 && MaxHullPoints >= MaxCandidates,
                "select_interior_hull: need 1 <= MaxCandidates <= MaxHullPoints");
  static_assert(static_cast<int>(TargetX::rank) == 2 && static_cast<int>(SourceX::rank) == 2,
                "select_interior_hull: positions are rank-2 Views (n, Dim)");
  static_assert(std::is_same<Mem, typename ExecSpace::memory_space>::value,
                "select_interior_hull: neighbor lists must live in the execution space's memory space");
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, TargetX);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, SourceX);
  ScopedRegion region("hullpoint::select_interior_hull");
  detail::hull::validate_params(params);
  const int n_t = static_cast<int>(targets_x.extent(0)), n_s = static_cast<int>(sources_x.extent(0));
  const int dim = static_cast<int>(targets_x.extent(1));
  const std::string where = "select_interior_hull: ";
  if (dim != 2 && dim != 3) throw Error(where + "targets_x has " + std::to_string(dim) + " columns; Dim must be 2 or 3");
  if (static_cast<int>(sources_x.extent(1)) != dim)
    throw Error(where + "sources_x has " + std::to_string(sources_x.extent(1)) + " columns, targets_x " +
                std::to_string(dim));
  if (candidates.size() != n_t)
    throw Error(where + "candidates cover " + std::to_string(candidates.size()) + " particles, targets_x has " +
                std::to_string(n_t));
  if (inputs.previous.size() != 0 && inputs.previous.size() != n_t)
    throw Error(where + "inputs.previous covers " + std::to_string(inputs.previous.size()) + " particles, expected " +
                std::to_string(n_t) + " or none");
  if (inputs.shielding.size() != 0 && inputs.shielding.size() != n_t)
    throw Error(where + "inputs.shielding covers " + std::to_string(inputs.shielding.size()) + " particles, expected " +
                std::to_string(n_t) + " or none");
  if (inputs.target_flags.extent(0) != 0 && static_cast<int>(inputs.target_flags.extent(0)) != n_t)
    throw Error(where + "inputs.target_flags has " + std::to_string(inputs.target_flags.extent(0)) +
                " entries, expected " + std::to_string(n_t) + " or none");
  if (inputs.outward_normals.extent(0) != 0 &&
      (static_cast<int>(inputs.outward_normals.extent(0)) != n_t ||
       static_cast<int>(inputs.outward_normals.extent(1)) != dim))
    throw Error(where + "inputs.outward_normals is (" + std::to_string(inputs.outward_normals.extent(0)) + ", " +
                std::to_string(inputs.outward_normals.extent(1)) + "), expected (" + std::to_string(n_t) + ", " +
                std::to_string(dim) + ") or empty");
  std::uint32_t allowed = 0;
  for (int a = 0; a < dim; ++a) allowed |= flags::symmetry(a);
  if (inputs.symmetry_planes & ~allowed)
    throw Error(where + "inputs.symmetry_planes holds bits other than flags::symmetry(a), a < " + std::to_string(dim));
  detail::hull::check_indices(space, candidates, n_s, "candidates");
  detail::hull::check_indices(space, inputs.previous, n_s, "inputs.previous");
  detail::hull::check_indices(space, inputs.shielding, n_t, "inputs.shielding");
  if (dim == 2)
    detail::hull::run_interior_hull<2, MaxCandidates, MaxHullPoints>(space, targets_x, sources_x, candidates, params,
                                                                     inputs, neighbors_out);
  else
    detail::hull::run_interior_hull<3, MaxCandidates, MaxHullPoints>(space, targets_x, sources_x, candidates, params,
                                                                     inputs, neighbors_out);
}

// Without optional inputs: isotropic first-step selection with the surface test.
template <int MaxCandidates = 64, int MaxHullPoints = MaxCandidates + MaxCandidates / 2, class ExecSpace,
          class TargetX, class SourceX, class Mem>
void select_interior_hull(const ExecSpace& space, const TargetX& targets_x, const SourceX& sources_x,
                          const NeighborList<Mem>& candidates, const InteriorHullParams& params,
                          NeighborList<Mem>& neighbors_out) {
  select_interior_hull<MaxCandidates, MaxHullPoints>(space, targets_x, sources_x, candidates, params,
                                                     InteriorHullInputs<Mem>{}, neighbors_out);
}

}  // namespace hullpoint
