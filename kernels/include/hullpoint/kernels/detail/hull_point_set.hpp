#pragma once
// The points one thread hands to its hull: scaled coordinates xi (N5), their
// inversion y (N6), where each came from, and the canonical order (nearest
// first, ties broken by coordinates) in which duplicates are merged and the
// hull is built. The order depends on positions only, never on labels or
// input order, which is what makes the selection permutation independent.

#include <hullpoint/core/kokkos_compat.hpp>

#include <cstdint>
#include <cstring>

namespace hullpoint::detail::hull {

template <int Dim, int Cap>
struct PointSet {
  double xi[Cap][Dim];
  double y[Cap][Dim];
  double r[Cap];      // |xi|
  double ynorm[Cap];  // |y|
  int source[Cap];    // >= 0: slot of a real candidate; -1: augmentation (shield, ghost, mirror image)
  int rep[Cap];       // representative of the duplicate group (itself when unique)
  int sorted[Cap];    // every point in canonical order
  int order[Cap];     // the representatives in canonical order: what the hull sees
  int n;
  int nrep;
  bool has_duplicates;
};

template <int Dim, int Cap>
KOKKOS_INLINE_FUNCTION bool push_point(PointSet<Dim, Cap>& S, const double* xi, int source) {
  if (S.n >= Cap) return false;
  double r2 = 0.0;
  for (int a = 0; a < Dim; ++a) {
    S.xi[S.n][a] = xi[a];
    r2 += xi[a] * xi[a];
  }
  S.r[S.n] = math::sqrt(r2);
  S.source[S.n] = source;
  ++S.n;
  return true;
}

// Strict weak order on positions: |xi|, then coordinates, then real before
// augmented (only exact duplicates get that far).
template <int Dim, int Cap>
KOKKOS_INLINE_FUNCTION bool canonical_less(const PointSet<Dim, Cap>& S, int p, int q) {
  if (S.r[p] != S.r[q]) return S.r[p] < S.r[q];
  for (int a = 0; a < Dim; ++a)
    if (S.xi[p][a] != S.xi[q][a]) return S.xi[p][a] < S.xi[q][a];
  const int sp = S.source[p] < 0 ? 1 << 30 : S.source[p];
  const int sq = S.source[q] < 0 ? 1 << 30 : S.source[q];
  if (sp != sq) return sp < sq;
  return p < q;
}

// Bits of the local index packed below the sort key.
template <int Cap>
struct IndexBits {
  static constexpr int value = Cap <= 2 ? 1 : 1 + IndexBits<(Cap + 1) / 2>::value;
};
template <>
struct IndexBits<1> {
  static constexpr int value = 1;
};

// Sorts, merges points closer than dup_tol in xi-space into groups (the
// first in canonical order represents the group), and inverts the
// representatives: y = xi / |xi|^p.
template <int Dim, int Cap>
KOKKOS_INLINE_FUNCTION void canonicalize(PointSet<Dim, Cap>& S, double dup_tol, double power) {
  const int n = S.n;
  // Positive doubles order like their bit patterns: rank 32-bit integers
  // holding the upper half of |xi| (exponent and leading mantissa bits)
  // with the local index in the low bits, then put the runs of equal
  // truncated keys into full canonical order. Signed 32-bit keys, because
  // the counting loop then vectorises on every x86-64 (SSE2 has no 64-bit
  // compare); |xi| >= 0 keeps the sign bit clear.
  constexpr int bits = IndexBits<Cap>::value;
  constexpr std::uint32_t low = (std::uint32_t(1) << bits) - 1;
  std::int32_t key[Cap];
  for (int t = 0; t < n; ++t) {
    std::uint64_t b;
    memcpy(&b, &S.r[t], sizeof b);
    key[t] = static_cast<std::int32_t>((static_cast<std::uint32_t>(b >> 32) & ~low) | static_cast<std::uint32_t>(t));
  }
  // Rank by counting: branch-free, the keys are distinct.
  std::int32_t skey[Cap];
  for (int t = 0; t < n; ++t) {
    int rank = 0;
    for (int u = 0; u < n; ++u) rank += key[u] < key[t] ? 1 : 0;
    skey[rank] = key[t];
  }
  for (int t = 0; t < n; ++t) S.sorted[t] = static_cast<int>(skey[t] & low);
  for (int t = 0; t + 1 < n;) {
    int e = t + 1;
    while (e < n && (skey[e] >> bits) == (skey[t] >> bits)) ++e;
    for (int a = t + 1; a < e; ++a) {  // insertion sort of the run [t, e)
      const int p = S.sorted[a];
      int u = a;
      while (u > t && canonical_less(S, p, S.sorted[u - 1])) {
        S.sorted[u] = S.sorted[u - 1];
        --u;
      }
      S.sorted[u] = p;
    }
    t = e;
  }
  for (int t = 0; t < n; ++t) S.rep[t] = -1;
  S.nrep = 0;
  S.has_duplicates = false;
  const double tol2 = dup_tol * dup_tol;
  for (int t = 0; t < n; ++t) {
    const int p = S.sorted[t];
    if (S.rep[p] >= 0) continue;
    S.rep[p] = p;
    S.order[S.nrep++] = p;
    // Duplicates differ in |xi| by at most dup_tol: a short window.
    for (int u = t + 1; u < n; ++u) {
      const int q = S.sorted[u];
      if (S.r[q] - S.r[p] > dup_tol) break;
      if (S.rep[q] >= 0) continue;
      double d2 = 0.0;
      for (int a = 0; a < Dim; ++a) d2 += (S.xi[q][a] - S.xi[p][a]) * (S.xi[q][a] - S.xi[p][a]);
      if (d2 <= tol2) {
        S.rep[q] = p;
        S.has_duplicates = true;
      }
    }
  }
  const bool kelvin = power == 2.0;
  for (int t = 0; t < S.nrep; ++t) {
    const int p = S.order[t];
    // |y| = |xi|^(1-p); the representatives all have |xi| > 0.
    if (kelvin) {
      const double inv = 1.0 / (S.r[p] * S.r[p]);
      for (int a = 0; a < Dim; ++a) S.y[p][a] = inv * S.xi[p][a];
      S.ynorm[p] = inv * S.r[p];
    } else {
      const double scale = math::pow(S.r[p], -power);
      for (int a = 0; a < Dim; ++a) S.y[p][a] = scale * S.xi[p][a];
      S.ynorm[p] = scale * S.r[p];
    }
  }
}

}  // namespace hullpoint::detail::hull
