#pragma once
// Radius search with a cell list (METHOD 2.1, initial step): for every target
// i, the sources j with |x_i - x_j| <= radius, sorted by index. Serves one
// set (pass the same View twice and exclude_same_index = true) and two sets
// (the dual velocity/stress points).

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/format_number.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/core/views.hpp>
#include <hullpoint/kernels/detail/cell_list.hpp>
#include <hullpoint/kernels/detail/radius_query.hpp>

#include <cmath>
#include <string>

namespace hullpoint {

namespace detail {

template <int Dim, class ExecSpace, class TargetX, class SourceX>
NeighborList<typename ExecSpace::memory_space> radius_candidates_in(const ExecSpace& space, const TargetX& targets_x,
                                                                   const SourceX& sources_x, double radius,
                                                                   bool exclude_same_index) {
  using Mem = typename ExecSpace::memory_space;
  RadiusQuery<Dim, Mem, TargetX, SourceX> query{
      build_cell_list<Dim>(space, sources_x, radius, "radius_candidates"), targets_x, sources_x, radius * radius,
      // A source accepted by the distance test may lie a few ulps beyond the
      // radius along one axis; the slack keeps its cell inside the range.
      radius * (1.0 + 1e-10), exclude_same_index};
  return build_neighbor_list(space, static_cast<int>(targets_x.extent(0)), CountWithin<decltype(query)>{query},
                             FillWithin<decltype(query)>{query}, "hullpoint::radius_candidates");
}

}  // namespace detail

// Candidates of every target: the sources within `radius` (inclusive), each
// row sorted by source index. exclude_same_index drops j == i (use it when
// targets_x and sources_x are the same set). Positions are (n, Dim) Views
// with Dim 2 or 3. Throws hullpoint::Error for a radius that is not positive
// and finite, mismatched or unsupported dimensions, or a non-finite
// coordinate (naming the particle).
template <class ExecSpace, class TargetX, class SourceX>
NeighborList<typename ExecSpace::memory_space> radius_candidates(const ExecSpace& space, const TargetX& targets_x,
                                                                const SourceX& sources_x, double radius,
                                                                bool exclude_same_index) {
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, TargetX);
  HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, SourceX);
  static_assert(static_cast<int>(TargetX::rank) == 2, "radius_candidates: targets_x must be an (n, Dim) View");
  static_assert(static_cast<int>(SourceX::rank) == 2, "radius_candidates: sources_x must be an (n, Dim) View");
  ScopedRegion region("hullpoint::radius_candidates");

  if (!(radius > 0.0) || !std::isfinite(radius))
    throw Error("radius_candidates: radius must be positive and finite, got " + format_number(radius));
  const int dim = static_cast<int>(targets_x.extent(1));
  if (dim != 2 && dim != 3)
    throw Error("radius_candidates: targets_x has " + std::to_string(dim) + " coordinates per particle; expected 2 or 3");
  if (static_cast<int>(sources_x.extent(1)) != dim)
    throw Error("radius_candidates: targets_x has " + std::to_string(dim) + " coordinates per particle but sources_x has " +
                std::to_string(sources_x.extent(1)));
  if (targets_x.extent(0) > 2147483647u || sources_x.extent(0) > 2147483647u)
    throw Error("radius_candidates: too many particles for int indices");

  const bool same_view = static_cast<const void*>(targets_x.data()) == static_cast<const void*>(sources_x.data()) &&
                         targets_x.extent(0) == sources_x.extent(0);
  if (const int bad = detail::first_non_finite(space, targets_x); bad >= 0)
    throw Error("radius_candidates: targets_x particle " + std::to_string(bad) + " has a non-finite coordinate " +
                detail::describe_point(targets_x, bad));
  if (!same_view) {
    if (const int bad = detail::first_non_finite(space, sources_x); bad >= 0)
      throw Error("radius_candidates: sources_x particle " + std::to_string(bad) + " has a non-finite coordinate " +
                  detail::describe_point(sources_x, bad));
  }

  if (dim == 2) return detail::radius_candidates_in<2>(space, targets_x, sources_x, radius, exclude_same_index);
  return detail::radius_candidates_in<3>(space, targets_x, sources_x, radius, exclude_same_index);
}

}  // namespace hullpoint
