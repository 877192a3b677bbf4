#pragma once
// Fixed-size dense square matrix in registers (row-major), host and device.

#include <hullpoint/core/vec.hpp>

namespace hullpoint {

template <int N>
struct Mat {
  static_assert(N >= 1 && N <= 4, "hullpoint::Mat supports 1x1 to 4x4");
  static constexpr int size = N;
  double m[N][N];

  KOKKOS_INLINE_FUNCTION double& operator()(int r, int c) { return m[r][c]; }
  KOKKOS_INLINE_FUNCTION const double& operator()(int r, int c) const { return m[r][c]; }

  KOKKOS_INLINE_FUNCTION static Mat zero() {
    Mat a{};
    for (int r = 0; r < N; ++r)
      for (int c = 0; c < N; ++c) a.m[r][c] = 0.0;
    return a;
  }
  KOKKOS_INLINE_FUNCTION static Mat identity() {
    Mat a = zero();
    for (int r = 0; r < N; ++r) a.m[r][r] = 1.0;
    return a;
  }
  KOKKOS_INLINE_FUNCTION Mat& operator+=(const Mat& o) {
    for (int r = 0; r < N; ++r)
      for (int c = 0; c < N; ++c) m[r][c] += o.m[r][c];
    return *this;
  }
  KOKKOS_INLINE_FUNCTION Mat& operator*=(double s) {
    for (int r = 0; r < N; ++r)
      for (int c = 0; c < N; ++c) m[r][c] *= s;
    return *this;
  }
};

template <int N>
KOKKOS_INLINE_FUNCTION Vec<N> operator*(const Mat<N>& a, const Vec<N>& x) {
  Vec<N> y = Vec<N>::zero();
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) y[r] += a.m[r][c] * x[c];
  return y;
}

template <int N>
KOKKOS_INLINE_FUNCTION Mat<N> operator*(const Mat<N>& a, const Mat<N>& b) {
  Mat<N> p = Mat<N>::zero();
  for (int r = 0; r < N; ++r)
    for (int k = 0; k < N; ++k)
      for (int c = 0; c < N; ++c) p.m[r][c] += a.m[r][k] * b.m[k][c];
  return p;
}

template <int N>
KOKKOS_INLINE_FUNCTION Mat<N> transpose(const Mat<N>& a) {
  Mat<N> t{};
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) t.m[r][c] = a.m[c][r];
  return t;
}

// y = A^T x
template <int N>
KOKKOS_INLINE_FUNCTION Vec<N> transpose_times(const Mat<N>& a, const Vec<N>& x) {
  Vec<N> y = Vec<N>::zero();
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) y[c] += a.m[r][c] * x[r];
  return y;
}

// a += s * x y^T
template <int N>
KOKKOS_INLINE_FUNCTION void add_outer(Mat<N>& a, double s, const Vec<N>& x, const Vec<N>& y) {
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) a.m[r][c] += s * x[r] * y[c];
}

template <int N>
KOKKOS_INLINE_FUNCTION double trace(const Mat<N>& a) {
  double t = 0.0;
  for (int r = 0; r < N; ++r) t += a.m[r][r];
  return t;
}

}  // namespace hullpoint
