#pragma once
// Per-particle MLS fits in registers (METHOD.md 4.1-4.5): the general path,
// used for every weight, and shared helpers. One thread owns one target
// particle and walks its CSR neighbours a few times (positions stay in cache)
// instead of storing them: the neighbour count has no compile-time bound.
// W0 and W1 normally take the fused walks of mls_unscaled_fit.hpp instead.
//
// Here the fits run in coordinates scaled by the largest neighbour distance
// ell, y_j = (x_j - x_i) / ell, so |y_j| <= 1 and the fit matrices are O(1)
// whatever the units. Weights only matter up to a common factor, so W1 in
// scaled coordinates is W1.

#include <hullpoint/core/mat.hpp>
#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/core/sym_eigen.hpp>
#include <hullpoint/kernels/mls_weights.hpp>

#include <cstdint>

// Keeps rare paths out of the hot kernels: inlined, they bloat them until
// the compiler stops inlining the small Vec/Mat helpers and spills the
// accumulators.
#if defined(__CUDACC__) || defined(__HIPCC__)
#define HULLPOINT_MLS_NOINLINE __noinline__
#elif defined(__GNUC__)
#define HULLPOINT_MLS_NOINLINE __attribute__((noinline))
#else
#define HULLPOINT_MLS_NOINLINE
#endif

