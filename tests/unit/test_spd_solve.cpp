// Pivoted Cholesky solve of small SPD / PSD systems on every backend against
// Eigen's LDLT, 10,000 random systems per size: well conditioned, condition
// number 1e12, and rank deficient (status and rank must say so).
#include <hullpoint/core/spd_solve.hpp>

#include <backends.hpp>
#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <limits>
#include <random>

namespace {

using hullpoint::Mat;
using hullpoint::SolveResult;
using hullpoint::SolveStatus;
using hullpoint::Vec;

template <int N>
struct System {
  Mat<N> A;
  Vec<N> b;
  int rank;
  double cond;
};

template <int N>
std::vector<System<N>> random_systems(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<System<N>> out;
  for (int k = 0; k < n; ++k) {
    Eigen::Matrix<double, N, N> g;
    for (int r = 0; r < N; ++r)
      for (int c = 0; c < N; ++c) g(r, c) = u(rng);
    Eigen::Matrix<double, N, N> q = Eigen::Matrix<double, N, N>::Identity();
    if constexpr (N > 1) q = Eigen::HouseholderQR<Eigen::Matrix<double, N, N>>(g).householderQ();
    Eigen::Matrix<double, N, 1> l;
    int rank = N;
    double cond = 1.0;
    switch (k % 3) {
      case 0:  // well conditioned
        for (int a = 0; a < N; ++a) l(a) = 0.5 + 0.5 * std::abs(u(rng));
        cond = 4.0;
        break;
      case 1:  // eigenvalues 1 .. 1e-12
        for (int a = 0; a < N; ++a) l(a) = std::pow(10.0, -12.0 * a / std::max(N - 1, 1));
        cond = N > 1 ? 1e12 : 1.0;
        break;
      default:  // rank deficient (1x1: a plain positive value)
        rank = N > 1 ? 1 + static_cast<int>(rng() % (N - 1)) : 1;
        for (int a = 0; a < N; ++a) l(a) = a < rank ? 0.5 + std::abs(u(rng)) : 0.0;
        cond = N > 1 ? 0.0 : 1.0;
        break;
    }
    const double scale = std::pow(10.0, 3.0 * u(rng));
    Eigen::Matrix<double, N, N> a = scale * q * l.asDiagonal() * q.transpose();
    Eigen::Matrix<double, N, 1> y;
    for (int r = 0; r < N; ++r) y(r) = u(rng);
    Eigen::Matrix<double, N, 1> b = a * y;  // in the range of A, so solvable
    System<N> s{};
    for (int r = 0; r < N; ++r) {
      s.b[r] = b(r);
      for (int c = 0; c < N; ++c) s.A(r, c) = 0.5 * (a(r, c) + a(c, r));
    }
    s.rank = rank;
    s.cond = cond;
    out.push_back(s);
  }
  return out;
}

template <class Space, int N>
void check_solve() {
  constexpr int n = 10000;
  const auto host = random_systems<N>(n, 100u + N);
  auto sys = hullpoint::test::to_device<Space>(host, "hullpoint::test::systems");
  Kokkos::View<Vec<N>*, typename Space::memory_space> x("hullpoint::test::x", n);
  Kokkos::View<SolveResult*, typename Space::memory_space> res("hullpoint::test::result", n);
  // The last pivot is at least lambda_min, so cond-1e12 systems stay above a
  // 1e-13 threshold, while exact zeros come out at round-off (~1e-15).
  Kokkos::parallel_for(
      "hullpoint::test::spd_solve", Kokkos::RangePolicy<Space>(0, n),
      KOKKOS_LAMBDA(int k) { res(k) = hullpoint::spd_solve(sys(k).A, sys(k).b, x(k), 1e-13); });
  auto hx = hullpoint::test::to_host(x);
  auto hr = hullpoint::test::to_host(res);
  for (int k = 0; k < n; ++k) {
    const auto& s = host[k];
    Eigen::Matrix<double, N, N> a;
    Eigen::Matrix<double, N, 1> b, xs;
    for (int r = 0; r < N; ++r) {
      b(r) = s.b[r];
      xs(r) = hx(k)[r];
      for (int c = 0; c < N; ++c) a(r, c) = s.A(r, c);
    }
    INFO("system " << k << " rank " << s.rank << " cond " << s.cond << "\n" << a);
    CHECK(hr(k).rank == s.rank);
    CHECK((hr(k).status == SolveStatus::ok) == (s.rank == N));
    CHECK((hr(k).status == SolveStatus::rank_deficient) == (s.rank < N));
    // Backward error: the residual is small relative to ||A|| ||x|| + ||b||.
    CHECK((a * xs - b).norm() <= 1e-11 * (a.norm() * xs.norm() + b.norm()));
    if (s.rank == N) {
      // Forward error against Eigen's LDLT: both are within about cond * eps
      // of the exact solution. (1x1: plain division; GCC 12 misreports
      // array bounds inside Eigen's 1x1 LDLT.)
      Eigen::Matrix<double, N, 1> ref;
      if constexpr (N == 1) ref(0) = b(0) / a(0, 0);
      else ref = a.ldlt().solve(b);
      CHECK((xs - ref).norm() <= 1e-13 * std::max(s.cond, 1.0) * ref.norm());
    }
  }
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("spd_solve 1x1 to 4x4 matches Eigen LDLT and reports rank", "[core][solve]", Backends) {
  check_solve<TestType, 1>();
  check_solve<TestType, 2>();
  check_solve<TestType, 3>();
  check_solve<TestType, 4>();
}

TEMPLATE_LIST_TEST_CASE("spd_solve reports non-finite input without NaN output", "[core][solve]", Backends) {
  using Space = TestType;
  Kokkos::View<double*, typename Space::memory_space> out("hullpoint::test::out", 4);
  Kokkos::View<int*, typename Space::memory_space> status("hullpoint::test::status", 1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Kokkos::parallel_for(
      "hullpoint::test::spd_solve_nan", Kokkos::RangePolicy<Space>(0, 1), KOKKOS_LAMBDA(int) {
        Mat<3> a = Mat<3>::identity();
        a(1, 1) = nan;
        Vec<3> b{{1.0, 2.0, 3.0}}, x;
        status(0) = static_cast<int>(hullpoint::spd_solve(a, b, x).status);
        for (int r = 0; r < 3; ++r) out(r) = x[r];
      });
  auto s = hullpoint::test::to_host(status);
  auto o = hullpoint::test::to_host(out);
  CHECK(s(0) == static_cast<int>(SolveStatus::not_finite));
  for (int r = 0; r < 3; ++r) CHECK(o(r) == 0.0);
}
