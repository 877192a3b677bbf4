// Symmetric eigen-decomposition on every backend against Eigen's
// SelfAdjointEigenSolver, on 10,000+ random matrices per size including
// repeated eigenvalues, rank-1 matrices and condition number 1e12.
#include <hullpoint/core/sym_eigen.hpp>

#include <backends.hpp>
#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <random>

namespace {

using hullpoint::Mat;

// Random symmetric matrices Q diag(l) Q^T of assorted spectra.
template <int D>
std::vector<Mat<D>> random_symmetric(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Mat<D>> out;
  out.reserve(n);
  for (int k = 0; k < n; ++k) {
    Eigen::Matrix<double, D, D> g;
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) g(r, c) = u(rng);
    Eigen::HouseholderQR<Eigen::Matrix<double, D, D>> qr(g);
    Eigen::Matrix<double, D, D> q = qr.householderQ();
    Eigen::Matrix<double, D, 1> l;
    const double scale = std::pow(10.0, 6.0 * u(rng));
    switch (k % 5) {
      case 0: for (int a = 0; a < D; ++a) l(a) = u(rng); break;             // general, indefinite
      case 1: l.setConstant(u(rng)); if (D == 3) l(2) = u(rng); break;       // repeated pair
      case 2: l.setZero(); l(0) = 1.0 + u(rng); break;                       // rank 1
      case 3: for (int a = 0; a < D; ++a) l(a) = std::pow(10.0, -12.0 * a / (D - 1)); break;  // cond 1e12
      default: l.setConstant(0.5); break;                                    // fully repeated
    }
    Eigen::Matrix<double, D, D> a = scale * q * l.asDiagonal() * q.transpose();
    Mat<D> m;
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) m(r, c) = 0.5 * (a(r, c) + a(c, r));
    out.push_back(m);
  }
  return out;
}

template <class Space, int D>
void check_against_eigen(unsigned seed) {
  constexpr int n = 10000;
  const auto host = random_symmetric<D>(n, seed);
  auto in = hullpoint::test::to_device<Space>(host, "hullpoint::test::matrices");
  Kokkos::View<hullpoint::SymEigen<D>*, typename Space::memory_space> out("hullpoint::test::eigen", n);
  Kokkos::parallel_for(
      "hullpoint::test::sym_eigen", Kokkos::RangePolicy<Space>(0, n),
      KOKKOS_LAMBDA(int k) { out(k) = hullpoint::sym_eigen(in(k)); });
  auto res = hullpoint::test::to_host(out);

  // Tolerances relative to the matrix norm: backward-stable algorithms give
  // eigenvalue errors of a few ulps times ||A||.
  const double tol = 1e-13;
  for (int k = 0; k < n; ++k) {
    Eigen::Matrix<double, D, D> a;
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) a(r, c) = host[k](r, c);
    const double anorm = a.norm();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>> ref(a);
    const auto& e = res(k);
    Eigen::Matrix<double, D, D> R;
    Eigen::Matrix<double, D, 1> l;
    for (int r = 0; r < D; ++r) {
      l(r) = e.lambda[r];
      for (int c = 0; c < D; ++c) R(r, c) = e.R(r, c);
    }
    INFO("matrix " << k << "\n" << a);
    for (int j = 0; j < D; ++j) {
      CHECK(std::abs(l(j) - ref.eigenvalues()(D - 1 - j)) <= tol * anorm);  // Eigen sorts ascending
      if (j > 0) CHECK(l(j) <= l(j - 1));
    }
    CHECK((R.transpose() * R - Eigen::Matrix<double, D, D>::Identity()).norm() <= tol * 10);
    CHECK((R * l.asDiagonal() * R.transpose() - a).norm() <= tol * anorm * 10);
  }
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("sym_eigen 2x2 matches Eigen on 10000 random matrices", "[core][eigen]", Backends) {
  check_against_eigen<TestType, 2>(12u);
}

TEMPLATE_LIST_TEST_CASE("sym_eigenvalues 2x2 are sym_eigen's eigenvalues bit for bit", "[core][eigen]", Backends) {
  using Space = TestType;
  constexpr int n = 10000;
  auto host = random_symmetric<2>(n, 15u);
  for (int k = 0; k < n; k += 7) host[k] *= 1e-200;  // scaling: entries whose squares underflow
  for (int k = 3; k < n; k += 7) host[k] *= 1e200;   // and overflow
  auto in = hullpoint::test::to_device<Space>(host, "hullpoint::test::matrices");
  Kokkos::View<hullpoint::Vec<2>*, typename Space::memory_space> values("hullpoint::test::values", n), full(
      "hullpoint::test::full", n);
  Kokkos::parallel_for(
      "hullpoint::test::sym_eigenvalues", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int k) {
        values(k) = hullpoint::sym_eigenvalues(in(k));
        full(k) = hullpoint::sym_eigen(in(k)).lambda;
      });
  auto v = hullpoint::test::to_host(values);
  auto f = hullpoint::test::to_host(full);
  for (int k = 0; k < n; ++k) {
    INFO("matrix " << k);
    CHECK(v(k)[0] == f(k)[0]);
    CHECK(v(k)[1] == f(k)[1]);
    CHECK(v(k)[1] <= v(k)[0]);
  }
}

TEMPLATE_LIST_TEST_CASE("sym_eigen 3x3 matches Eigen on 10000 random matrices", "[core][eigen]", Backends) {
  check_against_eigen<TestType, 3>(13u);
}

TEMPLATE_LIST_TEST_CASE("sym_pseudo_inverse recovers the rank and the Moore-Penrose inverse", "[core][eigen]", Backends) {
  using Space = TestType;
  constexpr int n = 10000;
  const auto host = random_symmetric<3>(n, 14u);
  auto in = hullpoint::test::to_device<Space>(host, "hullpoint::test::matrices");
  Kokkos::View<Mat<3>*, typename Space::memory_space> pinv("hullpoint::test::pinv", n);
  Kokkos::View<int*, typename Space::memory_space> rank("hullpoint::test::rank", n);
  Kokkos::parallel_for(
      "hullpoint::test::pinv", Kokkos::RangePolicy<Space>(0, n),
      KOKKOS_LAMBDA(int k) { pinv(k) = hullpoint::sym_pseudo_inverse(in(k), 1e-10, rank(k)); });
  auto p = hullpoint::test::to_host(pinv);
  auto r = hullpoint::test::to_host(rank);
  for (int k = 0; k < n; ++k) {
    Eigen::Matrix3d a, pi;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) { a(i, j) = host[k](i, j); pi(i, j) = p(k)(i, j); }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> ref(a);
    const double lmax = ref.eigenvalues().cwiseAbs().maxCoeff();
    int expected_rank = 0;
    for (int j = 0; j < 3; ++j) expected_rank += std::abs(ref.eigenvalues()(j)) > 1e-10 * lmax ? 1 : 0;
    INFO("matrix " << k << "\n" << a);
    CHECK(r(k) == expected_rank);
    // Penrose condition A A+ A = A, relative to ||A||.
    CHECK((a * pi * a - a).norm() <= 1e-9 * a.norm());
  }
}
