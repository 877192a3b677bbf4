#pragma once
// The scaled frame of one target (N2-N5): from the anisotropy tensor
// A = (1/|N|) sum x_ij x_ij^T over its previous neighbors, the map
// xi = M x with M = diag(1/f) R^T and f_k the blended principal scales.

#include <hullpoint/core/mat.hpp>
#include <hullpoint/core/sym_eigen.hpp>
#include <hullpoint/kernels/interior_hull_params.hpp>

namespace hullpoint::detail::hull {

template <int Dim>
struct ScaledFrame {
  Mat<Dim> M;          // xi = M x
  double lambda_max;   // largest eigenvalue of A; 0 without previous neighbors
  bool has_tensor;     // A came from at least one previous neighbor
  bool scaled;         // M is not the identity
};

template <int Dim>
KOKKOS_INLINE_FUNCTION ScaledFrame<Dim> isotropic_frame() {
  return ScaledFrame<Dim>{Mat<Dim>::identity(), 0.0, false, false};
}

// A_sum = sum x x^T over `count` previous neighbors.
template <int Dim>
KOKKOS_INLINE_FUNCTION ScaledFrame<Dim> blended_frame(Mat<Dim> A_sum, int count, double blend, BlendMean mean,
                                                      double floor) {
  ScaledFrame<Dim> frame = isotropic_frame<Dim>();
  if (count <= 0) return frame;
  A_sum *= 1.0 / count;
  const SymEigen<Dim> e = sym_eigen(A_sum);
  double s[Dim], smean = 0.0;
  for (int k = 0; k < Dim; ++k) {
    s[k] = math::sqrt(math::max(e.lambda[k], 0.0));
    smean += s[k] / Dim;
  }
  if (!math::isfinite(smean)) return frame;
  frame.lambda_max = math::max(e.lambda[0], 0.0);
  frame.has_tensor = true;
  // Too few previous neighbors to define principal axes, or all at i: isotropic.
  if (count < Dim || !(smean > 0.0)) return frame;
  frame.scaled = true;
  for (int k = 0; k < Dim; ++k) {
    double f;
    if (mean == BlendMean::geometric) {
      f = s[k] > 0.0 ? math::pow(s[k], blend) * math::pow(smean, 1.0 - blend) : 0.0;
    } else if (mean == BlendMean::harmonic) {
      f = s[k] > 0.0 ? 1.0 / (blend / s[k] + (1.0 - blend) / smean) : 0.0;
    } else {
      f = blend * s[k] + (1.0 - blend) * smean;
    }
    f = math::max(f, floor * smean);  // collinear previous neighbors
    for (int a = 0; a < Dim; ++a) frame.M(k, a) = e.R(a, k) / f;
  }
  return frame;
}

}  // namespace hullpoint::detail::hull
