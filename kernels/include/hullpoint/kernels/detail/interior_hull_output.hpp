#pragma once
// From per-target bit masks over the candidate lists to the CSR neighbor
// list (count, scan, fill), and the index check of the inputs.

#include <hullpoint/core/neighbor_list.hpp>

#include <cstdint>

namespace hullpoint::detail::hull {

KOKKOS_INLINE_FUNCTION int popcount64(std::uint64_t x) {
  x = x - ((x >> 1) & 0x5555555555555555ULL);
  x = (x & 0x3333333333333333ULL) + ((x >> 2) & 0x3333333333333333ULL);
  x = (x + (x >> 4)) & 0x0F0F0F0F0F0F0F0FULL;
  return static_cast<int>((x * 0x0101010101010101ULL) >> 56);
}

template <class Mem>
using SelectionMask = Kokkos::View<std::uint64_t**, Kokkos::LayoutRight, Mem>;

template <class Mem>
struct MaskCount {
  SelectionMask<Mem> mask;
  KOKKOS_INLINE_FUNCTION int operator()(int i) const {
    int c = 0;
    for (int k = 0; k < static_cast<int>(mask.extent(1)); ++k) c += popcount64(mask(i, k));
    return c;
  }
};

// Writes the selected source indices of target i, sorted ascending.
template <class Mem>
struct MaskFill {
  SelectionMask<Mem> mask;
  NeighborList<Mem> candidates;
  KOKKOS_INLINE_FUNCTION void operator()(int i, NeighborSlot slot) const {
    const int c0 = candidates.offsets(i);
    int m = 0;
    for (int k = 0; k < static_cast<int>(mask.extent(1)); ++k) {
      std::uint64_t bits = mask(i, k);
      while (bits) {
        const int b = popcount64((bits & (~bits + 1)) - 1);  // index of the lowest set bit
        bits &= bits - 1;
        const int j = candidates.indices(c0 + 64 * k + b);
        int u = m++;
        while (u > 0 && slot[u - 1] > j) {
          slot[u] = slot[u - 1];
          --u;
        }
        slot[u] = j;
      }
    }
  }
};

// Smallest list owner whose list holds an index outside [0, bound); n if none.
template <class Mem>
struct FirstBadIndex {
  NeighborList<Mem> list;
  int bound;
  KOKKOS_INLINE_FUNCTION void operator()(int i, int& first) const {
    for (int k = list.offsets(i); k < list.offsets(i + 1); ++k) {
      const int j = list.indices(k);
      if (j < 0 || j >= bound) {
        if (i < first) first = i;
        return;
      }
    }
  }
};

}  // namespace hullpoint::detail::hull
