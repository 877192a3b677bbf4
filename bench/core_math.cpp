// Batched small dense algebra: hullpoint's register kernels on the default
// execution space vs the same operations with Eigen fixed-size types in a
// plain host loop.
#include "common.hpp"

#include <hullpoint/core/spd_solve.hpp>
#include <hullpoint/core/sym_eigen.hpp>

#include <Eigen/Dense>

#include <random>

namespace {

using Space = Kokkos::DefaultExecutionSpace;
using Mem = Space::memory_space;

template <int D>
std::vector<hullpoint::Mat<D>> random_spd(long n) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<hullpoint::Mat<D>> out(n);
  for (auto& m : out) {
    double g[D][D];
    for (auto& row : g)
      for (auto& v : row) v = u(rng);
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) {
        m(r, c) = (r == c) ? 0.1 : 0.0;
        for (int k = 0; k < D; ++k) m(r, c) += g[r][k] * g[c][k];
      }
  }
  return out;
}

template <int D>
Kokkos::View<hullpoint::Mat<D>*, Mem> upload(const std::vector<hullpoint::Mat<D>>& h) {
  Kokkos::View<hullpoint::Mat<D>*, Mem> d("hullpoint::bench::matrices", h.size());
  auto m = Kokkos::create_mirror_view(d);
  for (std::size_t k = 0; k < h.size(); ++k) m(k) = h[k];
  Kokkos::deep_copy(d, m);
  return d;
}

template <int D>
void sym_eigen(benchmark::State& state) {
  const long n = hullpoint::bench::problem_size(1L << 20);
  auto a = upload<D>(random_spd<D>(n));
  Kokkos::View<double*, Mem> out("hullpoint::bench::lambda", n);
  for (auto _ : state) {
    hullpoint::bench::time_iteration(state, [&] {
      Kokkos::parallel_for(
          "hullpoint::bench::sym_eigen", Kokkos::RangePolicy<Space>(0, n),
          KOKKOS_LAMBDA(long k) { out(k) = hullpoint::sym_eigen(a(k)).lambda[D - 1]; });
    });
  }
  hullpoint::bench::set_rates(state, static_cast<double>(n), (D * D + 1.0) * sizeof(double) * n);
}

template <int D>
void eigen_sym_eigen(benchmark::State& state) {
  const long n = hullpoint::bench::problem_size(1L << 20);
  const auto h = random_spd<D>(n);
  std::vector<Eigen::Matrix<double, D, D>> a(n);
  for (long k = 0; k < n; ++k)
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) a[k](r, c) = h[k](r, c);
  std::vector<double> out(n);
  for (auto _ : state) {
    hullpoint::bench::time_iteration(state, [&] {
      for (long k = 0; k < n; ++k)
        out[k] = Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>>(a[k]).eigenvalues()(0);
      benchmark::DoNotOptimize(out.data());
    });
  }
  hullpoint::bench::set_rates(state, static_cast<double>(n), (D * D + 1.0) * sizeof(double) * n);
}

template <int D>
void spd_solve(benchmark::State& state) {
  const long n = hullpoint::bench::problem_size(1L << 20);
  auto a = upload<D>(random_spd<D>(n));
  Kokkos::View<double*, Mem> out("hullpoint::bench::x0", n);
  for (auto _ : state) {
    hullpoint::bench::time_iteration(state, [&] {
      Kokkos::parallel_for(
          "hullpoint::bench::spd_solve", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(long k) {
            hullpoint::Vec<D> b, x;
            for (int r = 0; r < D; ++r) b[r] = 1.0;
            hullpoint::spd_solve(a(k), b, x);
            out(k) = x[0];
          });
    });
  }
  hullpoint::bench::set_rates(state, static_cast<double>(n), (D * D + 1.0) * sizeof(double) * n);
}

template <int D>
void eigen_spd_solve(benchmark::State& state) {
  const long n = hullpoint::bench::problem_size(1L << 20);
  const auto h = random_spd<D>(n);
  std::vector<Eigen::Matrix<double, D, D>> a(n);
  for (long k = 0; k < n; ++k)
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) a[k](r, c) = h[k](r, c);
  std::vector<double> out(n);
  const Eigen::Matrix<double, D, 1> b = Eigen::Matrix<double, D, 1>::Ones();
  for (auto _ : state) {
    hullpoint::bench::time_iteration(state, [&] {
      for (long k = 0; k < n; ++k) out[k] = a[k].ldlt().solve(b)(0);
      benchmark::DoNotOptimize(out.data());
    });
  }
  hullpoint::bench::set_rates(state, static_cast<double>(n), (D * D + 1.0) * sizeof(double) * n);
}

}  // namespace

BENCHMARK(sym_eigen<2>)->Name("sym_eigen/2d")->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(sym_eigen<3>)->Name("sym_eigen/3d")->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(eigen_sym_eigen<2>)->Name("eigen_sym_eigen/2d")->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(eigen_sym_eigen<3>)->Name("eigen_sym_eigen/3d")->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(spd_solve<3>)->Name("spd_solve/3d")->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(spd_solve<4>)->Name("spd_solve/4d")->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(eigen_spd_solve<3>)->Name("eigen_spd_solve/3d")->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(eigen_spd_solve<4>)->Name("eigen_spd_solve/4d")->UseManualTime()->Unit(benchmark::kMillisecond);
