#pragma once
// Solve A x = b for small symmetric positive (semi)definite A (up to 4x4) by
// Cholesky with diagonal pivoting. In the style of KokkosBatched's Serial
// solvers: no exceptions, a status and the numerical rank come back.
// A pivot below rel_pivot_tol times the largest initial diagonal entry ends
// the factorization; the solution then has zero components along the
// unresolved (pivoted-out) directions.

#include <hullpoint/core/mat.hpp>

namespace hullpoint {

enum class SolveStatus : int { ok = 0, rank_deficient = 1, not_finite = 2 };

struct SolveResult {
  SolveStatus status;
  int rank;
};

template <int N>
KOKKOS_INLINE_FUNCTION SolveResult spd_solve(const Mat<N>& A, const Vec<N>& b, Vec<N>& x,
                                             double rel_pivot_tol = 1e-12) {
  Mat<N> L = A;
  int perm[N];
  double dmax = 0.0;
  for (int k = 0; k < N; ++k) {
    perm[k] = k;
    if (!math::isfinite(A(k, k))) {
      x = Vec<N>::zero();
      return {SolveStatus::not_finite, 0};
    }
    dmax = math::max(dmax, math::abs(A(k, k)));
  }
  const double threshold = rel_pivot_tol * dmax;
  int rank = 0;
  for (int k = 0; k < N; ++k) {
    // Symmetric pivot: bring the largest remaining diagonal entry to k.
    int p = k;
    for (int j = k + 1; j < N; ++j)
      if (L(j, j) > L(p, p)) p = j;
    if (!(L(p, p) > threshold) || dmax == 0.0) break;
    if (p != k) {
      for (int c = 0; c < N; ++c) { const double t = L(k, c); L(k, c) = L(p, c); L(p, c) = t; }
      for (int r = 0; r < N; ++r) { const double t = L(r, k); L(r, k) = L(r, p); L(r, p) = t; }
      const int t = perm[k]; perm[k] = perm[p]; perm[p] = t;
    }
    const double lkk = math::sqrt(L(k, k));
    L(k, k) = lkk;
    for (int r = k + 1; r < N; ++r) L(r, k) /= lkk;
    // Keep the trailing block full (not just its lower half) so later
    // symmetric row/column swaps stay valid.
    for (int c = k + 1; c < N; ++c)
      for (int r = k + 1; r < N; ++r) L(r, c) -= L(r, k) * L(c, k);
    for (int c = k + 1; c < N; ++c) L(k, c) = 0.0;
    ++rank;
  }
  // Forward and back substitution on the resolved leading block.
  Vec<N> y = Vec<N>::zero();
  for (int r = 0; r < rank; ++r) {
    double s = b[perm[r]];
    for (int c = 0; c < r; ++c) s -= L(r, c) * y[c];
    y[r] = s / L(r, r);
  }
  Vec<N> z = Vec<N>::zero();
  for (int r = rank - 1; r >= 0; --r) {
    double s = y[r];
    for (int c = r + 1; c < rank; ++c) s -= L(c, r) * z[c];
    z[r] = s / L(r, r);
  }
  bool finite = true;
  for (int k = 0; k < N; ++k) {
    x[perm[k]] = z[k];
    finite = finite && math::isfinite(z[k]);
  }
  if (!finite) {
    x = Vec<N>::zero();
    return {SolveStatus::not_finite, rank};
  }
  return {rank == N ? SolveStatus::ok : SolveStatus::rank_deficient, rank};
}

}  // namespace hullpoint
