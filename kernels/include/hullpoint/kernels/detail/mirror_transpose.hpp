#pragma once
// The transpose of the augmented stress -> velocity list
// (symmetry_mirrors.hpp) onto the real velocity points, and the gather of
// per-entry forces through it: a mirror image's force is reflected back to
// its real point. Rows are sorted, so the sums run in a fixed order and do
// not depend on the thread count (no float atomics). The hourglass damping
// and the compatible stress force push through it.

#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/views.hpp>
#include <hullpoint/kernels/detail/small_sort.hpp>
#include <hullpoint/kernels/detail/symmetry_mirrors.hpp>

#include <string>

namespace hullpoint::detail {

template <class Mem>
struct MirrorTranspose {
  Kokkos::View<int*, Mem> t_off;    // velocity point -> its entries
  Kokkos::View<int*, Mem> t_entry;  // entries, ascending within a row
  Kokkos::View<int*, Mem> cursor;
};

// The real velocity point an entry of the augmented list stands for.
template <class Mem>
KOKKOS_INLINE_FUNCTION int real_point(const Kokkos::View<int*, Mem>& source, int n_v, int j) {
  return j < n_v ? j : source(j - n_v);
}

// Transpose of the augmented list onto the real velocity points.
template <class ExecSpace, class Mem>
void build_mirror_transpose(const ExecSpace& space, const SymmetryMirrors<Mem>& m, MirrorTranspose<Mem>& w) {
  const int n_v = m.n_v, nnz = m.list.nnz();
  const std::string l = "hullpoint::dual_hydro::transpose";
  if (w.t_off.extent(0) != static_cast<std::size_t>(n_v + 1)) {
    w.t_off = Kokkos::View<int*, Mem>(l + "::t_off", n_v + 1);
    w.cursor = Kokkos::View<int*, Mem>(l + "::cursor", n_v);
  }
  if (w.t_entry.extent(0) != static_cast<std::size_t>(nnz))
    w.t_entry = Kokkos::View<int*, Mem>(Kokkos::view_alloc(space, Kokkos::WithoutInitializing, l + "::t_entry"), nnz);
  const auto t_off = w.t_off, cursor = w.cursor, t_entry = w.t_entry, source = m.source;
  const auto idx = m.list.indices;
  Kokkos::deep_copy(space, t_off, 0);
  Kokkos::deep_copy(space, cursor, 0);
  Kokkos::parallel_for(
      "hullpoint::dual_hydro::transpose::count", Kokkos::RangePolicy<ExecSpace>(space, 0, nnz),
      KOKKOS_LAMBDA(int k) { Kokkos::atomic_add(&t_off(real_point(source, n_v, idx(k)) + 1), 1); });
  Kokkos::parallel_scan(
      "hullpoint::dual_hydro::transpose::scan", Kokkos::RangePolicy<ExecSpace>(space, 0, n_v + 1),
      KOKKOS_LAMBDA(int i, int& partial, bool final) {
        partial += t_off(i);
        if (final) t_off(i) = partial;
      });
  Kokkos::parallel_for(
      "hullpoint::dual_hydro::transpose::fill", Kokkos::RangePolicy<ExecSpace>(space, 0, nnz), KOKKOS_LAMBDA(int k) {
        const int j = real_point(source, n_v, idx(k));
        t_entry(t_off(j) + Kokkos::atomic_fetch_add(&cursor(j), 1)) = k;
      });
  // Rows hold a handful of entries: an insertion sort fixes the order.
  Kokkos::parallel_for(
      "hullpoint::dual_hydro::transpose::sort", Kokkos::RangePolicy<ExecSpace>(space, 0, n_v), KOKKOS_LAMBDA(int j) {
        insertion_sort(t_entry.data() + t_off(j), t_off(j + 1) - t_off(j));
      });
}

// Acceleration of each real velocity point from per-entry forces (nnz, dim)
// on the augmented list, a mirror image's reflected, summed over the
// transpose in its fixed order.
template <int Dim, class ExecSpace, class Mem, class MV, class Acc>
void add_entry_acceleration(const ExecSpace& space, const SymmetryMirrors<Mem>& m, const MirrorTranspose<Mem>& w,
                            const VectorView<Mem>& force, const MV& mv, const Acc& acc) {
  const auto t_off = w.t_off, t_entry = w.t_entry;
  const auto idx = m.list.indices, axes = m.axes;
  const int n_v = m.n_v;
  Kokkos::parallel_for(
      "hullpoint::dual_hydro::entry_force_gather", Kokkos::RangePolicy<ExecSpace>(space, 0, n_v),
      KOKKOS_LAMBDA(int j) {
        double f[Dim] = {};
        for (int p = t_off(j); p < t_off(j + 1); ++p) {
          const int k = t_entry(p);
          const int slot = idx(k);
          const int g = slot < n_v ? 0 : axes(slot - n_v);
          for (int a = 0; a < Dim; ++a) f[a] += ((g & (1 << a)) ? -1.0 : 1.0) * force(k, a);
        }
        if (mv(j) > 0.0)
          for (int a = 0; a < Dim; ++a) acc(j, a) += f[a] / mv(j);
      });
}

}  // namespace hullpoint::detail
