// Rank-deficient and bad neighbourhoods on every backend (METHOD.md 4.7
// T-M7, 2.6, 2.8): collinear and coplanar sets, one neighbour, none,
// coincident neighbours, condition beyond max_condition, NaN input and bad
// indices are flagged, take the pseudo-inverse path (the resolved directions
// stay exact for linear fields, the others are zero) and never yield NaN.
// Also the host argument checks.
#include "mls_test_support.hpp"

#include <catch2/catch.hpp>

#include <limits>

namespace {

using namespace hullpoint::test::mls;
namespace st = hullpoint::neighbor_status;
using hullpoint::Cartesian3D;
using hullpoint::Planar2D;

constexpr double tol = 1e-12;
const double qnan = std::numeric_limits<double>::quiet_NaN();

// u = u0 + G x in 2D and 3D.
const double G2[2][2] = {{0.7, -1.3}, {0.4, 2.1}};
const double G3[3][3] = {{0.7, -1.3, 0.5}, {0.4, 2.1, -0.8}, {-0.6, 0.9, 1.7}};

Rows linear_u2(const Rows& x) {
  Rows u(x.n, 2);
  for (int i = 0; i < x.n; ++i)
    for (int a = 0; a < 2; ++a) u(i, a) = 0.3 * (a + 1) + G2[a][0] * x(i, 0) + G2[a][1] * x(i, 1);
  return u;
}

Rows linear_u3(const Rows& x) {
  Rows u(x.n, 3);
  for (int i = 0; i < x.n; ++i)
    for (int a = 0; a < 3; ++a) u(i, a) = 0.3 * (a + 1) + G3[a][0] * x(i, 0) + G3[a][1] * x(i, 1) + G3[a][2] * x(i, 2);
  return u;
}

Rows points(std::initializer_list<std::vector<double>> p) {
  Rows r;
  for (const auto& q : p) r.push(q);
  return r;
}

std::vector<int> iota_list(int n) {
  std::vector<int> l(n);
  std::iota(l.begin(), l.end(), 0);
  return l;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("Velocity gradient on collinear and coplanar neighbours keeps the spanned part",
                        "[mls][degenerate]", Backends) {
  using Space = TestType;
  // 2D: a line through the stress point along e = (1, 2)/sqrt(5).
  const double c = 1.0 / std::sqrt(5.0);
  const Rows sx = points({{0.1, 0.2}});
  const Rows vx = points({{0.1 - c, 0.2 - 2 * c}, {0.1 + c, 0.2 + 2 * c}, {0.1 + 2.5 * c, 0.2 + 5 * c}});
  for (auto w : all_weights) {
    const auto L = velocity_gradient<Planar2D, Space>(sx, linear_u2(sx), vx, linear_u2(vx), {iota_list(3)},
                                                      with_weight(w));
    CHECK(L.status[0] == st::degenerate);
    REQUIRE(all_finite(L.out));
    const double e[2] = {c, 2 * c};
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b)  // minimum-norm solution: G e e^T
        CHECK(std::abs(L.out(0, a * 2 + b) - (G2[a][0] * e[0] + G2[a][1] * e[1]) * e[b]) <= tol * 3.0);
  }
  // 3D: neighbours in the plane z = 0 through the stress point.
  const Rows sx3 = points({{0.0, 0.0, 0.0}});
  const Rows vx3 = points({{1, 0, 0}, {0, 1, 0}, {-1, -0.5, 0}, {0.3, -1, 0}});
  const auto L3 = velocity_gradient<Cartesian3D, Space>(sx3, linear_u3(sx3), vx3, linear_u3(vx3), {iota_list(4)},
                                                        hullpoint::MlsParams{});
  CHECK(L3.status[0] == st::degenerate);
  REQUIRE(all_finite(L3.out));
  for (int a = 0; a < 3; ++a) {
    CHECK(std::abs(L3.out(0, a * 3 + 0) - G3[a][0]) <= tol * 3.0);
    CHECK(std::abs(L3.out(0, a * 3 + 1) - G3[a][1]) <= tol * 3.0);
    CHECK(std::abs(L3.out(0, a * 3 + 2)) <= tol * 3.0);  // unresolved direction zeroed
  }
  // 3D: one neighbour off the axes. Its moment matrix is rank 1 only up to
  // round-off, and so is its adjugate: a Frobenius condition test alone
  // takes it for full rank.
  const double e3[3] = {0.36, 0.48, 0.8};
  const Rows sxl = points({{0.1, 0.2, 0.3}});
  const Rows vxl = points({{0.1 + 0.7 * e3[0], 0.2 + 0.7 * e3[1], 0.3 + 0.7 * e3[2]}});
  for (auto w : all_weights) {
    const auto Ll = velocity_gradient<Cartesian3D, Space>(sxl, linear_u3(sxl), vxl, linear_u3(vxl), {iota_list(1)},
                                                          with_weight(w));
    CHECK(Ll.status[0] == (st::too_few | st::degenerate));
    REQUIRE(all_finite(Ll.out));
    for (int a = 0; a < 3; ++a) {
      const double Ge = G3[a][0] * e3[0] + G3[a][1] * e3[1] + G3[a][2] * e3[2];
      for (int b = 0; b < 3; ++b)  // minimum-norm solution: G e e^T
        CHECK(std::abs(Ll.out(0, a * 3 + b) - Ge * e3[b]) <= tol * 3.0);
    }
  }
}

TEMPLATE_LIST_TEST_CASE("Velocity gradient with one neighbour none or only coincident ones is flagged and finite",
                        "[mls][degenerate]", Backends) {
  using Space = TestType;
  const hullpoint::MlsParams p;
  const Rows sx = points({{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}, {0.5, 0.5}});
  const Rows vx = points({{1.0, 0.0}, {0.5, 0.5}, {0.5, 0.5}});
  Rows vu = linear_u2(vx);
  vu(2, 0) += 1.0;                          // two coincident values that differ
  const Lists s2v = {{0}, {}, {}, {1, 2}};  // one neighbour; none; none; two coincident ones
  const auto L = velocity_gradient<Planar2D, Space>(sx, linear_u2(sx), vx, vu, s2v, p);
  REQUIRE(all_finite(L.out));
  CHECK(L.status[0] == (st::too_few | st::degenerate));
  for (int a = 0; a < 2; ++a) {  // resolved along x only
    CHECK(std::abs(L.out(0, a * 2) - G2[a][0]) <= tol * 3.0);
    CHECK(L.out(0, a * 2 + 1) == 0.0);
  }
  for (int i : {1, 3}) {
    INFO("stress point " << i);
    CHECK(L.status[i] == (st::too_few | st::degenerate));
    for (int c = 0; c < 4; ++c) CHECK(L.out(i, c) == 0.0);
  }
  // The intercept falls back to the coincident neighbours' mean (METHOD 2.8).
  const auto us = stress_point_velocity<Planar2D, Space>(sx, vx, vu, s2v, p);
  REQUIRE(all_finite(us.out));
  CHECK(us.status[1] == (st::too_few | st::degenerate));
  CHECK(us.out(1, 0) == 0.0);
  CHECK(us.status[3] == (st::too_few | st::degenerate));
  for (int a = 0; a < 2; ++a) CHECK(std::abs(us.out(3, a) - 0.5 * (vu(1, a) + vu(2, a))) <= tol);
  // W2 with a support below 1 zeroes the far neighbours: only the coincident
  // one is left, and the fallback must not average in the zero-weight ones.
  hullpoint::MlsParams narrow;
  narrow.weight = hullpoint::MlsWeight::kernel;
  narrow.kernel_support = 0.5;
  const Rows t = points({{0.0, 0.0}});
  const Rows src = points({{0.0, 0.0}, {1.0, 0.0}, {0.9, 0.3}});
  Rows f(3, 1);
  f(0, 0) = 5.0;
  f(1, 0) = 1.0;
  f(2, 0) = -2.0;
  const auto val = interpolate<Planar2D, Space>(t, src, f, {iota_list(3)}, narrow);
  CHECK(val.status[0] == (st::too_few | st::degenerate));
  CHECK(val.out(0, 0) == 5.0);
}

TEMPLATE_LIST_TEST_CASE("A coincident neighbour is excluded and flagged while the fit stays exact",
                        "[mls][degenerate]", Backends) {
  using Space = TestType;
  const Rows sx = points({{0.2, 0.3}});
  // Four corners and a velocity point 1e-10 away from the stress point.
  Rows vx = points({{-0.3, -0.2}, {0.7, -0.2}, {0.7, 0.8}, {-0.3, 0.8}, {0.2 + 1e-10, 0.3}});
  Rows vu = linear_u2(vx);
  vu(4, 0) = 1e3;  // would spoil the fit if it were used
  for (auto w : all_weights) {
    const auto L = velocity_gradient<Planar2D, Space>(sx, linear_u2(sx), vx, vu, {iota_list(5)}, with_weight(w));
    CHECK(L.status[0] == st::degenerate);
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) CHECK(std::abs(L.out(0, a * 2 + b) - G2[a][b]) <= tol * 3.0);
    // Same for the divergence fit, with the roles of the sets swapped.
    Rows sigma(5, 3);
    for (int i = 0; i < 5; ++i) {
      sigma(i, 0) = 1.0 + 2.0 * vx(i, 0);
      sigma(i, 1) = -0.5 * vx(i, 1);
      sigma(i, 2) = 0.25 * vx(i, 0) + 0.75 * vx(i, 1);
    }
    sigma(4, 0) = 1e3;
    const auto d = stress_divergence<Planar2D, Space>(sx, vx, sigma, {iota_list(5)}, with_weight(w));
    CHECK(d.status[0] == st::degenerate);
    CHECK(std::abs(d.out(0, 0) - (2.0 + 0.75)) <= tol * 3.0);
    CHECK(std::abs(d.out(0, 1) - (0.25 - 0.5)) <= tol * 3.0);
  }
}

