#pragma once
// Per-target radius query over a CellList, as the count and fill functors of
// build_neighbor_list: both passes walk the same cells in the same order, and
// fill sorts its row, so the result does not depend on the binning order.

#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/kernels/detail/cell_list.hpp>
#include <hullpoint/kernels/detail/small_sort.hpp>

namespace hullpoint::detail {

template <int Dim, class Mem, class TargetX, class SourceX>
struct RadiusQuery {
  CellList<Dim, Mem> grid;
  TargetX targets_x;
  SourceX sources_x;
  double radius2;  // |x_i - x_j|^2 <= radius2 selects j
  double reach;    // half-width of the cell range: the radius plus rounding slack
  bool exclude_same_index;

  // Calls f(j) for every source j within the radius of target i.
  template <class F>
  KOKKOS_INLINE_FUNCTION void for_each(int i, F&& f) const {
    double xi[Dim];
    int lo[Dim], hi[Dim];
    for (int a = 0; a < Dim; ++a) {
      xi[a] = targets_x(i, a);
      lo[a] = grid.clamp_cell((xi[a] - reach - grid.origin[a]) / grid.cell_size, grid.cells[a]);
      hi[a] = grid.clamp_cell((xi[a] + reach - grid.origin[a]) / grid.cell_size, grid.cells[a]);
    }
    int c[Dim];
    if constexpr (Dim == 2) {
      for (c[1] = lo[1]; c[1] <= hi[1]; ++c[1])
        for (c[0] = lo[0]; c[0] <= hi[0]; ++c[0]) visit_cell(grid.linear_cell(c), i, xi, f);
    } else {
      static_assert(Dim == 3, "radius search supports 2 and 3 dimensions");
      for (c[2] = lo[2]; c[2] <= hi[2]; ++c[2])
        for (c[1] = lo[1]; c[1] <= hi[1]; ++c[1])
          for (c[0] = lo[0]; c[0] <= hi[0]; ++c[0]) visit_cell(grid.linear_cell(c), i, xi, f);
    }
  }

  template <class F>
  KOKKOS_INLINE_FUNCTION void visit_cell(int cell, int i, const double* xi, F& f) const {
    const int end = grid.cell_offsets(cell + 1);
    for (int k = grid.cell_offsets(cell); k < end; ++k) {
      const int j = grid.points(k);
      if (exclude_same_index && j == i) continue;
      double d2 = 0.0;
      for (int a = 0; a < Dim; ++a) {
        const double d = sources_x(j, a) - xi[a];
        d2 += d * d;
      }
      if (d2 <= radius2) f(j);
    }
  }
};

template <class Query>
struct CountWithin {
  Query query;
  KOKKOS_INLINE_FUNCTION int operator()(int i) const {
    int n = 0;
    query.for_each(i, [&](int) { ++n; });
    return n;
  }
};

template <class Query>
struct FillWithin {
  Query query;
  KOKKOS_INLINE_FUNCTION void operator()(int i, NeighborSlot slot) const {
    int k = 0;
    query.for_each(i, [&](int j) {
      if (k < slot.count) slot[k] = j;
      ++k;
    });
    heap_sort(slot.data, slot.count);
  }
};

}  // namespace hullpoint::detail
