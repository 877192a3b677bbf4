#pragma once
// -Q:D per stress point for packed (symmetric) or full Q.

#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/sym_tensor.hpp>

namespace hullpoint::detail {

template <class Geometry, bool Full, class QView, class LView, class Out>
struct ViscousDissipationKernel {
  static constexpr int D = Geometry::dim;
  QView q;
  LView l;
  Out out;

  KOKKOS_INLINE_FUNCTION void operator()(int i) const {
    double work = 0.0;  // Q : D
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) {
        const double d_ab = 0.5 * (l(i, a * D + b) + l(i, b * D + a));
        const double q_ab = Full ? q(i, a * D + b) : q(i, sym_index<D>(a, b));
        work += q_ab * d_ab;
      }
    if (Geometry::axisymmetric) work += q(i, Full ? D * D : 3) * l(i, D * D);
    out(i) = -work;
  }
};

}  // namespace hullpoint::detail