namespace hullpoint::detail {

// The eigen-based pseudo-inverse for the rare rank-deficient or
// ill-conditioned matrix, as a call.
template <int D>
HULLPOINT_MLS_NOINLINE KOKKOS_FUNCTION Mat<D> mls_pseudo_inverse(const Mat<D>& A, double max_condition, int& rank) {
  return sym_pseudo_inverse(A, 1.0 / max_condition, rank);
}

// adj(A) and det(A) of a small symmetric matrix (the mean of A and A^T),
// and whether A passes the inverse's test: det > 0 and a Frobenius
// condition number ||A||_F ||adj A||_F / det (an upper bound of the 2-norm
// one) within max_condition. Named entries, not loops over the matrix:
// GCC's SLP vectoriser packs such loops into pairs assembled through the
// stack, and the store-to-load forwarding stalls cost more than the
// arithmetic.
KOKKOS_FORCEINLINE_FUNCTION bool adjugate(const Mat<2>& A, double max_condition, Mat<2>& adj, double& det) {
  const double a = A(0, 0), d = A(1, 1), b = 0.5 * (A(0, 1) + A(1, 0));
  det = a * d - b * b;
  adj(0, 0) = d;
  adj(1, 1) = a;
  adj(0, 1) = adj(1, 0) = -b;
  const double frob2 = a * a + d * d + 2.0 * b * b;  // ||A||_F^2 = ||adj A||_F^2 in 2D
  return det > 0.0 && frob2 <= max_condition * det;
}

KOKKOS_FORCEINLINE_FUNCTION bool adjugate(const Mat<3>& A, double max_condition, Mat<3>& adj, double& det) {
  const double a = A(0, 0), d = A(1, 1), f = A(2, 2);
  const double b = 0.5 * (A(0, 1) + A(1, 0)), c = 0.5 * (A(0, 2) + A(2, 0)), e = 0.5 * (A(1, 2) + A(2, 1));
  const double i00 = d * f - e * e, i01 = c * e - b * f, i02 = b * e - c * d;
  const double i11 = a * f - c * c, i12 = b * c - a * e, i22 = a * d - b * b;
  det = a * i00 + b * i01 + c * i02;
  adj(0, 0) = i00;
  adj(1, 1) = i11;
  adj(2, 2) = i22;
  adj(0, 1) = adj(1, 0) = i01;
  adj(0, 2) = adj(2, 0) = i02;
  adj(1, 2) = adj(2, 1) = i12;
  const double fa = a * a + d * d + f * f + 2.0 * (b * b + c * c + e * e);
  const double fadj = i00 * i00 + i11 * i11 + i22 * i22 + 2.0 * (i01 * i01 + i02 * i02 + i12 * i12);
  // A rank-1 matrix (collinear neighbours) has an adjugate of pure
  // round-off, which passes the ratio; its determinant is round-off of
  // ||A||_F^3, so a determinant below 1e-12 ||A||_F^3 goes to the
  // pseudo-inverse, which decides the rank.
  return det > 0.0 && det * det >= 1e-24 * fa * fa * fa && fa * fadj <= max_condition * max_condition * det * det;
}

// scale (W S - s s^T) of symmetric S, the entries named as in adjugate().
KOKKOS_FORCEINLINE_FUNCTION Mat<2> centred_moments(const Mat<2>& S, double W, const Vec<2>& s, double scale) {
  const double Ws = W * scale, s0 = scale * s[0];
  Mat<2> M;
  M(0, 0) = Ws * S(0, 0) - s0 * s[0];
  M(1, 1) = Ws * S(1, 1) - scale * s[1] * s[1];
  M(0, 1) = M(1, 0) = Ws * S(0, 1) - s0 * s[1];
  return M;
}

KOKKOS_FORCEINLINE_FUNCTION Mat<3> centred_moments(const Mat<3>& S, double W, const Vec<3>& s, double scale) {
  const double Ws = W * scale, s0 = scale * s[0], s1 = scale * s[1];
  Mat<3> M;
  M(0, 0) = Ws * S(0, 0) - s0 * s[0];
  M(1, 1) = Ws * S(1, 1) - s1 * s[1];
  M(2, 2) = Ws * S(2, 2) - scale * s[2] * s[2];
  M(0, 1) = M(1, 0) = Ws * S(0, 1) - s0 * s[1];
  M(0, 2) = M(2, 0) = Ws * S(0, 2) - s0 * s[2];
  M(1, 2) = M(2, 1) = Ws * S(1, 2) - s1 * s[2];
  return M;
}

// A^-1 = inv_det P for a small symmetric positive semidefinite matrix. Fast
// path: P the adjugate and inv_det = 1 / det where adjugate() accepts A.
// Otherwise P the eigen-based pseudo-inverse, which zeroes the directions
// with lambda <= lambda_max / max_condition (METHOD.md 2.6 step 3), and
// inv_det = 1; rank < D then means degenerate. The fused fits multiply by
// inv_det last, so the division overlaps their products.
template <int D>
struct MlsInverse {
  Mat<D> P;
  double inv_det;
  int rank;
};

template <int D>
KOKKOS_FORCEINLINE_FUNCTION MlsInverse<D> mls_deferred_inverse(const Mat<D>& A, double max_condition) {
  MlsInverse<D> q;
  double det = 0.0;
  q.rank = D;
  const bool adj = adjugate(A, max_condition, q.P, det);
  if (!adj) q.P = mls_pseudo_inverse(A, max_condition, q.rank);
  q.inv_det = adj ? 1.0 / det : 1.0;
  return q;
}

template <int D>
KOKKOS_FORCEINLINE_FUNCTION Mat<D> mls_inverse(const Mat<D>& A, double max_condition, int& rank) {
  MlsInverse<D> q = mls_deferred_inverse(A, max_condition);
  rank = q.rank;
  q.P *= q.inv_det;
  return q.P;
}

// A x, always inlined: the core operator* is only an inline hint, which GCC
// declines in large kernels, and a call in the per-neighbour loop costs more
// than the product.
template <int D>
KOKKOS_FORCEINLINE_FUNCTION Vec<D> mat_vec(const Mat<D>& A, const Vec<D>& x) {
  Vec<D> y;
  for (int r = 0; r < D; ++r) {
    y[r] = 0.0;
    for (int c = 0; c < D; ++c) y[r] += A(r, c) * x[c];
  }
  return y;
}

template <int D, class X>
KOKKOS_FORCEINLINE_FUNCTION Vec<D> load_point(const X& x, int i) {
  Vec<D> v;
  for (int a = 0; a < D; ++a) v[a] = x(i, a);
  return v;
}

template <int D>
KOKKOS_FORCEINLINE_FUNCTION bool all_finite(const Vec<D>& v) {
  bool ok = true;
  for (int a = 0; a < D; ++a) ok = ok && math::isfinite(v[a]);
  return ok;
}

// The neighbourhood of one target particle i in scaled coordinates.
template <int D, class SourceX, class Indices>
struct MlsStencil {
  static constexpr int dim = D;
  // References to the kernel's Views: copying a managed View per particle
  // would touch its reference count.
  const SourceX& sx;       // source positions (the other set, or the same set in collocation)
  const Indices& indices;  // CSR indices
  Vec<D> xi;
  int begin = 0, end = 0;
  int self = -1;         // source index to skip (the particle itself in collocation), -1 in dual sets
  double ell = 0.0;      // largest neighbour distance
  double inv_ell = 0.0;  // 0 when there is no neighbour at a positive distance
  double tol2 = 0.0;     // squared coincidence radius in scaled coordinates
  MlsWeight weight = MlsWeight::inverse_square;
  double support = 1.5;
  std::uint32_t status = 0;  // not_finite when a position or an index is bad

