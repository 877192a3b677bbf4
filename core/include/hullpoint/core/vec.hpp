#pragma once
// Fixed-size vector in registers, usable on host and device.

#include <hullpoint/core/kokkos_compat.hpp>

namespace hullpoint {

template <int D>
struct Vec {
  static_assert(D >= 1 && D <= 4, "hullpoint::Vec supports 1 to 4 components");
  static constexpr int size = D;
  double v[D];

  KOKKOS_INLINE_FUNCTION double& operator[](int a) { return v[a]; }
  KOKKOS_INLINE_FUNCTION const double& operator[](int a) const { return v[a]; }

  KOKKOS_INLINE_FUNCTION static Vec zero() {
    Vec r{};
    for (int a = 0; a < D; ++a) r.v[a] = 0.0;
    return r;
  }
  KOKKOS_INLINE_FUNCTION Vec& operator+=(const Vec& o) {
    for (int a = 0; a < D; ++a) v[a] += o.v[a];
    return *this;
  }
  KOKKOS_INLINE_FUNCTION Vec& operator-=(const Vec& o) {
    for (int a = 0; a < D; ++a) v[a] -= o.v[a];
    return *this;
  }
  KOKKOS_INLINE_FUNCTION Vec& operator*=(double s) {
    for (int a = 0; a < D; ++a) v[a] *= s;
    return *this;
  }
};

template <int D>
KOKKOS_INLINE_FUNCTION Vec<D> operator+(Vec<D> a, const Vec<D>& b) { return a += b; }
template <int D>
KOKKOS_INLINE_FUNCTION Vec<D> operator-(Vec<D> a, const Vec<D>& b) { return a -= b; }
template <int D>
KOKKOS_INLINE_FUNCTION Vec<D> operator-(Vec<D> a) { return a *= -1.0; }
template <int D>
KOKKOS_INLINE_FUNCTION Vec<D> operator*(double s, Vec<D> a) { return a *= s; }
template <int D>
KOKKOS_INLINE_FUNCTION Vec<D> operator*(Vec<D> a, double s) { return a *= s; }

template <int D>
KOKKOS_INLINE_FUNCTION double dot(const Vec<D>& a, const Vec<D>& b) {
  double s = 0.0;
  for (int k = 0; k < D; ++k) s += a.v[k] * b.v[k];
  return s;
}
template <int D>
KOKKOS_INLINE_FUNCTION double norm2(const Vec<D>& a) { return dot(a, a); }
template <int D>
KOKKOS_INLINE_FUNCTION double norm(const Vec<D>& a) { return math::sqrt(dot(a, a)); }

KOKKOS_INLINE_FUNCTION Vec<3> cross(const Vec<3>& a, const Vec<3>& b) {
  return Vec<3>{{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
// z-component of the 2D cross product: twice the signed area of (0, a, b).
KOKKOS_INLINE_FUNCTION double cross(const Vec<2>& a, const Vec<2>& b) { return a[0] * b[1] - a[1] * b[0]; }

}  // namespace hullpoint
