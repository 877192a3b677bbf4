#pragma once
// Candidates of the next neighbor update from the previous neighbors
// (METHOD 2.1, N1): the previous neighbors plus the neighbors of neighbors,
// walked through the dual lists, every row sorted and free of repeats.

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/kernels/detail/unique_walk.hpp>

#include <Kokkos_Core.hpp>

#include <string>

namespace hullpoint {

namespace detail {

// i -> N(i) -> (each v) M(v) -> (each s') N(s'), plus N(i) itself.
// Most s' are reached through several v, so the walk first collects the
// distinct s' and then visits each N(s') once, which on the apps' lists
// halves the visits (the same set of indices results). A row with more
// distinct s' than second_capacity takes the plain walk.
template <class Mem>
struct DualNeighborWalk {
  static constexpr int second_capacity = 64;
  NeighborList<Mem> target_to_source;
  NeighborList<Mem> source_to_target;

  template <class F>
  KOKKOS_INLINE_FUNCTION void operator()(int i, F&& f) const {
    const auto& ts = target_to_source;
    const auto& st = source_to_target;
    const auto visit_row = [&](int s) {
      for (int c = ts.offsets(s); c < ts.offsets(s + 1); ++c) f(ts.indices(c));
    };
    UniqueIndexSet<second_capacity> second;
    for (int a = ts.offsets(i); a < ts.offsets(i + 1); ++a) {
      const int v = ts.indices(a);
      f(v);
      for (int b = st.offsets(v); b < st.offsets(v + 1); ++b) second.insert(st.indices(b));
    }
    if (!second.overflow) {
      for (int k = 0; k < second.size; ++k) visit_row(second.data[k]);
      return;
    }
    for (int a = ts.offsets(i); a < ts.offsets(i + 1); ++a) {
      const int v = ts.indices(a);
      for (int b = st.offsets(v); b < st.offsets(v + 1); ++b) visit_row(st.indices(b));
    }
  }
};

// i -> N(i) -> (each j) N(j), without i itself.
template <class Mem>
struct CollocatedNeighborWalk {
  NeighborList<Mem> neighbors;

  template <class F>
  KOKKOS_INLINE_FUNCTION void operator()(int i, F&& f) const {
    const auto& nl = neighbors;
    for (int a = nl.offsets(i); a < nl.offsets(i + 1); ++a) {
      const int j = nl.indices(a);
      if (j != i) f(j);
      for (int b = nl.offsets(j); b < nl.offsets(j + 1); ++b) {
        const int k = nl.indices(b);
        if (k != i) f(k);
      }
    }
  }
};

// Every index of `list` must address a particle of a set of `bound`.
template <class ExecSpace, class Mem>
void require_indices_below(const ExecSpace& space, const NeighborList<Mem>& list, int bound, const std::string& what) {
  const int nnz = list.nnz();
  if (nnz == 0) return;
  auto indices = list.indices;
  Kokkos::MinMaxScalar<int> range;
  Kokkos::parallel_reduce(
      "hullpoint::check_indices", Kokkos::RangePolicy<ExecSpace>(space, 0, nnz),
      KOKKOS_LAMBDA(int k, Kokkos::MinMaxScalar<int>& r) {
        const int j = indices(k);
        if (j < r.min_val) r.min_val = j;
        if (j > r.max_val) r.max_val = j;
      },
      Kokkos::MinMax<int>(range));
  if (range.min_val < 0 || range.max_val >= bound)
    throw Error(what + " holds index " + std::to_string(range.min_val < 0 ? range.min_val : range.max_val) +
                ", outside the " + std::to_string(bound) + " particles it refers to");
}

// First row of `list` that is not strictly ascending, or -1.
template <class ExecSpace, class Mem>
int first_unsorted_row(const ExecSpace& space, const NeighborList<Mem>& list) {
  const int n = list.size();
  if (n == 0) return -1;
  int first = n;
  const auto l = list;
  Kokkos::parallel_reduce(
      "hullpoint::check_sorted", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, int& f) {
        for (int a = l.offsets(i) + 1; a < l.offsets(i + 1); ++a)
          if (!(l.indices(a - 1) < l.indices(a)) && i < f) f = i;
      },
      Kokkos::Min<int>(first));
  return first < n ? first : -1;
}

template <class Mem>
struct CountMerged {
  NeighborList<Mem> a, b;
  KOKKOS_INLINE_FUNCTION int operator()(int i) const {
    int p = a.offsets(i), q = b.offsets(i), n = 0;
    const int pe = a.offsets(i + 1), qe = b.offsets(i + 1);
    while (p < pe || q < qe) {
      if (q == qe || (p < pe && a.indices(p) < b.indices(q))) ++p;
      else if (p == pe || b.indices(q) < a.indices(p)) ++q;
      else {
        ++p;
        ++q;
      }
      ++n;
    }
    return n;
  }
};

template <class Mem>
struct FillMerged {
  NeighborList<Mem> a, b;
  KOKKOS_INLINE_FUNCTION void operator()(int i, NeighborSlot slot) const {
    int p = a.offsets(i), q = b.offsets(i), n = 0;
    const int pe = a.offsets(i + 1), qe = b.offsets(i + 1);
    while ((p < pe || q < qe) && n < slot.count) {
      if (q == qe || (p < pe && a.indices(p) < b.indices(q))) slot[n++] = a.indices(p++);
      else if (p == pe || b.indices(q) < a.indices(p)) slot[n++] = b.indices(q++);
      else {
        slot[n++] = a.indices(p++);
        ++q;
      }
    }
  }
};

}  // namespace detail

