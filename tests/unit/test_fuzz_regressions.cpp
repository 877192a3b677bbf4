// Inputs the fuzz targets (tests/fuzz) found mishandled, pinned down on
// every backend: the symmetric eigen-decomposition of matrices with entries
// near 1e+-160 (its determinant and sum of squares used to overflow or
// underflow), a candidate at the target with coincident_tolerance = 0 (it
// was inverted to Inf and broke the hull), the affine rank check on a
// stencil clustered far from the target, and the status of an overflowing
// target whatever its candidate order.
#include "interior_hull_test_support.hpp"

#include <hullpoint/core/sym_eigen.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

namespace {

using namespace hullpoint::test::hull;
namespace status = hullpoint::neighbor_status;

// sym_eigen of s * A for several s, on the device; lambda / s and R back.
template <class Space, int D>
std::vector<double> eigen_scaled(const hullpoint::Mat<D>& A, const std::vector<double>& scales) {
  using Mem = typename Space::memory_space;
  const int n = static_cast<int>(scales.size());
  Kokkos::View<double**, Mem> out("hullpoint::test::eigen", n, D + D * D);
  auto s = hullpoint::test::to_device<Space>(scales, "hullpoint::test::scales");
  Kokkos::parallel_for(
      "hullpoint::test::eigen_scaled", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int i) {
        hullpoint::Mat<D> M = A;
        M *= s(i);
        const auto e = hullpoint::sym_eigen(M);
        for (int k = 0; k < D; ++k) out(i, k) = e.lambda[k] / s(i);
        for (int r = 0; r < D; ++r)
          for (int c = 0; c < D; ++c) out(i, D + r * D + c) = e.R(r, c);
      });
  auto h = hullpoint::test::to_host(out);
  std::vector<double> v;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < D + D * D; ++k) v.push_back(h(i, k));
  return v;
}