  // f(j, y, w) for every neighbour that enters the fits (not coincident,
  // w > 0); returns how many were skipped as coincident.
  template <class F>
  KOKKOS_INLINE_FUNCTION int visit(F&& f) const {
    int coincident = 0;
    for (int k = begin; k < end; ++k) {
      const int j = indices(k);
      if (j == self) continue;
      Vec<D> y = load_point<D>(sx, j);
      y -= xi;
      y *= inv_ell;
      const double q2 = norm2(y);
      if (!(q2 > tol2)) {
        ++coincident;
        continue;
      }
      const double w = mls_weight(weight, support, q2);
      if (!(w > 0.0)) continue;
      f(j, y, w);
    }
    return coincident;
  }

  // f(j) for every neighbour that visit() skips as coincident.
  template <class F>
  KOKKOS_INLINE_FUNCTION void visit_coincident(F&& f) const {
    for (int k = begin; k < end; ++k) {
      const int j = indices(k);
      if (j == self) continue;
      Vec<D> y = load_point<D>(sx, j);
      y -= xi;
      y *= inv_ell;
      if (!(norm2(y) > tol2)) f(j);
    }
  }
};

template <int D, class TargetX, class SourceX, class Offsets, class Indices>
KOKKOS_INLINE_FUNCTION MlsStencil<D, SourceX, Indices> make_stencil(int i, const TargetX& tx, const SourceX& sx,
                                                                    const Offsets& offsets, const Indices& indices,
                                                                    int self, const MlsParams& p) {
  MlsStencil<D, SourceX, Indices> s{sx, indices, load_point<D>(tx, i)};
  s.begin = offsets(i);
  s.end = offsets(i + 1);
  s.self = self;
  s.weight = p.weight;
  s.support = p.kernel_support;
  s.tol2 = p.coincident_tolerance * p.coincident_tolerance;
  if (!all_finite(s.xi)) {
    s.status = neighbor_status::not_finite;
    return s;
  }
  const int n_src = static_cast<int>(sx.extent(0));
  double max2 = 0.0;
  for (int k = s.begin; k < s.end; ++k) {
    const int j = indices(k);
    if (j == self) continue;
    if (j < 0 || j >= n_src) {  // bad input like a NaN: never read out of range
      s.status = neighbor_status::not_finite;
      return s;
    }
    const double r2 = norm2(load_point<D>(sx, j) - s.xi);
    if (!math::isfinite(r2)) {
      s.status = neighbor_status::not_finite;
      return s;
    }
    max2 = math::max(max2, r2);
  }
  s.ell = math::sqrt(max2);
  s.inv_ell = s.ell > 0.0 ? 1.0 / s.ell : 0.0;
  if (!math::isfinite(s.inv_ell)) s.inv_ell = 0.0;  // subnormal distances: everything coincident
  return s;
}

// Status bits of a fit from its neighbour counts and the rank of its matrix.
KOKKOS_FORCEINLINE_FUNCTION std::uint32_t fit_status(int used, int needed, int coincident, int rank, int full_rank) {
  std::uint32_t st = 0;
  if (used < needed) st |= neighbor_status::too_few;
  if (rank < full_rank || coincident > 0) st |= neighbor_status::degenerate;
  return st;
}

// Gradient fit through the target's own value (M7-M9), K field components:
// g_kb = d f_k / d x_b from min sum_j w_j |f_j - f_i - g (x_j - x_i)|^2.
template <int D, int K, class Stencil, class SourceF>
KOKKOS_INLINE_FUNCTION std::uint32_t constrained_gradient(const Stencil& s, const SourceF& f, const double (&fi)[K],
                                                          double max_condition, double (&g)[K][D]) {
  Mat<D> B = Mat<D>::zero();
  Vec<D> R[K];
  for (int k = 0; k < K; ++k) R[k] = Vec<D>::zero();
  int used = 0;
  const int coincident = s.visit([&](int j, const Vec<D>& y, double w) {
    ++used;
    add_outer(B, w, y, y);
    for (int k = 0; k < K; ++k) R[k] += (w * (f(j, k) - fi[k])) * y;
  });
  int rank = 0;
  const Mat<D> Binv = mls_inverse(B, max_condition, rank);
  bool finite = true;
  for (int k = 0; k < K; ++k) {
    const Vec<D> gk = Binv * R[k];
    for (int b = 0; b < D; ++b) {
      g[k][b] = gk[b] * s.inv_ell;
      finite = finite && math::isfinite(g[k][b]);
    }
  }
  if (!finite) {
    for (int k = 0; k < K; ++k)
      for (int b = 0; b < D; ++b) g[k][b] = 0.0;
    return neighbor_status::not_finite;
  }
  return fit_status(used, D, coincident, rank, D);
}

// Unconstrained linear fit (M1), centred form (M4-M6), of field components
// k0 .. k0 + kc - 1 (kc <= K): gradients g and intercepts c at the target.
// With no usable neighbour the intercept is the mean of coincident
// neighbours' values if there are any (METHOD.md 2.8), else 0.
template <int D, int K, class Stencil, class SourceF>
KOKKOS_INLINE_FUNCTION std::uint32_t centred_fit(const Stencil& s, const SourceF& f, int k0, int kc,
                                                 double max_condition, double (&g)[K][D], double (&c)[K]) {
  for (int k = 0; k < K; ++k) {
    c[k] = 0.0;
    for (int b = 0; b < D; ++b) g[k][b] = 0.0;
  }
  // Pass 1: weighted centroid and means. The first used neighbour is the
  // origin of the positions (x_j - x_0, not x_j - x_i) and its values are
  // subtracted from the fields, so the sums stay of the size of the
  // stencil's spread even when x_i lies far off (one-sided stencils).
  double W = 0.0;
  Vec<D> x0 = Vec<D>::zero(), ybar = Vec<D>::zero();
  double fref[K], F[K];
  for (int k = 0; k < K; ++k) fref[k] = F[k] = 0.0;
  int used = 0;
  const int coincident = s.visit([&](int j, const Vec<D>&, double w) {
    if (used == 0) {
      x0 = load_point<D>(s.sx, j);
      for (int k = 0; k < kc; ++k) fref[k] = f(j, k0 + k);
    }
    ++used;
    W += w;
    ybar += w * ((load_point<D>(s.sx, j) - x0) * s.inv_ell);
    for (int k = 0; k < kc; ++k) F[k] += w * (f(j, k0 + k) - fref[k]);
  });
  if (used == 0) {
    if (coincident > 0) {  // the value at x_i is the coincident neighbours' value
      s.visit_coincident([&](int j) {
        for (int q = 0; q < kc; ++q) c[q] += f(j, k0 + q);
      });
      for (int q = 0; q < kc; ++q) c[q] /= coincident;
    }
    bool finite = true;
    for (int q = 0; q < kc; ++q) finite = finite && math::isfinite(c[q]);
    if (!finite) {
      for (int q = 0; q < kc; ++q) c[q] = 0.0;
      return neighbor_status::not_finite;
    }
    return fit_status(0, D + 1, coincident, 0, D);
  }
  ybar *= 1.0 / W;
  double fbar[K];
  for (int k = 0; k < K; ++k) fbar[k] = fref[k] + F[k] / W;
  // Pass 2: centred moment matrix C (2b) and right-hand sides, about the
  // means: then the round-off of the centroid cancels to first order.
  Mat<D> C = Mat<D>::zero();
  Vec<D> R[K];
  for (int k = 0; k < K; ++k) R[k] = Vec<D>::zero();
  s.visit([&](int j, const Vec<D>&, double w) {
    const Vec<D> e = (load_point<D>(s.sx, j) - x0) * s.inv_ell - ybar;
    add_outer(C, w, e, e);
    for (int k = 0; k < kc; ++k) R[k] += (w * (f(j, k0 + k) - fbar[k])) * e;
  });
  int rank = 0;
  const Mat<D> Cinv = mls_inverse(C, max_condition, rank);
  const Vec<D> centroid = ybar + (x0 - s.xi) * s.inv_ell;  // relative to x_i
  bool finite = true;
  for (int k = 0; k < kc; ++k) {
    const Vec<D> gy = Cinv * R[k];  // gradient in scaled coordinates (2a)
    c[k] = fbar[k] - dot(gy, centroid);  // (M6)
    finite = finite && math::isfinite(c[k]);
    for (int b = 0; b < D; ++b) {
      g[k][b] = gy[b] * s.inv_ell;
      finite = finite && math::isfinite(g[k][b]);
    }
  }
  if (!finite) {
    for (int k = 0; k < K; ++k) {
      c[k] = 0.0;
      for (int b = 0; b < D; ++b) g[k][b] = 0.0;
    }
    return neighbor_status::not_finite;
  }
  return fit_status(used, D + 1, coincident, rank, D);
}

}  // namespace hullpoint::detail
