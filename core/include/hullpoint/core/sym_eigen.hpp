#pragma once
// Eigen-decomposition of small symmetric matrices, A = R diag(lambda) R^T,
// eigenvalues in descending order, eigenvectors in the columns of R
// (sym_eigenvalues: a 2x2's eigenvalues alone, the same bits).
// 2x2 in closed form; 3x3 by cyclic Jacobi, which stays accurate for
// repeated and nearly repeated eigenvalues where analytic formulas lose digits.
// Both work on A scaled by a power of two that brings its largest entry into
// [1, 2): exact, so results are unchanged wherever the squares and products
// of the entries stay in range, and entries beyond about 1e+-77 (whose
// determinant or sum of squares would overflow or underflow) still decompose.

#include <hullpoint/core/mat.hpp>

#include <cstdint>
#include <cstring>

namespace hullpoint {

template <int D>
struct SymEigen {
  Vec<D> lambda;  // descending
  Mat<D> R;       // column k is the eigenvector of lambda[k]
};

namespace detail {

template <int D>
KOKKOS_INLINE_FUNCTION void sort_descending(SymEigen<D>& e) {
  for (int i = 0; i < D - 1; ++i) {
    int k = i;
    for (int j = i + 1; j < D; ++j)
      if (e.lambda[j] > e.lambda[k]) k = j;
    if (k == i) continue;
    double t = e.lambda[i];
    e.lambda[i] = e.lambda[k];
    e.lambda[k] = t;
    for (int r = 0; r < D; ++r) {
      t = e.R(r, i);
      e.R(r, i) = e.R(r, k);
      e.R(r, k) = t;
    }
  }
}

// 2^-e where 2^e <= m < 2^(e+1), for a positive normal m (clamped so that it
// stays a normal number); 1 for zero, subnormal, infinite or NaN m.
KOKKOS_INLINE_FUNCTION double inverse_binade(double m) {
  std::uint64_t bits;
  memcpy(&bits, &m, sizeof bits);
  const int biased = static_cast<int>((bits >> 52) & 0x7FF);
  if (biased == 0 || biased == 0x7FF) return 1.0;
  const int inverse = 2046 - biased < 1 ? 1 : 2046 - biased;
  bits = static_cast<std::uint64_t>(inverse) << 52;
  double r;
  memcpy(&r, &bits, sizeof r);
  return r;
}

}  // namespace detail

namespace detail {

// A 2x2 symmetric scaled by k (inverse_binade of its largest entry) and its
// eigenvalues l1 = mean + r, l2 = mean - r of the scaled matrix.
struct ScaledSym2 {
  double k, a, d, b, l1, l2;
};

KOKKOS_INLINE_FUNCTION ScaledSym2 scaled_eigenvalues(const Mat<2>& A) {
  const double b0 = 0.5 * (A(0, 1) + A(1, 0));
  ScaledSym2 s;
  s.k = inverse_binade(math::max(math::max(math::abs(A(0, 0)), math::abs(A(1, 1))), math::abs(b0)));
  s.a = s.k * A(0, 0);
  s.d = s.k * A(1, 1);
  s.b = s.k * b0;
  const double mean = 0.5 * (s.a + s.d);
  const double r = math::hypot(0.5 * (s.a - s.d), s.b);
  // The larger-magnitude root is accurate; get the other from the determinant.
  s.l1 = mean + r;
  s.l2 = mean - r;
  const double det = s.a * s.d - s.b * s.b;
  if (mean >= 0.0 && s.l1 != 0.0) s.l2 = det / s.l1;
  else if (mean < 0.0 && s.l2 != 0.0) s.l1 = det / s.l2;
  return s;
}

}  // namespace detail

// The eigenvalues alone, descending: sym_eigen(A).lambda without the
// trigonometry of the vectors.
KOKKOS_INLINE_FUNCTION Vec<2> sym_eigenvalues(const Mat<2>& A) {
  const detail::ScaledSym2 s = detail::scaled_eigenvalues(A);
  return s.l2 > s.l1 ? Vec<2>{{s.l2 / s.k, s.l1 / s.k}} : Vec<2>{{s.l1 / s.k, s.l2 / s.k}};
}

KOKKOS_INLINE_FUNCTION SymEigen<2> sym_eigen(const Mat<2>& A) {
  const detail::ScaledSym2 s = detail::scaled_eigenvalues(A);
  const double theta = 0.5 * math::atan2(2.0 * s.b, s.a - s.d);
  const double c = math::cos(theta), sn = math::sin(theta);
  SymEigen<2> e;
  e.lambda = Vec<2>{{s.l1 / s.k, s.l2 / s.k}};
  e.R(0, 0) = c;  e.R(0, 1) = -sn;
  e.R(1, 0) = sn; e.R(1, 1) = c;
  if (s.l2 > s.l1) detail::sort_descending(e);
  return e;
}

KOKKOS_INLINE_FUNCTION SymEigen<3> sym_eigen(const Mat<3>& A) {
  Mat<3> a;
  double amax = 0.0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      a(r, c) = 0.5 * (A(r, c) + A(c, r));
      amax = math::max(amax, math::abs(a(r, c)));
    }
  const double k = detail::inverse_binade(amax);
  a *= k;
  SymEigen<3> e;
  e.R = Mat<3>::identity();
  double scale = 0.0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) scale += a(r, c) * a(r, c);
  const double tiny = 1e-30 * scale;
  for (int sweep = 0; sweep < 32; ++sweep) {
    const double off = a(0, 1) * a(0, 1) + a(0, 2) * a(0, 2) + a(1, 2) * a(1, 2);
    if (off <= tiny || off <= 1e-32 * scale) break;
    for (int p = 0; p < 2; ++p) {
      for (int q = p + 1; q < 3; ++q) {
        const double apq = a(p, q);
        if (apq == 0.0) continue;
        // Rotation that zeroes a(p, q); t is the smaller root for stability.
        const double theta = (a(q, q) - a(p, p)) / (2.0 * apq);
        const double t = (theta >= 0.0 ? 1.0 : -1.0) / (math::abs(theta) + math::sqrt(theta * theta + 1.0));
        const double c = 1.0 / math::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 3; ++k) {  // a <- a J
          const double akp = a(k, p), akq = a(k, q);
          a(k, p) = c * akp - s * akq;
          a(k, q) = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {  // a <- J^T a
          const double apk = a(p, k), aqk = a(q, k);
          a(p, k) = c * apk - s * aqk;
          a(q, k) = s * apk + c * aqk;
        }
        a(p, q) = a(q, p) = 0.0;
        for (int k = 0; k < 3; ++k) {  // R <- R J
          const double rkp = e.R(k, p), rkq = e.R(k, q);
          e.R(k, p) = c * rkp - s * rkq;
          e.R(k, q) = s * rkp + c * rkq;
        }
      }
    }
  }
  e.lambda = Vec<3>{{a(0, 0) / k, a(1, 1) / k, a(2, 2) / k}};
  detail::sort_descending(e);
  return e;
}

// Moore-Penrose inverse of a symmetric matrix: eigenvalues below
// rel_tol * max|lambda| are treated as zero. Writes the numerical rank.
template <int D>
KOKKOS_INLINE_FUNCTION Mat<D> sym_pseudo_inverse(const Mat<D>& A, double rel_tol, int& rank) {
  const SymEigen<D> e = sym_eigen(A);
  double lmax = 0.0;
  for (int k = 0; k < D; ++k) lmax = math::max(lmax, math::abs(e.lambda[k]));
  Mat<D> P = Mat<D>::zero();
  rank = 0;
  for (int k = 0; k < D; ++k) {
    if (!(math::abs(e.lambda[k]) > rel_tol * lmax) || lmax == 0.0) continue;
    ++rank;
    const double inv = 1.0 / e.lambda[k];
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) P(r, c) += inv * e.R(r, k) * e.R(c, k);
  }
  return P;
}

}  // namespace hullpoint