template <class Space, int D>
void check_eigen_scaling(const hullpoint::Mat<D>& A) {
  // Powers of two: exactly the unscaled decomposition; powers of ten: to round-off.
  const std::vector<double> scales = {1.0, 0x1p+540, 0x1p-540, 1e160, 1e-160, 1e300, 1e-300};
  const auto v = eigen_scaled<Space, D>(A, scales);
  const int w = D + D * D;
  for (std::size_t i = 1; i < scales.size(); ++i) {
    INFO("scale " << scales[i]);
    const bool exact = i <= 2;
    for (int k = 0; k < D; ++k) {
      const double ref = v[static_cast<std::size_t>(k)], got = v[i * w + static_cast<std::size_t>(k)];
      REQUIRE(std::isfinite(got));
      if (exact) CHECK(got == ref);
      else CHECK(std::abs(got - ref) <= 1e-12 * std::abs(v[0]));
    }
    for (int k = D; k < w; ++k) {
      const double ref = v[static_cast<std::size_t>(k)], got = v[i * w + static_cast<std::size_t>(k)];
      if (exact) CHECK(got == ref);
      else CHECK(std::abs(std::abs(got) - std::abs(ref)) <= 1e-10);  // eigenvectors up to sign
    }
  }
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("sym_eigen is exact under power-of-two scaling and finite at 1e+-300", "[fuzz][core]",
                        Backends) {
  hullpoint::Mat<2> A2;
  A2(0, 0) = 2.0;
  A2(1, 1) = 1.0;
  A2(0, 1) = A2(1, 0) = 0.5;
  check_eigen_scaling<TestType, 2>(A2);
  hullpoint::Mat<3> A3 = hullpoint::Mat<3>::zero();
  A3(0, 0) = 2.0;
  A3(1, 1) = 1.0;
  A3(2, 2) = 3.0;
  A3(0, 1) = A3(1, 0) = 0.5;
  A3(1, 2) = A3(2, 1) = 0.25;
  check_eigen_scaling<TestType, 3>(A3);
}

TEMPLATE_LIST_TEST_CASE("A candidate at the target is never selected even with coincident_tolerance 0",
                        "[fuzz][interior_hull]", Backends) {
  using Space = TestType;
  for (int dim : {2, 3}) {
    Cloud t, s;
    t.dim = s.dim = dim;
    if (dim == 2) {
      t.add({0.3, -0.2});
      for (auto p : {std::vector<double>{0.3, -0.2}, {1.3, -0.2}, {0.3, 0.8}, {-0.7, -1.2}, {-0.5, 0.4}}) s.add(p.data());
    } else {
      t.add({0.3, -0.2, 0.1});
      for (auto p : {std::vector<double>{0.3, -0.2, 0.1}, {1.3, -0.2, 0.1}, {0.3, 0.8, 0.1}, {0.3, -0.2, 1.1},
                     {-0.7, -1.2, -0.9}, {-0.5, 0.4, -0.6}})
        s.add(p.data());
    }
    Lists cand(1);
    for (int j = 0; j < s.size(); ++j) cand[0].push_back(j);
    hullpoint::InteriorHullParams p;
    const Result ref = run_hull<Space>(t, &s, cand, p);
    p.coincident_tolerance = 0.0;
    const Result r = run_hull<Space>(t, &s, cand, p);
    INFO("dim " << dim << ", status " << status::describe(r.status[0]));
    CHECK(std::find(r.neighbors[0].begin(), r.neighbors[0].end(), 0) == r.neighbors[0].end());
    CHECK((r.status[0] & status::degenerate) != 0u);
    CHECK(r.neighbors[0] == ref.neighbors[0]);
    CHECK(r.status[0] == ref.status[0]);
  }
}

TEMPLATE_LIST_TEST_CASE("The affine rank check sees a collinear cluster far from the target in any order",
                        "[fuzz][interior_hull]", Backends) {
  using Space = TestType;
  // Five points on a ray from the target, 3e-7 long, 0.37 away: one-pass
  // centring (B - W xbar xbar^T) kept only the round-off of C, which passed
  // as well conditioned (kappa ~ 1e3); the set cannot carry an affine fit.
  Cloud t, s;
  t.dim = s.dim = 2;
  t.add({0.0, 0.0});
  for (int k = 0; k < 5; ++k) {
    const double d = 0.37 + 7.5e-8 * k;
    s.add({0.6 * d, 0.8 * d});
  }
  hullpoint::InteriorHullParams p;
  p.rank = hullpoint::RankRequirement::affine;
  p.shield_boundary = false;
  std::vector<int> order(5);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 24; ++trial) {
    const Result r = run_hull<Space>(t, &s, {order}, p);
    INFO("trial " << trial << ", status " << status::describe(r.status[0]));
    CHECK((r.status[0] & status::too_few) != 0u);
    CHECK(r.neighbors[0] == std::vector<int>({0, 4}));  // on a ray from the target: the 1-D hull, its two ends
    std::shuffle(order.begin(), order.end(), rng);
  }
}

TEMPLATE_LIST_TEST_CASE("An overflowing target reports a non-finite candidate wherever the list holds it",
                        "[fuzz][interior_hull]", Backends) {
  using Space = TestType;
  Cloud t, s;
  t.dim = s.dim = 2;
  t.add({0.0, 0.0});
  for (int k = 0; k < 10; ++k) s.add({std::cos(0.6 * k), std::sin(0.6 * k)});
  s.add({std::numeric_limits<double>::quiet_NaN(), 0.0});
  Lists front(1), back(1);
  front[0].push_back(10);
  for (int k = 0; k < 10; ++k) {
    front[0].push_back(k);
    back[0].push_back(k);
  }
  back[0].push_back(10);
  const hullpoint::InteriorHullParams p;
  const Result a = run_hull<Space, 8>(t, &s, front, p);
  const Result b = run_hull<Space, 8>(t, &s, back, p);
  CHECK(a.status[0] == (status::overflow | status::not_finite));
  CHECK(b.status[0] == a.status[0]);
  CHECK(a.neighbors[0].empty());
  CHECK(b.neighbors[0].empty());
}
