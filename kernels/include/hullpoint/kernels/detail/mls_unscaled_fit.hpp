#pragma once
// Fused fits for the weights that need no length scale, W0 and W1: the
// general path (mls_fit.hpp) first walks the neighbours for the largest
// distance ell, then fits in y = x / ell. Here the fits accumulate in
// physical offsets (x_j - x_i for the weights and the fit through the own
// value, x_j - x_0 from the first neighbour for the centred moments) and the
// largest distance comes out of the same walk, which saves one or two passes
// over the neighbours:
//   W1: w d d^T = n n^T is already O(1), exactly the scaled matrix;
//   W0: the sums are divided by ell^2 afterwards, which is the same scaling.
// Coincident neighbours can only be recognised once ell is known, so when
// the walk finds one (min r^2 <= tol^2 max r^2) these functions return false
// and the caller takes the general path, which excludes and flags it.
// Results agree with the general path to round-off.
// The moment sums add the whole w d d^T (add_outer), not its upper triangle:
// GCC's SLP vectoriser pairs the columns of each row, and for a triangle it
// assembled pairs such as (d1, d2) through the stack, where store-to-load
// forwarding stalls cost a fifth of the 3-D gradient.

#include <hullpoint/core/sym_tensor.hpp>
#include <hullpoint/kernels/detail/mls_fit.hpp>

#include <cstdint>

namespace hullpoint::detail {

// The source points of one target, walked in physical offsets.
template <int D, class SourceX, class Indices>
struct UnscaledNeighborhood {
  const SourceX& sx;  // references, as in MlsStencil
  const Indices& indices;
  Vec<D> xi;
  int begin, end, self;
  double tol2;  // squared relative coincidence radius

  // Walks once: f(j, d, w) for every neighbour; false on a bad index or a
  // non-finite distance (status not_finite), or when one is coincident.
  template <bool InverseSquare, class F>
  KOKKOS_FORCEINLINE_FUNCTION bool walk(F&& f, double& max2, int& used, std::uint32_t& status) const {
    const int n_src = static_cast<int>(sx.extent(0));
    double min2 = 0.0;
    max2 = 0.0;
    used = 0;
    bool finite = all_finite(xi);
    for (int k = begin; k < end && finite; ++k) {
      const int j = indices(k);
      if (j == self) continue;
      if (j < 0 || j >= n_src) {
        finite = false;
        break;
      }
      Vec<D> d = load_point<D>(sx, j);
      d -= xi;
      const double r2 = norm2(d);
      finite = math::isfinite(r2);
      min2 = used == 0 ? r2 : math::min(min2, r2);
      max2 = math::max(max2, r2);
      ++used;
      f(j, d, InverseSquare ? 1.0 / r2 : 1.0);
    }
    if (!finite) {
      status = neighbor_status::not_finite;
      return false;
    }
    return used == 0 || min2 > tol2 * max2;
  }

  // Walks again after a walk() that returned true, without its checks:
  // f(j, x_j, w) for every neighbour.
  template <bool InverseSquare, class F>
  KOKKOS_FORCEINLINE_FUNCTION void revisit(F&& f) const {
    for (int k = begin; k < end; ++k) {
      const int j = indices(k);
      if (j == self) continue;
      const Vec<D> xj = load_point<D>(sx, j);
      f(j, xj, InverseSquare ? 1.0 / norm2(xj - xi) : 1.0);
    }
  }

  // Walks again like revisit() but passes f(j, x_j - x_i, w), the walk's
  // own offsets, taking the first Cached neighbours' w and offsets from what
  // the first walk kept (no loads of their positions, no divisions).
  template <bool InverseSquare, int Cached, class F>
  KOKKOS_FORCEINLINE_FUNCTION void revisit_cached(const double (&w_of)[Cached], const Vec<D> (&d_of)[Cached],
                                                  F&& f) const {
    int n = 0;
    for (int k = begin; k < end; ++k) {
      const int j = indices(k);
      if (j == self) continue;
      if (n < Cached) {
        f(j, d_of[n], w_of[n]);
      } else {
        const Vec<D> d = load_point<D>(sx, j) - xi;
        f(j, d, InverseSquare ? 1.0 / norm2(d) : 1.0);
      }
      ++n;
    }
  }
};

// Weighted moments of the positions about the first neighbour x_0 (see
// centred_fit_unscaled): raw sums during a walk, centred by centre().
template <int D>
struct CentredMoments {
  double W = 0.0;
  Vec<D> x0 = Vec<D>::zero(), dbar = Vec<D>::zero();  // dbar: mean of x_j - x_0 once centred
  Mat<D> C = Mat<D>::zero();
  int first = -1;  // source index of x_0

