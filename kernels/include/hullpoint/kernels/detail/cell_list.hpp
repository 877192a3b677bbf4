#pragma once
// Uniform binning of a point set for radius queries: a bounding box (one
// parallel_reduce per axis), a grid of cells no smaller than the radius, and
// the point indices counting-sorted into cells (count, scan, fill). A query
// then visits the 3 x 3 (x 3) block of cells around the target.

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/format_number.hpp>
#include <hullpoint/core/kokkos_compat.hpp>

#include <Kokkos_Core.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace hullpoint::detail {

// Never more cells than this, whatever the radius: a tiny radius over a wide
// domain then gets cells wider than the radius instead of an absurd grid.
constexpr long long max_cells_total = 1LL << 24;

template <int Dim, class Mem>
struct CellList {
  double origin[Dim] = {};
  double cell_size = 1.0;
  int cells[Dim] = {};
  Kokkos::View<int*, Mem> cell_offsets;  // ncells + 1
  Kokkos::View<int*, Mem> points;        // point indices, grouped by cell

  // Cell coordinate of the scaled position v = (x - origin) / cell_size,
  // clamped into the grid (the clamp keeps queries exact: it is monotone).
  KOKKOS_INLINE_FUNCTION static int clamp_cell(double v, int n) {
    if (!(v > 0.0)) return 0;
    if (v >= static_cast<double>(n - 1)) return n - 1;
    return static_cast<int>(v);  // v >= 0: truncation is floor
  }

  KOKKOS_INLINE_FUNCTION int cell_coordinate(double x, int a) const {
    return clamp_cell((x - origin[a]) / cell_size, cells[a]);
  }

  KOKKOS_INLINE_FUNCTION int linear_cell(const int* c) const {
    int index = c[Dim - 1];
    for (int a = Dim - 2; a >= 0; --a) index = index * cells[a] + c[a];
    return index;
  }
};

// Largest k with k^Dim <= total.
inline int cells_per_axis_cap(long long total, int dim) {
  int k = static_cast<int>(std::floor(std::pow(static_cast<double>(total), 1.0 / dim)));
  auto power = [dim](long long b) {
    long long p = 1;
    for (int a = 0; a < dim; ++a) p *= b;
    return p;
  };
  while (power(k + 1) <= total) ++k;
  while (k > 1 && power(k) > total) --k;
  return k < 1 ? 1 : k;
}

template <int Dim, class ExecSpace, class PointX>
CellList<Dim, typename ExecSpace::memory_space> build_cell_list(const ExecSpace& space, const PointX& x,
                                                                double radius, const std::string& what) {
  using Mem = typename ExecSpace::memory_space;
  const int n = static_cast<int>(x.extent(0));
  CellList<Dim, Mem> grid;

  double extent_max = 0.0;
  double extent[Dim];
  for (int a = 0; a < Dim; ++a) {
    Kokkos::MinMaxScalar<double> box;
    box.min_val = 0.0;
    box.max_val = 0.0;
    if (n > 0) {
      Kokkos::parallel_reduce(
          "hullpoint::cell_list::bounding_box", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
          KOKKOS_LAMBDA(int j, Kokkos::MinMaxScalar<double>& v) {
            const double c = x(j, a);
            if (c < v.min_val) v.min_val = c;
            if (c > v.max_val) v.max_val = c;
          },
          Kokkos::MinMax<double>(box));
    }
    grid.origin[a] = box.min_val;
    extent[a] = box.max_val - box.min_val;
    if (!std::isfinite(extent[a]))
      throw Error(what + ": coordinate range of axis " + std::to_string(a) + " overflows a double");
    extent_max = extent[a] > extent_max ? extent[a] : extent_max;
  }

  const long long cap_total = std::min(max_cells_total, std::max(1LL, 2LL * n));
  const int cap_axis = cells_per_axis_cap(cap_total, Dim);
  grid.cell_size = std::max(radius, extent_max / cap_axis);
  long long ncells = 1;
  for (int a = 0; a < Dim; ++a) {
    const double k = std::floor(extent[a] / grid.cell_size) + 1.0;
    grid.cells[a] = k > cap_axis ? cap_axis : static_cast<int>(k);
    ncells *= grid.cells[a];
  }

  grid.cell_offsets = Kokkos::View<int*, Mem>(Kokkos::view_alloc(space, "hullpoint::cell_list::cell_offsets"),
                                              static_cast<std::size_t>(ncells + 1));
  grid.points = Kokkos::View<int*, Mem>(Kokkos::view_alloc(space, Kokkos::WithoutInitializing, "hullpoint::cell_list::points"),
                                        static_cast<std::size_t>(n));
  if (n == 0) return grid;

  Kokkos::View<int*, Mem> cell_of(Kokkos::view_alloc(space, Kokkos::WithoutInitializing, "hullpoint::cell_list::cell_of"),
                                  static_cast<std::size_t>(n));
  auto offsets = grid.cell_offsets;
  const auto g = grid;  // copied into the kernels; its Views are shared
  Kokkos::parallel_for(
      "hullpoint::cell_list::count", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int j) {
        int c[Dim];
        for (int a = 0; a < Dim; ++a) c[a] = g.cell_coordinate(x(j, a), a);
        const int cell = g.linear_cell(c);
        cell_of(j) = cell;
        Kokkos::atomic_add(&offsets(cell + 1), 1);  // atomic_increment is deprecated in 4.x
      });
  Kokkos::parallel_scan(
      "hullpoint::cell_list::scan", Kokkos::RangePolicy<ExecSpace>(space, 0, static_cast<int>(ncells + 1)),
      KOKKOS_LAMBDA(int c, int& partial, bool final) {
        partial += offsets(c);
        if (final) offsets(c) = partial;
      });
  Kokkos::View<int*, Mem> cursor(Kokkos::view_alloc(space, Kokkos::WithoutInitializing, "hullpoint::cell_list::cursor"),
                                 static_cast<std::size_t>(ncells + 1));
  Kokkos::deep_copy(space, cursor, offsets);
  auto points = grid.points;
  Kokkos::parallel_for(
      "hullpoint::cell_list::fill", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int j) {
        points(Kokkos::atomic_fetch_add(&cursor(cell_of(j)), 1)) = j;
      });
  return grid;
}

// Index of the first particle with a NaN or Inf coordinate, or -1.
template <class ExecSpace, class PointX>
int first_non_finite(const ExecSpace& space, const PointX& x) {
  const int n = static_cast<int>(x.extent(0));
  const int dim = static_cast<int>(x.extent(1));
  int first = n;
  if (n > 0) {
    Kokkos::parallel_reduce(
        "hullpoint::check_finite", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
        KOKKOS_LAMBDA(int i, int& f) {
          for (int a = 0; a < dim; ++a)
            if (!math::isfinite(x(i, a)) && i < f) f = i;
        },
        Kokkos::Min<int>(first));
  }
  return first < n ? first : -1;
}

// "(x, y[, z])" of one particle, copied to the host for an error message.
template <class PointX>
std::string describe_point(const PointX& x, int i) {
  std::string s = "(";
  for (int a = 0; a < static_cast<int>(x.extent(1)); ++a) {
    double v = 0.0;
    Kokkos::deep_copy(v, Kokkos::subview(x, i, a));
    s += (a ? ", " : "") + format_number(v);
  }
  return s + ")";
}

}  // namespace hullpoint::detail