// Dual sets: C(i) = N(i) ∪ ⋃_{v ∈ N(i)} ⋃_{s' ∈ M(v)} N(s'), where N =
// target_to_source (the previous neighbors of the targets, indices into the
// sources) and M = source_to_target (the previous neighbors of the sources,
// indices into the targets). Rows sorted, no repeats; no row is ever
// truncated (ScratchCapacity only sizes the fast path, see unique_walk.hpp).
// Throws hullpoint::Error if an index lies outside the other list's set.
template <int ScratchCapacity = 256, class ExecSpace, class Mem>
NeighborList<typename ExecSpace::memory_space> neighbors_of_neighbors(const ExecSpace& space,
                                                                     const NeighborList<Mem>& target_to_source,
                                                                     const NeighborList<Mem>& source_to_target) {
  static_assert(Kokkos::SpaceAccessibility<ExecSpace, Mem>::accessible,
                "hullpoint: neighbor lists are not accessible from the execution space");
  ScopedRegion region("hullpoint::neighbors_of_neighbors");
  detail::require_indices_below(space, target_to_source, source_to_target.size(),
                                "neighbors_of_neighbors: target_to_source");
  detail::require_indices_below(space, source_to_target, target_to_source.size(),
                                "neighbors_of_neighbors: source_to_target");
  const detail::DualNeighborWalk<Mem> walk{target_to_source, source_to_target};
  return build_neighbor_list(space, target_to_source.size(),
                             detail::CountUnique<ScratchCapacity, decltype(walk)>{walk},
                             detail::FillUnique<ScratchCapacity, decltype(walk)>{walk},
                             "hullpoint::neighbors_of_neighbors");
}

// One (collocated) set: C(i) = (N(i) ∪ ⋃_{j ∈ N(i)} N(j)) \ {i}.
template <int ScratchCapacity = 256, class ExecSpace, class Mem>
NeighborList<typename ExecSpace::memory_space> neighbors_of_neighbors(const ExecSpace& space,
                                                                     const NeighborList<Mem>& neighbors) {
  static_assert(Kokkos::SpaceAccessibility<ExecSpace, Mem>::accessible,
                "hullpoint: neighbor lists are not accessible from the execution space");
  ScopedRegion region("hullpoint::neighbors_of_neighbors");
  detail::require_indices_below(space, neighbors, neighbors.size(), "neighbors_of_neighbors: neighbors");
  const detail::CollocatedNeighborWalk<Mem> walk{neighbors};
  return build_neighbor_list(space, neighbors.size(), detail::CountUnique<ScratchCapacity, decltype(walk)>{walk},
                             detail::FillUnique<ScratchCapacity, decltype(walk)>{walk},
                             "hullpoint::neighbors_of_neighbors");
}

// Row-wise union of two candidate lists over the same particles (e.g. the
// walk above plus a radius search). Rows of both must be strictly ascending,
// as every hullpoint list is; the result is too. Status words start at ok.
template <class ExecSpace, class Mem>
NeighborList<typename ExecSpace::memory_space> merge_candidates(const ExecSpace& space, const NeighborList<Mem>& a,
                                                               const NeighborList<Mem>& b) {
  static_assert(Kokkos::SpaceAccessibility<ExecSpace, Mem>::accessible,
                "hullpoint: neighbor lists are not accessible from the execution space");
  ScopedRegion region("hullpoint::merge_candidates");
  if (a.size() != b.size())
    throw Error("merge_candidates: the lists cover " + std::to_string(a.size()) + " and " + std::to_string(b.size()) +
                " particles");
  if (const int row = detail::first_unsorted_row(space, a); row >= 0)
    throw Error("merge_candidates: row " + std::to_string(row) + " of the first list is not strictly ascending");
  if (const int row = detail::first_unsorted_row(space, b); row >= 0)
    throw Error("merge_candidates: row " + std::to_string(row) + " of the second list is not strictly ascending");
  return build_neighbor_list(space, a.size(), detail::CountMerged<Mem>{a, b}, detail::FillMerged<Mem>{a, b},
                             "hullpoint::merge_candidates");
}

}  // namespace hullpoint
