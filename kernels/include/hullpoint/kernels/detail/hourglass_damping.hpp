#pragma once
// Hourglass damping of the dual scheme (HourglassParams). The linear fit at
// a stress point s leaves a residual at each velocity neighbour j,
//   r_sj = u_j - u_s - L_s x_sj ,
// which on a four- (2-D) or eight-point (3-D) cell is exactly the
// hourglass pattern that neither the fitted gradient nor Q sees (METHOD.md
// 4.5). The damping pushes each neighbour against its residual,
//   F_sj = -m_s nu_s w^_j r_sj ,  nu_s = (linear c_s + quadratic |r|_s) / l_s ,
// with w^ the fit's weights normalised to sum 1, |r|_s their w^-mean
// residual and l_s the mean neighbour distance. The residual of a weighted
// least-squares fit is orthogonal to its basis: sum_j w_j r_sj = 0 and
// sum_j w_j r_sj x_sj^T = 0. So the forces of one stress point have no net
// momentum nor moment, a linear field feels nothing, and the work they do,
// -m_s nu_s sum_j w^_j |r_sj|^2, is given to s as heat: total energy is
// kept exactly. Mirror images (stress points on symmetry planes) pass
// their force, reflected, to the real point.
//
// The forces are summed per velocity point over the transpose of the
// augmented stress -> velocity list, in a fixed order, so the result does
// not depend on the thread count.

#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/core/views.hpp>
#include <hullpoint/kernels/detail/symmetry_mirrors.hpp>
#include <hullpoint/kernels/dual_hydro.hpp>
#include <hullpoint/kernels/mls_weights.hpp>

#include <string>