  // Adds neighbour j at xj with weight w; returns xj - x0.
  KOKKOS_FORCEINLINE_FUNCTION Vec<D> add(int j, const Vec<D>& xj, double w) {
    if (first < 0) {
      x0 = xj;
      first = j;
    }
    const Vec<D> d = xj - x0;
    W += w;
    dbar += w * d;
    add_outer(C, w, d, d);
    return d;
  }

  // C = S - W dbar dbar^T. False where that cancellation costs too much
  // (W |dbar|^2 > 8 tr C, or not finite): the sums about the means are then
  // to be taken in a second walk.
  KOKKOS_FORCEINLINE_FUNCTION bool centre() {
    dbar *= 1.0 / W;
    add_outer(C, -W, dbar, dbar);
    return W * norm2(dbar) <= 8.0 * trace(C);
  }
};

template <int D, class TargetX, class SourceX, class Offsets, class Indices>
KOKKOS_FORCEINLINE_FUNCTION UnscaledNeighborhood<D, SourceX, Indices> make_unscaled(int i, const TargetX& tx,
                                                                                const SourceX& sx,
                                                                                const Offsets& offsets,
                                                                                const Indices& indices, int self,
                                                                                const MlsParams& p) {
  return {sx, indices, load_point<D>(tx, i), offsets(i), offsets(i + 1), self,
          p.coincident_tolerance * p.coincident_tolerance};
}

// (M7-M9) in one walk. Returns true when g and status are final.
template <int D, int K, bool InverseSquare, class Hood, class SourceF>
KOKKOS_FORCEINLINE_FUNCTION bool constrained_gradient_unscaled(const Hood& h, const SourceF& f, const double (&fi)[K],
                                                          double max_condition, double (&g)[K][D],
                                                          std::uint32_t& status, double& ell) {
  Mat<D> B = Mat<D>::zero();
  Vec<D> R[K];
  for (int k = 0; k < K; ++k) R[k] = Vec<D>::zero();
  double max2 = 0.0;
  int used = 0;
  std::uint32_t st = 0;
  const bool ok = h.template walk<InverseSquare>(
      [&](int j, const Vec<D>& d, double w) {
        const Vec<D> e = w * d;
        add_outer(B, 1.0, e, d);
        for (int k = 0; k < K; ++k) R[k] += (f(j, k) - fi[k]) * e;
      },
      max2, used, st);
  if (st) {  // bad input: the caller zeroes the outputs
    status = st;
    return true;
  }
  if (!ok) return false;
  ell = math::sqrt(max2);
  // B^-1 = scale inv_det P for the O(1) matrix scale B (W1's B is O(1)
  // already); the two factors apply one after the other, as their product
  // can overflow where the result does not.
  const double scale = (!InverseSquare && max2 > 0.0) ? 1.0 / max2 : 1.0;
  if (!InverseSquare) B *= scale;
  const MlsInverse<D> inv = mls_deferred_inverse(B, max_condition);
  const int rank = inv.rank;
  bool finite = true;
  for (int k = 0; k < K; ++k) {
    const Vec<D> gk = mat_vec(inv.P, R[k]);
    for (int b = 0; b < D; ++b) {
      g[k][b] = (gk[b] * inv.inv_det) * scale;
      finite = finite && math::isfinite(g[k][b]);
    }
  }
  if (!finite)
    for (int k = 0; k < K; ++k)
      for (int b = 0; b < D; ++b) g[k][b] = 0.0;
  status = finite ? fit_status(used, D, 0, rank, D) : neighbor_status::not_finite;
  return true;
}

// (M4-M6). The first neighbour is the reference: positions are taken
// relative to it (x_j - x_0, not x_j - x_i) and its values are subtracted
// from the fields, so the sums stay of the size of the stencil's spread even
// when x_i lies far off (one-sided stencils). One walk accumulates raw
// moments and centres them afterwards, C = S - W dbar dbar^T; its round-off
// is that of the centred sums times 1 + W |dbar|^2 / tr C, so when that
// factor exceeds 8 (a reference at the stencil's edge) a second walk sums the
// centred products directly. Returns true when g, c and status are final.
template <int D, int K, bool InverseSquare, class Hood, class SourceF>
KOKKOS_FORCEINLINE_FUNCTION bool centred_fit_unscaled(const Hood& h, const SourceF& f, int k0, int kc,
                                                 double max_condition, double (&g)[K][D], double (&c)[K],
                                                 std::uint32_t& status, double& ell) {
  double max2 = 0.0;
  CentredMoments<D> m;
  double fref[K], F[K];
  Vec<D> R[K];
  for (int k = 0; k < K; ++k) {
    fref[k] = F[k] = 0.0;
    R[k] = Vec<D>::zero();
  }
  int used = 0;
  std::uint32_t st = 0;
  const bool ok = h.template walk<InverseSquare>(
      [&](int j, const Vec<D>&, double w) {
        if (m.first < 0)
          for (int k = 0; k < kc; ++k) fref[k] = f(j, k0 + k);
        const Vec<D> d = m.add(j, load_point<D>(h.sx, j), w);
        for (int k = 0; k < kc; ++k) {
          const double df = w * (f(j, k0 + k) - fref[k]);
          F[k] += df;
          R[k] += df * d;
        }
      },
      max2, used, st);
  if (st) {
    status = st;
    return true;
  }
  if (!ok) return false;
  if (used == 0) return false;  // the general path handles the empty case
  ell = math::sqrt(max2);
  const bool one_walk = m.centre();
  const double W = m.W;
  const Vec<D> x0 = m.x0, dbar = m.dbar;
  Mat<D> C = m.C;
  for (int k = 0; k < kc; ++k) R[k] -= F[k] * dbar;
  if (!one_walk) {
    // About the means, so the centroid's round-off cancels to first order.
    double fbar[K];
    for (int k = 0; k < K; ++k) fbar[k] = fref[k] + F[k] / W;
    C = Mat<D>::zero();
    for (int k = 0; k < kc; ++k) R[k] = Vec<D>::zero();
    h.template revisit<InverseSquare>([&](int j, const Vec<D>& xj, double w) {
      const Vec<D> e = (xj - x0) - dbar;
      add_outer(C, w, e, e);
      for (int k = 0; k < kc; ++k) R[k] += (w * (f(j, k0 + k) - fbar[k])) * e;
    });
  }
  if (!InverseSquare && max2 > 0.0) {  // both by ell^2: g = C^-1 R is unchanged
    const double s = 1.0 / max2;
    C *= s;
    for (int k = 0; k < kc; ++k) R[k] *= s;
  }
  const MlsInverse<D> inv = mls_deferred_inverse(C, max_condition);
  const int rank = inv.rank;
  const Vec<D> centroid = dbar + (x0 - h.xi);  // relative to x_i
  bool finite = true;
  for (int k = 0; k < K; ++k) {
    c[k] = 0.0;
    for (int b = 0; b < D; ++b) g[k][b] = 0.0;
  }
  for (int k = 0; k < kc; ++k) {
    Vec<D> gk = mat_vec(inv.P, R[k]);
    gk *= inv.inv_det;
    c[k] = fref[k] + F[k] / W - dot(gk, centroid);
    finite = finite && math::isfinite(c[k]);
    for (int b = 0; b < D; ++b) {
      g[k][b] = gk[b];
      finite = finite && math::isfinite(gk[b]);
    }
  }
  if (!finite)
    for (int k = 0; k < K; ++k) {
      c[k] = 0.0;
      for (int b = 0; b < D; ++b) g[k][b] = 0.0;
    }
  status = finite ? fit_status(used, D + 1, 0, rank, D) : neighbor_status::not_finite;
  return true;
}

// One neighbour's term of divergence_unscaled:
// sum_a += (ws w_j) (P (W d_j - s))_b (sigma_ab,j - ref_ab). A functor, not
// a lambda, so that it is always inlined: in 3-D GCC otherwise calls it.
template <int D, int NC, class SourceF>
struct DivergenceTerm {
  const SourceF& sigma;
  const Mat<D>& P;
  Vec<D> s;
  double W, ws;
  const double (&ref)[NC];
  Vec<D>& sum;

