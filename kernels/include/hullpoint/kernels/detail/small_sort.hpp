#pragma once
// In-place sorts of a short index array on the device, no scratch, no
// recursion. heap_sort stays O(k log k) when a radius larger than the domain
// makes one row hold every particle; insertion_sort is the faster one for
// input made of ascending runs (the neighbour walks' visit order: 1.23x on
// candidate_walk/3d) or of a handful of entries.

#include <Kokkos_Core.hpp>

namespace hullpoint::detail {

KOKKOS_INLINE_FUNCTION void sift_down(int* a, int root, int end) {
  while (true) {
    int child = 2 * root + 1;
    if (child >= end) return;
    if (child + 1 < end && a[child] < a[child + 1]) ++child;
    if (!(a[root] < a[child])) return;
    const int t = a[root];
    a[root] = a[child];
    a[child] = t;
    root = child;
  }
}

// Ascending order of a[0..n).
KOKKOS_INLINE_FUNCTION void heap_sort(int* a, int n) {
  for (int start = n / 2 - 1; start >= 0; --start) sift_down(a, start, n);
  for (int end = n - 1; end > 0; --end) {
    const int t = a[0];
    a[0] = a[end];
    a[end] = t;
    sift_down(a, 0, end);
  }
}

// Ascending order of a[0..n).
KOKKOS_INLINE_FUNCTION void insertion_sort(int* a, int n) {
  for (int i = 1; i < n; ++i) {
    const int key = a[i];
    int j = i - 1;
    for (; j >= 0 && a[j] > key; --j) a[j + 1] = a[j];
    a[j + 1] = key;
  }
}

}  // namespace hullpoint::detail