namespace hullpoint::detail {

template <class Mem>
struct HourglassWork {
  VectorView<Mem> edge_force;       // per entry of the augmented list, (nnz, dim)
  ScalarView<Mem> edge_weight;      // the fit's weight of each entry, normalised in pass 2
  ScalarView<Mem> heat;             // per stress point: the work rate given as heat
  Kokkos::View<int*, Mem> t_off;    // transpose: velocity point -> its entries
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
void build_hourglass_transpose(const ExecSpace& space, const SymmetryMirrors<Mem>& m, HourglassWork<Mem>& w) {
  const int n_v = m.n_v, nnz = m.list.nnz(), n_s = m.list.size();
  const std::string l = "hullpoint::dual_hydro::hourglass";
  if (w.t_off.extent(0) != static_cast<std::size_t>(n_v + 1)) {
    w.t_off = Kokkos::View<int*, Mem>(l + "::t_off", n_v + 1);
    w.cursor = Kokkos::View<int*, Mem>(l + "::cursor", n_v);
  }
  if (w.t_entry.extent(0) != static_cast<std::size_t>(nnz)) {
    w.t_entry = Kokkos::View<int*, Mem>(Kokkos::view_alloc(space, Kokkos::WithoutInitializing, l + "::t_entry"), nnz);
    w.edge_force = VectorView<Mem>(Kokkos::view_alloc(space, Kokkos::WithoutInitializing, l + "::edge_force"), nnz,
                                   m.x.extent(1));
    w.edge_weight = ScalarView<Mem>(Kokkos::view_alloc(space, Kokkos::WithoutInitializing, l + "::edge_weight"), nnz);
  }
  const auto t_off = w.t_off, cursor = w.cursor, t_entry = w.t_entry, source = m.source;
  const auto idx = m.list.indices;
  Kokkos::deep_copy(space, t_off, 0);
  Kokkos::deep_copy(space, cursor, 0);
  Kokkos::parallel_for(
      "hullpoint::dual_hydro::hourglass::count", Kokkos::RangePolicy<ExecSpace>(space, 0, nnz),
      KOKKOS_LAMBDA(int k) { Kokkos::atomic_add(&t_off(real_point(source, n_v, idx(k)) + 1), 1); });
  Kokkos::parallel_scan(
      "hullpoint::dual_hydro::hourglass::scan", Kokkos::RangePolicy<ExecSpace>(space, 0, n_v + 1),
      KOKKOS_LAMBDA(int i, int& partial, bool final) {
        partial += t_off(i);
        if (final) t_off(i) = partial;
      });
  Kokkos::parallel_for(
      "hullpoint::dual_hydro::hourglass::fill", Kokkos::RangePolicy<ExecSpace>(space, 0, nnz), KOKKOS_LAMBDA(int k) {
        const int j = real_point(source, n_v, idx(k));
        t_entry(t_off(j) + Kokkos::atomic_fetch_add(&cursor(j), 1)) = k;
      });
  // Rows hold a handful of entries: an insertion sort fixes the order.
  Kokkos::parallel_for(
      "hullpoint::dual_hydro::hourglass::sort", Kokkos::RangePolicy<ExecSpace>(space, 0, n_v), KOKKOS_LAMBDA(int j) {
        for (int a = t_off(j) + 1; a < t_off(j + 1); ++a) {
          const int key = t_entry(a);
          int b = a - 1;
          for (; b >= t_off(j) && t_entry(b) > key; --b) t_entry(b + 1) = t_entry(b);
          t_entry(b + 1) = key;
        }
      });
  if (w.heat.extent(0) != static_cast<std::size_t>(n_s)) w.heat = ScalarView<Mem>(l + "::heat", n_s);
}

// Per stress point: the residual forces on its (augmented) neighbours and
// the heat. L is the MLS gradient through u_s (in-plane part, a * dim + b).
template <int Dim, class ExecSpace, class Mem, class SX, class US, class L, class C, class MS>
void hourglass_forces(const ExecSpace& space, const SX& sx, const US& us, const L& grad, const C& c, const MS& ms,
                      const SymmetryMirrors<Mem>& m, const MlsParams& mls, const HourglassParams& hg,
                      HourglassWork<Mem>& w) {
  const auto off = m.list.offsets, idx = m.list.indices;
  const auto vx = m.x, vu = m.u, force = w.edge_force;
  const auto heat = w.heat, weight = w.edge_weight;
  const double tol2 = mls.coincident_tolerance * mls.coincident_tolerance;
  Kokkos::parallel_for(
      "hullpoint::dual_hydro::hourglass::forces", Kokkos::RangePolicy<ExecSpace>(space, 0, m.list.size()),
      KOKKOS_LAMBDA(int s) {
        double r2_max = 0.0, l_sum = 0.0;
        for (int k = off(s); k < off(s + 1); ++k) {
          double r2 = 0.0;
          for (int a = 0; a < Dim; ++a) r2 += (vx(idx(k), a) - sx(s, a)) * (vx(idx(k), a) - sx(s, a));
          r2_max = math::max(r2_max, r2);
          l_sum += math::sqrt(r2);
        }
        // Pass 1: weights and residuals' weighted mean square.
        double w_sum = 0.0, res2 = 0.0;
        for (int k = off(s); k < off(s + 1); ++k) {
          double x[Dim], r[Dim], r2 = 0.0;
          for (int a = 0; a < Dim; ++a) {
            x[a] = vx(idx(k), a) - sx(s, a);
            r2 += x[a] * x[a];
          }
          const double q2 = r2_max > 0.0 ? r2 / r2_max : 0.0;
          const double wk = q2 > tol2 ? mls_weight(mls.weight, mls.kernel_support, q2) : 0.0;
          double rr = 0.0;
          for (int a = 0; a < Dim; ++a) {
            r[a] = vu(idx(k), a) - us(s, a);
            for (int b = 0; b < Dim; ++b) r[a] -= grad(s, a * Dim + b) * x[b];
            rr += r[a] * r[a];
            force(k, a) = r[a];  // the residual, scaled in pass 2
          }
          weight(k) = wk;
          w_sum += wk;
          res2 += wk * rr;
        }
        const int n = off(s + 1) - off(s);
        const double ell = n > 0 ? l_sum / n : 0.0;
        double nu = 0.0;
        if (w_sum > 0.0 && ell > 0.0) {
          res2 /= w_sum;
          nu = (hg.linear * c(s) + hg.quadratic * math::sqrt(res2)) / ell;
        }
        // Pass 2: F = -m nu w^ r, with the weights of pass 1.
        const double scale = w_sum > 0.0 ? -ms(s) * nu / w_sum : 0.0;
        for (int k = off(s); k < off(s + 1); ++k)
          for (int a = 0; a < Dim; ++a) force(k, a) *= scale * weight(k);
        heat(s) = nu * res2;  // per unit mass of s
      });
}

// Acceleration of each real velocity point from per-entry forces (nnz, dim)
// on the augmented list, a mirror image's reflected, summed over the
// transpose in its fixed order.
template <int Dim, class ExecSpace, class Mem, class MV, class Acc>
void add_entry_acceleration(const ExecSpace& space, const SymmetryMirrors<Mem>& m, const HourglassWork<Mem>& w,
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

// Acceleration of each real velocity point from the hourglass forces on its entries.
template <int Dim, class ExecSpace, class Mem, class MV, class Acc>
void add_hourglass_acceleration(const ExecSpace& space, const SymmetryMirrors<Mem>& m, const HourglassWork<Mem>& w,
                                const MV& mv, const Acc& acc) {
  add_entry_acceleration<Dim>(space, m, w, w.edge_force, mv, acc);
}

}  // namespace hullpoint::detail
