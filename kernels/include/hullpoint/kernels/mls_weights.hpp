#pragma once
// MLS weight functions and fit parameters (METHOD.md 4.4, 4.5, 2.8).

#include <hullpoint/core/kokkos_compat.hpp>

namespace hullpoint {

enum class MlsWeight {
  uniform,         // W0: w = 1
  inverse_square,  // W1 (default): w = 1 / r^2
  kernel           // W2: cubic B-spline of r / h with unit support, h = kernel_support * max_j r_ij
};

struct MlsParams {
  MlsWeight weight = MlsWeight::inverse_square;
  // kappa_h of W2; above 1 every neighbour keeps w > 0 (METHOD.md asks >= 1.2).
  double kernel_support = 1.5;
  // Fits whose matrix has a larger 2-norm condition number take the
  // pseudo-inverse path (METHOD.md 2.6 step 3) and are flagged degenerate.
  double max_condition = 1e8;
  // Neighbours closer than this times the largest neighbour distance are
  // coincident: excluded from the fits and flagged (METHOD.md 2.8). Also the
  // distance from the axis, in the same unit, below which the on-axis limits
  // of the axisymmetric hoop terms are used (METHOD.md 4.6).
  double coincident_tolerance = 1e-8;
};

namespace detail {

// Weight of a neighbour at squared distance q2 in coordinates scaled by the
// largest neighbour distance (so q2 <= 1). Weights only matter up to a common
// factor, so W1 in scaled coordinates equals W1 in physical ones.
KOKKOS_INLINE_FUNCTION double mls_weight(MlsWeight kind, double kernel_support, double q2) {
  switch (kind) {
    case MlsWeight::uniform: return 1.0;
    case MlsWeight::kernel: {
      // M4 spline rescaled to support [0, 1): 1 - 6q^2 + 6q^3, then 2 (1 - q)^3.
      const double q = math::sqrt(q2) / kernel_support;
      if (q < 0.5) return 1.0 - 6.0 * q * q * (1.0 - q);
      if (q < 1.0) {
        const double t = 1.0 - q;
        return 2.0 * t * t * t;
      }
      return 0.0;
    }
    case MlsWeight::inverse_square:
    default: return 1.0 / q2;
  }
}

}  // namespace detail
}  // namespace hullpoint
