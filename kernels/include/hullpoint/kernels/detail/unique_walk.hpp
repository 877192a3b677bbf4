#pragma once
// The sorted set of distinct indices a walk visits, as the count and fill
// functors of build_neighbor_list. A walk is a functor with
//   template <class F> KOKKOS_INLINE_FUNCTION void operator()(int i, F&& f) const
// that calls f(j) for every index reached from particle i (repeats allowed).
//
// Fast path: a per-thread hash set of Capacity entries; the fill sorts the
// distinct indices once at the end. A row with more distinct indices than
// that is not truncated: it is redone by repeated minimum search (no
// scratch, O(distinct x visits)), so Capacity is a performance setting,
// never a limit on the result.

#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/kernels/detail/small_sort.hpp>

#include <Kokkos_Core.hpp>

#include <climits>

namespace hullpoint::detail {

// The smallest power of two >= n, and its exponent.
constexpr int ceil_pow2(int n) { return n <= 1 ? 1 : 2 * ceil_pow2((n + 1) / 2); }
constexpr int log2_exact(int n) { return n <= 1 ? 0 : 1 + log2_exact(n / 2); }

// The distinct indices a walk visits, in first-visit order. A walk visits
// each index many times (a hundred or so distinct ones in 3-D, several
// hundred visits), so membership goes through an open-addressing table at
// most half full: one or two probes per visit, instead of a binary search
// (mispredicted branches) and a shift per new entry into a sorted array.
// Indices are >= 0 (the callers check them first).
template <int Capacity>
struct UniqueIndexSet {
  static_assert(Capacity >= 1, "UniqueIndexSet: Capacity >= 1");
  static constexpr int table_size = ceil_pow2(2 * Capacity);
  static constexpr int table_bits = log2_exact(table_size);
  int data[Capacity];
  int table[table_size];  // -1: empty
  int size = 0;
  bool overflow = false;

  KOKKOS_INLINE_FUNCTION UniqueIndexSet() {
    for (int k = 0; k < table_size; ++k) table[k] = -1;
  }

  KOKKOS_INLINE_FUNCTION void insert(int v) {
    // Fibonacci hashing (the product's top bits) spreads both runs of
    // consecutive indices and lattice strides over the table.
    unsigned h = (static_cast<unsigned>(v) * 2654435769u) >> (32 - table_bits);
    for (;;) {
      const int t = table[h];
      if (t == v) return;
      if (t < 0) break;
      h = (h + 1) & static_cast<unsigned>(table_size - 1);
    }
    if (size == Capacity) {
      overflow = true;
      return;
    }
    table[h] = v;
    data[size++] = v;
  }

  // data[0, size) ascending. The rows a walk visits are each sorted, so the
  // distinct indices arrive in ascending runs: insertion sort's best case.
  KOKKOS_INLINE_FUNCTION void sort() { insertion_sort(data, size); }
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
    UniqueIndexSet<Capacity> set;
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
    UniqueIndexSet<Capacity> set;
    walk(i, [&](int j) { set.insert(j); });
    if (!set.overflow) {
      set.sort();
      for (int k = 0; k < set.size && k < slot.count; ++k) slot[k] = set.data[k];
      return;
    }
    int k = 0;
    for (int j = next_visited(walk, i, -1); j != INT_MAX && k < slot.count; j = next_visited(walk, i, j)) slot[k++] = j;
  }
};

}  // namespace hullpoint::detail
