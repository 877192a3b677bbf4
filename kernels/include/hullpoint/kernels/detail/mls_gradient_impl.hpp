#pragma once
// Functors behind mls_gradient.hpp: one thread per target particle.

#include <hullpoint/core/geometry.hpp>
#include <hullpoint/kernels/detail/mls_particle_fit.hpp>

#include <cstdint>

namespace hullpoint::detail {

// In rz: a target within the coincidence radius of the axis, relative to its
// largest neighbour distance ell, takes the on-axis limit of the hoop rate.
KOKKOS_INLINE_FUNCTION bool on_axis(double r, const MlsParams& p, double ell) {
  return math::abs(r) <= p.coincident_tolerance * ell;
}

// Writes L (in-plane a * dim + b, then the hoop rate u_r / r for rz). On the
// axis the hoop rate is the limit L_rr (M12).
template <class Geometry, class LOut>
KOKKOS_INLINE_FUNCTION void write_gradient(const LOut& L, int i, const double (&g)[Geometry::dim][Geometry::dim],
                                           const double (&ui)[Geometry::dim], double r, bool axis,
                                           std::uint32_t& status) {
  constexpr int D = Geometry::dim;
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) L(i, a * D + b) = g[a][b];
  if constexpr (Geometry::axisymmetric) {
    double hoop = axis ? g[0][0] : ui[0] / r;
    if (!math::isfinite(hoop)) {
      hoop = 0.0;
      status |= neighbor_status::not_finite;
    }
    L(i, D * D) = hoop;
  } else {
    (void)ui;
    (void)r;
    (void)axis;
    (void)status;
  }
}

// Gradient of the target's velocity field, dual (M7-M9) or collocated.
// Constrained: the fit passes through the target's own u. Centred: the
// unconstrained fit of the neighbours alone (M4-M5); the own u then only
// enters the hoop rate.
template <class Geometry, bool Constrained, class TX, class TU, class SX, class SU, class Offsets, class Indices,
          class LOut, class StatusOut>
struct VelocityGradientKernel {
  TX tx;
  TU tu;
  SX sx;
  SU su;
  Offsets offsets;
  Indices indices;
  MlsParams params;
  LOut L;
  StatusOut status;
  bool collocated;

  KOKKOS_INLINE_FUNCTION void operator()(int i) const {
    constexpr int D = Geometry::dim;
    std::uint32_t st = 0;
    double ui[D];
    for (int a = 0; a < D; ++a) {
      ui[a] = tu(i, a);
      if (!math::isfinite(ui[a])) st |= neighbor_status::not_finite;
    }
    double g[D][D];
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) g[a][b] = 0.0;
    FitInfo info{0u, 0.0};
    if (!st) {
      const int self = collocated ? i : -1;
      if constexpr (Constrained) {
        info = constrained_fit_at<D, D>(i, tx, sx, offsets, indices, self, params, su, ui, g);
      } else {
        double c[D];
        info = centred_fit_at<D, D>(i, tx, sx, offsets, indices, self, params, su, 0, D, g, c);
      }
      st = info.status;
    }
    if (st & neighbor_status::not_finite)
      for (int a = 0; a < D; ++a) ui[a] = 0.0;
    write_gradient<Geometry>(L, i, g, ui, tx(i, 0), on_axis(tx(i, 0), params, info.ell), st);
    status(i) = st;
  }
};

// Stress-point velocity as the intercept of the unconstrained fit (M10).
template <class Geometry, class TX, class SX, class SU, class Offsets, class Indices, class UOut, class StatusOut>
struct InterceptVelocityKernel {
  TX tx;
  SX sx;
  SU su;
  Offsets offsets;
  Indices indices;
  MlsParams params;
  UOut u;
  StatusOut status;

  KOKKOS_INLINE_FUNCTION void operator()(int i) const {
    constexpr int D = Geometry::dim;
    double g[D][D], c[D];
    const FitInfo info = centred_fit_at<D, D>(i, tx, sx, offsets, indices, -1, params, su, 0, D, g, c);
    for (int a = 0; a < D; ++a) u(i, a) = c[a];
    status(i) = info.status;
  }
};

}  // namespace hullpoint::detail
