#pragma once
// Geometry of the boundary augmentation (N8-N11) and of symmetry mirror
// images (METHOD 2.5): outward normal, ghost offset, plane activation,
// reflections. All offsets are relative to the target x_i.

#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/particle_flags.hpp>

#include <cstdint>

namespace hullpoint::detail::hull {

// (N10): n_out = -sum_j n_ij / |sum_j n_ij| over the candidate slots
// order[0..n) with use[s], summed in that (canonical) order so that the
// round-off does not depend on list order. False when the sum vanishes to
// rounding, i.e. the directions balance.
template <int Dim>
KOKKOS_INLINE_FUNCTION bool normal_from_candidates(const double (*x)[Dim], const bool* use, const int* order, int n,
                                                   double* nout) {
  double sum[Dim];
  for (int a = 0; a < Dim; ++a) sum[a] = 0.0;
  int count = 0;
  for (int t = 0; t < n; ++t) {
    const int s = order[t];
    if (!use[s]) continue;
    double r2 = 0.0;
    for (int a = 0; a < Dim; ++a) r2 += x[s][a] * x[s][a];
    const double inv = 1.0 / math::sqrt(r2);
    for (int a = 0; a < Dim; ++a) sum[a] += x[s][a] * inv;
    ++count;
  }
  double len2 = 0.0;
  for (int a = 0; a < Dim; ++a) len2 += sum[a] * sum[a];
  const double len = math::sqrt(len2);
  if (!(len > 1e-12 * count)) return false;
  for (int a = 0; a < Dim; ++a) nout[a] = -sum[a] / len;
  return true;
}

// A caller's normal, normalised; false for zero or non-finite rows.
template <int Dim>
KOKKOS_INLINE_FUNCTION bool normalize_normal(double* n) {
  double len2 = 0.0;
  for (int a = 0; a < Dim; ++a) len2 += n[a] * n[a];
  if (!math::isfinite(len2) || !(len2 > 0.0)) return false;
  const double inv = 1.0 / math::sqrt(len2);
  for (int a = 0; a < Dim; ++a) n[a] *= inv;
  return true;
}

// (N9): d_g = beta sqrt(lambda_max(A)) (or beta lambda_max, the literal
// reading); without a tensor, beta times the nearest candidate distance.
KOKKOS_INLINE_FUNCTION double ghost_distance(double beta, bool literal, bool has_tensor, double lambda_max,
                                             double nearest) {
  if (has_tensor && lambda_max > 0.0) return beta * (literal ? lambda_max : math::sqrt(lambda_max));
  return beta * nearest;
}

// Axes a whose symmetry plane x_a = 0 is requested and passes within
// reach of x_i: bit a of the result.
template <int Dim>
KOKKOS_INLINE_FUNCTION int active_planes(std::uint32_t planes, const double* xi, double reach) {
  int mask = 0;
  for (int a = 0; a < Dim; ++a)
    if ((planes & (flags::symmetry_x << a)) && math::abs(xi[a]) <= reach) mask |= 1 << a;  // flags::symmetry(a), host-only
  return mask;
}

// Offset from x_i of the mirror image of x_i + rel across the planes in
// `group` (a non-empty subset of the active axes).
template <int Dim>
KOKKOS_INLINE_FUNCTION void mirror_offset(const double* rel, const double* xi, int group, double* out) {
  for (int a = 0; a < Dim; ++a) out[a] = (group & (1 << a)) ? -rel[a] - 2.0 * xi[a] : rel[a];
}

}  // namespace hullpoint::detail::hull