TEMPLATE_LIST_TEST_CASE("Divergence on collinear coplanar too few and ill-conditioned stencils", "[mls][degenerate]",
                        Backends) {
  using Space = TestType;
  // Linear planar stress: d/dx and d/dy of (xx, yy, xy).
  const double g[3][2] = {{2.0, -1.0}, {0.5, 1.5}, {-0.7, 0.3}};
  auto sigma2 = [&](const Rows& x) {
    Rows s(x.n, 3);
    for (int i = 0; i < x.n; ++i)
      for (int c = 0; c < 3; ++c) s(i, c) = 0.1 * c + g[c][0] * x(i, 0) + g[c][1] * x(i, 1);
    return s;
  };
  const Rows vx = points({{0.0, 0.0}});
  {  // collinear along x: only d/dx is resolved
    const Rows sx = points({{-1.0, 0.0}, {0.5, 0.0}, {1.0, 0.0}, {2.0, 0.0}});
    const auto d = stress_divergence<Planar2D, Space>(vx, sx, sigma2(sx), {iota_list(4)}, hullpoint::MlsParams{});
    CHECK(d.status[0] == st::degenerate);
    REQUIRE(all_finite(d.out));
    CHECK(std::abs(d.out(0, 0) - g[0][0]) <= tol * 3.0);  // d sxx/dx + 0
    CHECK(std::abs(d.out(0, 1) - g[2][0]) <= tol * 3.0);  // d sxy/dx + 0
  }
  {  // only dim neighbours: too few for the unconstrained fit
    const Rows sx = points({{-1.0, 0.5}, {1.0, 0.2}});
    const auto d = stress_divergence<Planar2D, Space>(vx, sx, sigma2(sx), {iota_list(2)}, hullpoint::MlsParams{});
    CHECK(d.status[0] == (st::too_few | st::degenerate));
    REQUIRE(all_finite(d.out));
    const auto val = interpolate<Planar2D, Space>(vx, sx, sigma2(sx), {{0}}, hullpoint::MlsParams{});
    CHECK(val.status[0] == (st::too_few | st::degenerate));
    for (int c = 0; c < 3; ++c) CHECK(val.out(0, c) == sigma2(sx)(0, c));  // one neighbour: its value
  }
  {  // nearly collinear: condition ~1e10 > max_condition, unless raised
    const Rows sx = points({{-1.0, 0.0}, {0.0, 1e-5}, {1.0, 0.0}, {2.0, 1e-5}});
    hullpoint::MlsParams p;
    p.weight = hullpoint::MlsWeight::uniform;
    const auto d = stress_divergence<Planar2D, Space>(vx, sx, sigma2(sx), {iota_list(4)}, p);
    CHECK(d.status[0] == st::degenerate);
    REQUIRE(all_finite(d.out));
    p.max_condition = 1e14;
    const auto d2 = stress_divergence<Planar2D, Space>(vx, sx, sigma2(sx), {iota_list(4)}, p);
    CHECK(d2.status[0] == st::ok);
    // The fit still reproduces the linear field, at kappa * eps accuracy.
    CHECK(std::abs(d2.out(0, 0) - (g[0][0] + g[2][1])) <= 1e-5);
    CHECK(std::abs(d2.out(0, 1) - (g[2][0] + g[1][1])) <= 1e-5);
  }
  {  // 3D coplanar stress points
    const Rows vx3 = points({{0.0, 0.0, 0.0}});
    const Rows sx3 = points({{1, 0, 0.2}, {0, 1, 0.2}, {-1, -0.5, 0.2}, {0.3, -1, 0.2}, {0.5, 0.5, 0.2}});
    Rows s(5, 6);
    for (int i = 0; i < 5; ++i)
      for (int c = 0; c < 6; ++c) s(i, c) = 0.2 * c + (c + 1) * sx3(i, 0) - c * sx3(i, 1) + 0.5 * c * sx3(i, 2);
    const auto d = stress_divergence<Cartesian3D, Space>(vx3, sx3, s, {iota_list(5)}, hullpoint::MlsParams{});
    CHECK(d.status[0] == st::degenerate);
    REQUIRE(all_finite(d.out));
    // x and y derivatives resolved, z zeroed: div_a = sum_{b < 2} d s_ab / d x_b
    auto dx = [](int c) { return c + 1.0; };
    auto dy = [](int c) { return -1.0 * c; };
    CHECK(std::abs(d.out(0, 0) - (dx(0) + dy(5))) <= tol * 10);
    CHECK(std::abs(d.out(0, 1) - (dx(5) + dy(1))) <= tol * 10);
    CHECK(std::abs(d.out(0, 2) - (dx(4) + dy(3))) <= tol * 10);
  }
}

