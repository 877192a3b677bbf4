#pragma once
// The sorted set of distinct indices a walk visits, as the count and fill
// functors of build_neighbor_list. A walk is a functor with
//   template <class F> KOKKOS_INLINE_FUNCTION void operator()(int i, F&& f) const
// that calls f(j) for every index reached from particle i (repeats allowed).
//
// Fast path: insertion into a sorted per-thread array of Capacity entries.
// A row with more distinct indices than that is not truncated: it is redone
// by repeated minimum search (no scratch, O(distinct x visits)), so Capacity
// is a performance setting, never a limit on the result.

#include <hullpoint/core/neighbor_list.hpp>

#include <Kokkos_Core.hpp>

#include <climits>

namespace hullpoint::detail {

template <int Capacity>
struct SortedIndexSet {
  int data[Capacity];
  int size = 0;
  bool overflow = false;

  KOKKOS_INLINE_FUNCTION void insert(int v) {
    int lo = 0, hi = size;  // first position with data[pos] >= v
    while (lo < hi) {
      const int mid = (lo + hi) / 2;
      if (data[mid] < v) lo = mid + 1;
      else hi = mid;
    }
    if (lo < size && data[lo] == v) return;
    if (size == Capacity) {
      overflow = true;
      return;
    }
    for (int k = size; k > lo; --k) data[k] = data[k - 1];
    data[lo] = v;
    ++size;
  }
};

// Smallest index the walk from i visits that is greater than `after`, or
// INT_MAX when there is none.
template <class Walk>
KOKKOS_INLINE_FUNCTION int next_visited(const Walk& walk, int i, int after) {
  int next = INT_MAX;
  walk(i, [&](int j) {
    if (j > after && j < next) next = j;
  });
  return next;
}

template <int Capacity, class Walk>
struct CountUnique {
  Walk walk;
  KOKKOS_INLINE_FUNCTION int operator()(int i) const {
    SortedIndexSet<Capacity> set;
    walk(i, [&](int j) { set.insert(j); });
    if (!set.overflow) return set.size;
    int n = 0;
    for (int j = next_visited(walk, i, -1); j != INT_MAX; j = next_visited(walk, i, j)) ++n;
    return n;
  }
};

template <int Capacity, class Walk>
struct FillUnique {
  Walk walk;
  KOKKOS_INLINE_FUNCTION void operator()(int i, NeighborSlot slot) const {
    SortedIndexSet<Capacity> set;
    walk(i, [&](int j) { set.insert(j); });
    if (!set.overflow) {
      for (int k = 0; k < set.size && k < slot.count; ++k) slot[k] = set.data[k];
      return;
    }
    int k = 0;
    for (int j = next_visited(walk, i, -1); j != INT_MAX && k < slot.count; j = next_visited(walk, i, j)) slot[k++] = j;
  }
};

}  // namespace hullpoint::detail
