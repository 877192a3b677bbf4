#pragma once
// Rank check and fallback of METHOD 2.6, step 2: while the selected offsets
// cannot carry the fit, add the nearest remaining candidates by distance in
// xi-space, a whole distance shell (and duplicate group) at a time so that
// symmetric configurations stay symmetric and input order never matters.
// The matrices are those of the default W1 weights (w = 1/r^2): B of (M9)
// for the linear fit, the centred C of (M4) for the affine one.

#include <hullpoint/core/mat.hpp>
#include <hullpoint/core/sym_eigen.hpp>
#include <hullpoint/kernels/interior_hull_params.hpp>

namespace hullpoint::detail::hull {

// kappa(S) <= kappa_max for a symmetric positive semi-definite S.
template <int Dim>
KOKKOS_INLINE_FUNCTION bool well_conditioned(const Mat<Dim>& S, double kappa_max) {
  const double tr = trace(S);
  if (!(tr > 0.0)) return false;
  double det;
  if constexpr (Dim == 2) det = S(0, 0) * S(1, 1) - S(0, 1) * S(1, 0);
  else
    det = S(0, 0) * (S(1, 1) * S(2, 2) - S(1, 2) * S(2, 1)) - S(0, 1) * (S(1, 0) * S(2, 2) - S(1, 2) * S(2, 0)) +
          S(0, 2) * (S(1, 0) * S(2, 1) - S(1, 1) * S(2, 0));
  // lambda_min / lambda_max >= det / tr^Dim: settles the common case cheaply.
  double trd = tr;
  for (int k = 1; k < Dim; ++k) trd *= tr;
  if (det >= trd / kappa_max) return true;
  const SymEigen<Dim> e = sym_eigen(S);
  return e.lambda[0] > 0.0 && e.lambda[Dim - 1] * kappa_max >= e.lambda[0];
}

// Accumulates w x x^T and w x (w = 1/r^2) of one offset.
template <int Dim>
KOKKOS_INLINE_FUNCTION void add_weighted(const double* x, Mat<Dim>& B, double* m, double& W) {
  double r2 = 0.0;
  for (int a = 0; a < Dim; ++a) r2 += x[a] * x[a];
  const double w = 1.0 / r2;
  for (int a = 0; a < Dim; ++a) {
    m[a] += w * x[a];
    for (int b = 0; b < Dim; ++b) B(a, b) += w * x[a] * x[b];
  }
  W += w;
}

// The offset of slot s seen through mirror group g (g = 0: itself); false
// for an image at i itself, which carries nothing.
template <int Dim>
KOKKOS_INLINE_FUNCTION bool fit_offset(const double* x, int g, const double* xi, double* v) {
  double r2 = 0.0;
  for (int a = 0; a < Dim; ++a) {
    v[a] = (g & (1 << a)) ? -x[a] - 2.0 * xi[a] : x[a];
    r2 += v[a] * v[a];
  }
  return g == 0 || r2 > 0.0;
}

// The fit sees the selected offsets and, where symmetry planes are active
// (bit a of `planes`), their mirror images about the planes through the
// origin of coordinates; xi is the target's position. The sums run over the
// slots in `order` (canonical order, by_distance below), so that their
// round-off, and any decision at the threshold, never depends on list order.
template <int Dim>
KOKKOS_INLINE_FUNCTION bool rank_sufficient(const double (*x)[Dim], const int* order, int nd, const bool* sel,
                                            int planes, const double* xi, RankRequirement req, double kappa_max) {
  if (req == RankRequirement::none) return true;
  Mat<Dim> B = Mat<Dim>::zero();
  double W = 0.0, m[Dim];
  for (int a = 0; a < Dim; ++a) m[a] = 0.0;
  int count = 0;
  for (int t = 0; t < nd; ++t) {
    const int s = order[t];
    if (!sel[s]) continue;
    for (int g = 0; g < (1 << Dim); ++g) {
      double v[Dim];
      if ((g & ~planes) || !fit_offset<Dim>(x[s], g, xi, v)) continue;
      add_weighted<Dim>(v, B, m, W);
      ++count;
    }
  }
  if (req == RankRequirement::linear) return count >= Dim && well_conditioned(B, kappa_max);
  if (count < Dim + 1) return false;
  // C = sum w (v - xbar)(v - xbar)^T, xbar = m / W, in a second pass: the
  // one-pass B - W xbar xbar^T keeps no digits of C when the points cluster
  // far from i (unit-size terms, C of the size of their spread squared).
  double xbar[Dim];
  for (int a = 0; a < Dim; ++a) xbar[a] = m[a] / W;
  Mat<Dim> C = Mat<Dim>::zero();
  for (int t = 0; t < nd; ++t) {
    const int s = order[t];
    if (!sel[s]) continue;
    for (int g = 0; g < (1 << Dim); ++g) {
      double v[Dim];
      if ((g & ~planes) || !fit_offset<Dim>(x[s], g, xi, v)) continue;
      double r2 = 0.0;
      for (int a = 0; a < Dim; ++a) r2 += v[a] * v[a];
      const double w = 1.0 / r2;
      for (int a = 0; a < Dim; ++a)
        for (int b = 0; b < Dim; ++b) C(a, b) += w * (v[a] - xbar[a]) * (v[b] - xbar[b]);
    }
  }
  return well_conditioned(C, kappa_max);
}

// by_distance: the candidate slots in ascending |xi|; r: |xi| per slot;
// group: duplicate group per slot (members join together). Returns the
// number of slots added; `enough` tells whether the rank now suffices. When
// even every candidate cannot make it suffice, the selection is left as it
// was (step 3 of METHOD 2.6: flag, and let the fit use a pseudo-inverse).
template <int Dim>
KOKKOS_INLINE_FUNCTION int rank_fallback(const double (*x)[Dim], const int* by_distance, int nd, const double* r,
                                         const int* group, bool* sel, int n, int planes, const double* xi,
                                         RankRequirement req, double kappa_max, double shell_tol, bool* keep,
                                         bool& enough) {
  enough = rank_sufficient<Dim>(x, by_distance, nd, sel, planes, xi, req, kappa_max);
  if (enough) return 0;
  for (int s = 0; s < n; ++s) keep[s] = sel[s];
  int added = 0;
  int t = 0;
  while (!enough) {
    while (t < nd && sel[by_distance[t]]) ++t;
    if (t >= nd) break;
    const double shell = r[by_distance[t]] * (1.0 + shell_tol);
    for (int u = t; u < nd && r[by_distance[u]] <= shell; ++u) {
      const int s = by_distance[u];
      if (sel[s]) continue;
      for (int q = 0; q < n; ++q) {
        if (group[q] == group[s] && !sel[q]) {
          sel[q] = true;
          ++added;
        }
      }
    }
    enough = rank_sufficient<Dim>(x, by_distance, nd, sel, planes, xi, req, kappa_max);
  }
  if (!enough && added > 0) {
    for (int u = 0; u < nd; ++u) sel[by_distance[u]] = keep[by_distance[u]];
    added = 0;
  }
  return added;
}

}  // namespace hullpoint::detail::hull