TEMPLATE_LIST_TEST_CASE("NaN input and out-of-range indices give not_finite and zero outputs", "[mls][degenerate]",
                        Backends) {
  using Space = TestType;
  const hullpoint::MlsParams p;
  const Rows sx = points({{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}, {qnan, 0.0}});
  Rows vx = points({{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}, {qnan, 0.0}});
  Rows vu = linear_u2(vx);
  vu(3, 1) = std::numeric_limits<double>::infinity();
  // 0: a NaN neighbour position; 1: an Inf neighbour velocity; 2: index 7 of 5; 3: NaN own position.
  const Lists s2v = {{0, 1, 2, 4}, {0, 1, 2, 3}, {0, 1, 7}, {0, 1, 2}};
  const Rows su = points({{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}});
  const auto L = velocity_gradient<Planar2D, Space>(sx, su, vx, vu, s2v, p);
  const auto us = stress_point_velocity<Planar2D, Space>(sx, vx, vu, s2v, p);
  REQUIRE(all_finite(L.out));
  REQUIRE(all_finite(us.out));
  for (int i = 0; i < 4; ++i) {
    INFO("stress point " << i);
    CHECK((L.status[i] & st::not_finite) != 0u);
    CHECK((us.status[i] & st::not_finite) != 0u);
    for (int c = 0; c < 4; ++c) CHECK(L.out(i, c) == 0.0);
    for (int a = 0; a < 2; ++a) CHECK(us.out(i, a) == 0.0);
  }
  // Divergence and interpolation of a stress field with a NaN component.
  Rows sigma(5, 3, 1.0);
  sigma(2, 1) = qnan;
  const Rows targets = points({{0.0, 0.0}, {0.1, 0.0}});
  const Lists v2s = {{0, 1, 2, 3}, {0, 1, 3, 9}};
  const auto d = stress_divergence<Planar2D, Space>(targets, vx, sigma, v2s, p);
  const auto val = interpolate<Planar2D, Space>(targets, vx, sigma, v2s, p);
  REQUIRE(all_finite(d.out));
  REQUIRE(all_finite(val.out));
  for (int i = 0; i < 2; ++i) {
    CHECK((d.status[i] & st::not_finite) != 0u);
    CHECK((val.status[i] & st::not_finite) != 0u);
  }
}

