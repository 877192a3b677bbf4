#pragma once
// Symmetric second-order tensors stored packed (Voigt order), host and device.
//   2D: xx, yy, xy          3D: xx, yy, zz, yz, xz, xy
//   axisymmetric (r, z): rr, zz, rz and the hoop component tt (theta-theta)

#include <hullpoint/core/mat.hpp>

namespace hullpoint {

// Packed position of component (a, b) of a symmetric D x D tensor.
template <int D>
KOKKOS_INLINE_FUNCTION constexpr int sym_index(int a, int b) {
  if (a == b) return a;
  if (D == 2) return 2;
  return 6 - a - b;  // 3D: yz (a+b=3) -> 3, xz (2) -> 4, xy (1) -> 5
}

template <int D>
struct SymTensor {
  static_assert(D == 2 || D == 3, "hullpoint::SymTensor is 2D or 3D");
  static constexpr int ncomp = D * (D + 1) / 2;
  double c[ncomp];

  KOKKOS_INLINE_FUNCTION static SymTensor zero() {
    SymTensor t{};
    for (int k = 0; k < ncomp; ++k) t.c[k] = 0.0;
    return t;
  }
  KOKKOS_INLINE_FUNCTION double operator()(int a, int b) const { return c[sym_index<D>(a, b)]; }
  KOKKOS_INLINE_FUNCTION double& operator()(int a, int b) { return c[sym_index<D>(a, b)]; }

  KOKKOS_INLINE_FUNCTION Mat<D> to_mat() const {
    Mat<D> m{};
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) m(a, b) = (*this)(a, b);
    return m;
  }
  // Symmetric part of a full matrix.
  KOKKOS_INLINE_FUNCTION static SymTensor sym(const Mat<D>& m) {
    SymTensor t{};
    for (int a = 0; a < D; ++a)
      for (int b = a; b < D; ++b) t(a, b) = 0.5 * (m(a, b) + m(b, a));
    return t;
  }
  KOKKOS_INLINE_FUNCTION SymTensor& operator+=(const SymTensor& o) {
    for (int k = 0; k < ncomp; ++k) c[k] += o.c[k];
    return *this;
  }
  KOKKOS_INLINE_FUNCTION SymTensor& operator*=(double s) {
    for (int k = 0; k < ncomp; ++k) c[k] *= s;
    return *this;
  }
  KOKKOS_INLINE_FUNCTION double trace() const {
    double t = 0.0;
    for (int a = 0; a < D; ++a) t += c[a];
    return t;
  }
};

// s : t, counting off-diagonal components twice.
template <int D>
KOKKOS_INLINE_FUNCTION double double_dot(const SymTensor<D>& s, const SymTensor<D>& t) {
  double r = 0.0;
  for (int k = 0; k < SymTensor<D>::ncomp; ++k) r += (k < D ? 1.0 : 2.0) * s.c[k] * t.c[k];
  return r;
}

// In-plane (r, z) tensor plus the hoop component, for 2D axisymmetric stress.
struct AxiSymTensor {
  static constexpr int ncomp = 4;
  double c[ncomp];  // rr, zz, rz, tt

  KOKKOS_INLINE_FUNCTION static AxiSymTensor zero() { return AxiSymTensor{{0.0, 0.0, 0.0, 0.0}}; }
  KOKKOS_INLINE_FUNCTION SymTensor<2> in_plane() const { return SymTensor<2>{{c[0], c[1], c[2]}}; }
  KOKKOS_INLINE_FUNCTION double hoop() const { return c[3]; }
  KOKKOS_INLINE_FUNCTION double trace() const { return c[0] + c[1] + c[3]; }
};

KOKKOS_INLINE_FUNCTION double double_dot(const AxiSymTensor& s, const AxiSymTensor& t) {
  return s.c[0] * t.c[0] + s.c[1] * t.c[1] + 2.0 * s.c[2] * t.c[2] + s.c[3] * t.c[3];
}

}  // namespace hullpoint