  KOKKOS_FORCEINLINE_FUNCTION void operator()(int j, const Vec<D>& d, double w) const {
    Vec<D> e = W * d;
    e -= s;
    const Vec<D> phi = mat_vec(P, e);
    const double wj = ws * w;
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) {
        const int k = sym_index<D>(a, b);
        sum[a] += wj * phi[b] * (sigma(j, k) - ref[k]);
      }
  }
};

// Divergence of a packed symmetric tensor field (M5) without fitting each
// component: one walk over the positions gives the moments, then the shape
// functions Phi_j = w_j C^-1 (x_j - xbar) are contracted with the tensors,
// div_a = sum_j sum_b Phi_jb (sigma_ab,j - sigma_ab,ref) (sum_j Phi_j = 0),
// which keeps D accumulators instead of a gradient per component. The
// reference is the first neighbour's tensor. The first walk keeps the
// weights and offsets of a lattice cell's worth of neighbours for the
// second.
// The offsets are the walk's own, d_j = x_j - x_i (a velocity point lies
// inside its cell, so its offsets are as centred as the first neighbour's
// would be), and the moments are taken without dividing by W: with
// s = sum_j w_j d_j and S = sum_j w_j d_j d_j^T, M = W S - s s^T = W C and
// Phi_j = w_j M^-1 (W d_j - s), so the only division left on the path is
// the determinant's. M is scaled by ell^2 (W1) or 1 / ell^2 (W0) to be
// O(1) before the condition test. Declines (returns false) where the
// cancellation in M costs more than a factor 9 (|s|^2 > 8 tr M, the test
// of centred_fit_unscaled), and on coincident neighbours.
template <int D, int NC, bool InverseSquare, class Hood, class SourceF>
KOKKOS_FORCEINLINE_FUNCTION bool divergence_unscaled(const Hood& h, const SourceF& sigma, double max_condition,
                                                     Vec<D>& div, std::uint32_t& status, double& ell) {
  constexpr int Cached = 1 << D;  // the dual lattice's cell: 4 in 2D, 8 in 3D
  double w_of[Cached];
  Vec<D> d_of[Cached];
  double max2 = 0.0, W = 0.0, wmax = 0.0;
  Vec<D> s = Vec<D>::zero();
  Mat<D> M = Mat<D>::zero();
  int used = 0, seen = 0, first = -1;
  std::uint32_t st = 0;
  const bool ok = h.template walk<InverseSquare>(
      [&](int j, const Vec<D>& d, double w) {
        if (first < 0) first = j;
        if (seen < Cached) {
          w_of[seen] = w;
          d_of[seen] = d;
        }
        ++seen;
        wmax = math::max(wmax, w);
        W += w;
        s += w * d;
        add_outer(M, w, d, d);
      },
      max2, used, st);
  if (st) {
    status = st;
    return true;
  }
  // The products below grow like a power of max2 / min2 (wmax max2 for W1):
  // beyond 1e16, a coincidence tolerance of 1e-8, the general path takes it.
  if (!ok || used == 0 || (InverseSquare && !(wmax * max2 <= 1e16))) return false;
  ell = math::sqrt(max2);
  // M^-1 = scale inv_det P for the O(1) matrix scale M; the division by
  // det overlaps the second walk.
  const double scale = InverseSquare ? max2 : (max2 > 0.0 ? 1.0 / max2 : 1.0);
  M = centred_moments(M, W, s, scale);
  if (!(scale * norm2(s) <= 8.0 * trace(M))) return false;
  const MlsInverse<D> inv = mls_deferred_inverse(M, max_condition);
  // The second walk sums w'_j (P e'_j)_b (sigma_ab,j - ref_ab) with weights
  // and offsets of order one, w'_j = ws w_j (ws = ell^2 for W1, 1 for W0)
  // and e'_j = (ws / ell) (W d_j - s), so that no length scale overflows
  // it; then div = sum inv_det / ell, one factor after the other (det
  // grows with the squared ratio of the largest to the smallest distance).
  const double ws = InverseSquare ? max2 : 1.0;
  const double inv_ell = 1.0 / ell, es = InverseSquare ? ell : inv_ell;
  double ref[NC];
  for (int k = 0; k < NC; ++k) ref[k] = sigma(first, k);
  // A local sum, not div: stores through the reference could alias the
  // tensors, so they would be reloaded and the sum kept in memory.
  Vec<D> sum = Vec<D>::zero();
  const DivergenceTerm<D, NC, SourceF> add{sigma, inv.P, es * s, es * W, ws, ref, sum};
  h.template revisit_cached<InverseSquare>(w_of, d_of, add);
  sum *= inv.inv_det;
  sum *= inv_ell;
  const bool finite = all_finite(sum);
  div = finite ? sum : Vec<D>::zero();
  status = finite ? fit_status(used, D + 1, 0, inv.rank, D) : neighbor_status::not_finite;
  return true;
}

}  // namespace hullpoint::detail