TEMPLATE_LIST_TEST_CASE("MLS entry points reject mis-shaped arguments by name", "[mls][arguments]", Backends) {
  using Space = TestType;
  const Rows x = random_cloud(4, 2, 1u);
  auto dx = upload<Space>(x);
  auto list = make_list<Space>(knn(x, x, 3));
  DeviceRows<Space> L3("hullpoint::test::L", 4, 3), L4("hullpoint::test::L", 4, 4), div("hullpoint::test::div", 4, 2);
  DeviceStatus<Space> s4("hullpoint::test::status", 4), s3("hullpoint::test::status", 3);
  const hullpoint::MlsParams p;
  CHECK_THROWS_WITH(hullpoint::mls_velocity_gradient<Planar2D>(Space(), dx, dx, dx, dx, list, p, L3, s4),
                    Catch::Contains("mls_velocity_gradient") && Catch::Contains("L is 4 x 3"));
  CHECK_THROWS_WITH(hullpoint::mls_velocity_gradient<Planar2D>(Space(), dx, dx, dx, dx, list, p, L4, s3),
                    Catch::Contains("status is 3"));
  CHECK_THROWS_WITH(hullpoint::mls_velocity_gradient<hullpoint::Axisymmetric2D>(Space(), dx, dx, dx, dx, list, p, L4, s4),
                    Catch::Contains("expected 4 x 5"));
  CHECK_THROWS_WITH(hullpoint::mls_stress_divergence<Planar2D>(Space(), dx, dx, L4, list, p, div, s4),
                    Catch::Contains("stress is 4 x 4"));
  auto short_list = make_list<Space>(Lists(3));
  CHECK_THROWS_WITH(hullpoint::mls_interpolate<Planar2D>(Space(), dx, dx, L4, short_list, p, L4, s4),
                    Catch::Contains("vel_to_stress has 3"));
  CHECK_NOTHROW(hullpoint::mls_velocity_gradient<Planar2D>(Space(), dx, dx, dx, dx, list, p, L4, s4));
}
