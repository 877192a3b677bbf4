#pragma once
// The fit at one target particle: the fused walk for W0/W1
// (mls_unscaled_fit.hpp), the general scaled path (mls_fit.hpp) for W2 and
// whenever the fused walk declines (coincident neighbours, no neighbours).

#include <hullpoint/kernels/detail/mls_fit.hpp>
#include <hullpoint/kernels/detail/mls_unscaled_fit.hpp>

#include <cstdint>

namespace hullpoint::detail {

struct FitInfo {
  std::uint32_t status;  // neighbor_status bits; outputs are zero when not_finite is set
  double ell;            // largest neighbour distance (axis tests use it)
};

// The general scaled path (mls_fit.hpp), out of line.
template <int D, int K, class TX, class SX, class Offsets, class Indices, class SF>
HULLPOINT_MLS_NOINLINE KOKKOS_FUNCTION FitInfo general_constrained_fit(int i, const TX& tx, const SX& sx,
                                                                      const Offsets& offsets, const Indices& indices,
                                                                      int self, const MlsParams& p, const SF& f,
                                                                      const double (&fi)[K], double (&g)[K][D]) {
  const auto s = make_stencil<D>(i, tx, sx, offsets, indices, self, p);
  std::uint32_t st = s.status;
  if (!(st & neighbor_status::not_finite)) st |= constrained_gradient<D, K>(s, f, fi, p.max_condition, g);
  return {st, s.ell};
}

template <int D, int K, class TX, class SX, class Offsets, class Indices, class SF>
HULLPOINT_MLS_NOINLINE KOKKOS_FUNCTION FitInfo general_centred_fit(int i, const TX& tx, const SX& sx,
                                                                  const Offsets& offsets, const Indices& indices,
                                                                  int self, const MlsParams& p, const SF& f, int k0,
                                                                  int kc, double (&g)[K][D], double (&c)[K]) {
  const auto s = make_stencil<D>(i, tx, sx, offsets, indices, self, p);
  std::uint32_t st = s.status;
  if (!(st & neighbor_status::not_finite)) st |= centred_fit<D, K>(s, f, k0, kc, p.max_condition, g, c);
  return {st, s.ell};
}

// (M7-M9): gradients g of K source fields f through the target's values fi.
template <int D, int K, class TX, class SX, class Offsets, class Indices, class SF>
KOKKOS_FORCEINLINE_FUNCTION FitInfo constrained_fit_at(int i, const TX& tx, const SX& sx, const Offsets& offsets,
                                                  const Indices& indices, int self, const MlsParams& p, const SF& f,
                                                  const double (&fi)[K], double (&g)[K][D]) {
  for (int k = 0; k < K; ++k)
    for (int b = 0; b < D; ++b) g[k][b] = 0.0;
  if (p.weight != MlsWeight::kernel) {
    const auto h = make_unscaled<D>(i, tx, sx, offsets, indices, self, p);
    std::uint32_t st = 0;
    double ell = 0.0;
    const bool done = p.weight == MlsWeight::inverse_square
                          ? constrained_gradient_unscaled<D, K, true>(h, f, fi, p.max_condition, g, st, ell)
                          : constrained_gradient_unscaled<D, K, false>(h, f, fi, p.max_condition, g, st, ell);
    if (done) {
      if (st & neighbor_status::not_finite)
        for (int k = 0; k < K; ++k)
          for (int b = 0; b < D; ++b) g[k][b] = 0.0;
      return {st, ell};
    }
  }
  return general_constrained_fit<D, K>(i, tx, sx, offsets, indices, self, p, f, fi, g);
}

// (M4-M6): gradients g and intercepts c of source field components
// k0 .. k0 + kc - 1 (kc <= K).
template <int D, int K, class TX, class SX, class Offsets, class Indices, class SF>
KOKKOS_FORCEINLINE_FUNCTION FitInfo centred_fit_at(int i, const TX& tx, const SX& sx, const Offsets& offsets,
                                              const Indices& indices, int self, const MlsParams& p, const SF& f,
                                              int k0, int kc, double (&g)[K][D], double (&c)[K]) {
  for (int k = 0; k < K; ++k) {
    c[k] = 0.0;
    for (int b = 0; b < D; ++b) g[k][b] = 0.0;
  }
  if (p.weight != MlsWeight::kernel) {
    const auto h = make_unscaled<D>(i, tx, sx, offsets, indices, self, p);
    std::uint32_t st = 0;
    double ell = 0.0;
    const bool done = p.weight == MlsWeight::inverse_square
                          ? centred_fit_unscaled<D, K, true>(h, f, k0, kc, p.max_condition, g, c, st, ell)
                          : centred_fit_unscaled<D, K, false>(h, f, k0, kc, p.max_condition, g, c, st, ell);
    if (done) {
      if (st & neighbor_status::not_finite)
        for (int k = 0; k < K; ++k) {
          c[k] = 0.0;
          for (int b = 0; b < D; ++b) g[k][b] = 0.0;
        }
      return {st, ell};
    }
  }
  return general_centred_fit<D, K>(i, tx, sx, offsets, indices, self, p, f, k0, kc, g, c);
}

// centred_fit_at out of line, for kernels where it is the rare path.
template <int D, int K, class TX, class SX, class Offsets, class Indices, class SF>
HULLPOINT_MLS_NOINLINE KOKKOS_FUNCTION FitInfo centred_fit_at_cold(int i, const TX& tx, const SX& sx,
                                                                  const Offsets& offsets, const Indices& indices,
                                                                  int self, const MlsParams& p, const SF& f, int k0,
                                                                  int kc, double (&g)[K][D], double (&c)[K]) {
  return centred_fit_at<D, K>(i, tx, sx, offsets, indices, self, p, f, k0, kc, g, c);
}

}  // namespace hullpoint::detail
