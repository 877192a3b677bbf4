#pragma once
// Functors behind mls_divergence.hpp: one thread per velocity point.

#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/sym_tensor.hpp>
#include <hullpoint/kernels/detail/mls_particle_fit.hpp>

#include <cstdint>

namespace hullpoint::detail {

// Divergence of a packed symmetric tensor field from its fitted gradients g
// and intercepts c (M5, M13). axis_radius: within it the hoop terms take
// their on-axis limits.
template <class Geometry>
KOKKOS_INLINE_FUNCTION Vec<Geometry::dim> divergence_from_fit(
    const double (&g)[Geometry::stress_components][Geometry::dim], const double (&c)[Geometry::stress_components],
    double r, double axis_radius) {
  constexpr int D = Geometry::dim;
  Vec<D> div = Vec<D>::zero();
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) div[a] += g[sym_index<D>(a, b)][b];
  if constexpr (Geometry::axisymmetric) {
    // rr = 0, zz = 1, rz = 2, tt = 3
    if (math::abs(r) <= axis_radius) {
      div[0] += g[0][0] - g[3][0];
      div[1] += g[2][0];
    } else {
      div[0] += (c[0] - c[3]) / r;
      div[1] += c[2] / r;
    }
  } else {
    (void)c;
    (void)r;
    (void)axis_radius;
  }
  return div;
}

template <class Geometry, class TX, class SX, class SF, class Offsets, class Indices, class DivOut, class StatusOut>
struct StressDivergenceKernel {
  TX tx;
  SX sx;
  SF stress;
  Offsets offsets;
  Indices indices;
  MlsParams params;
  DivOut div;
  StatusOut status;

  KOKKOS_INLINE_FUNCTION void operator()(int i) const {
    constexpr int D = Geometry::dim;
    constexpr int NC = Geometry::stress_components;
    Vec<D> d = Vec<D>::zero();
    std::uint32_t st = 0;
    bool done = false;
    if constexpr (!Geometry::axisymmetric) {  // no intercepts needed: contract the shape functions
      if (params.weight != MlsWeight::kernel) {
        const auto h = make_unscaled<D>(i, tx, sx, offsets, indices, -1, params);
        double ell = 0.0;
        done = params.weight == MlsWeight::inverse_square
                   ? divergence_unscaled<D, NC, true>(h, stress, params.max_condition, d, st, ell)
                   : divergence_unscaled<D, NC, false>(h, stress, params.max_condition, d, st, ell);
        if (done && (st & neighbor_status::not_finite)) d = Vec<D>::zero();
      }
    }
    if (!done) {
      double g[NC][D], c[NC];
      const FitInfo info =
          Geometry::axisymmetric
              ? centred_fit_at<D, NC>(i, tx, sx, offsets, indices, -1, params, stress, 0, NC, g, c)
              : centred_fit_at_cold<D, NC>(i, tx, sx, offsets, indices, -1, params, stress, 0, NC, g, c);
      st = info.status;
      if (!(st & neighbor_status::not_finite)) {
        d = divergence_from_fit<Geometry>(g, c, tx(i, 0), params.coincident_tolerance * info.ell);
        if (!all_finite(d)) {
          d = Vec<D>::zero();
          st |= neighbor_status::not_finite;
        }
      }
    }
    for (int a = 0; a < D; ++a) div(i, a) = d[a];
    status(i) = st;
  }
};

// Intercepts (M6) of any number of source fields, Chunk components per pass
// so the accumulators stay in registers.
template <int D, class TX, class SX, class SF, class Offsets, class Indices, class VOut, class StatusOut>
struct InterpolateKernel {
  static constexpr int Chunk = 4;
  TX tx;
  SX sx;
  SF fields;
  Offsets offsets;
  Indices indices;
  MlsParams params;
  VOut values;
  StatusOut status;

  KOKKOS_INLINE_FUNCTION void operator()(int i) const {
    const int nf = static_cast<int>(fields.extent(1));
    std::uint32_t st = 0;
    double g[Chunk][D], c[Chunk];
    int k0 = 0;
    do {  // at least once, so the status is set even without fields
      const int kc = math::min(Chunk, nf - k0);
      st |= centred_fit_at<D, Chunk>(i, tx, sx, offsets, indices, -1, params, fields, k0, kc, g, c).status;
      for (int k = 0; k < kc; ++k) values(i, k0 + k) = c[k];
      k0 += Chunk;
    } while (k0 < nf && !(st & neighbor_status::not_finite));
    if (st & neighbor_status::not_finite)  // every component, not just the chunk that failed
      for (int k = 0; k < nf; ++k) values(i, k) = 0.0;
    status(i) = st;
  }
};

}  // namespace hullpoint::detail
