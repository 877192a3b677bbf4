// MLS exactness on every backend (METHOD.md 4.7 T-M1, T-M6): linear vector,
// tensor and scalar fields are reproduced to 1e-12 relative by the velocity
// gradient (M8), the stress-point velocity (M10), the divergence (M5, M13)
// and the interpolation (M6), for every weight and geometry, on random
// clouds with k-nearest neighbours and on distorted jittered staggered
// lattices; the axisymmetric hoop terms are exact, on the axis included.
#include "mls_test_support.hpp"

#include <catch2/catch.hpp>

namespace {

using namespace hullpoint::test::mls;
using hullpoint::MlsWeight;

// Round-off bound for linear reproduction, relative to the field's scale.
constexpr double tol = 1e-12;

Rows subset(const Rows& r, const std::vector<int>& ids) {
  Rows s(static_cast<int>(ids.size()), r.k);
  for (std::size_t q = 0; q < ids.size(); ++q)
    for (int c = 0; c < r.k; ++c) s(static_cast<int>(q), c) = r(ids[q], c);
  return s;
}

double max_abs(const Rows& r) {
  double m = 0.0;
  for (double v : r.v) m = std::max(m, std::abs(v));
  return m;
}

// Velocity gradient (M8) and stress-point velocity (M10) at stress points sx
// from velocity points vx.
template <class G, class Space>
void check_gradient(const Rows& sx, const Rows& vx, const Lists& s2v, MlsWeight w) {
  constexpr int D = G::dim;
  const auto p = with_weight(w);
  INFO(G::name << " " << weight_name(w) << ", " << sx.n << " stress points from " << vx.n << " velocity points");
  const LinearField uf(D, D, 11);
  const Rows vu = uf.eval(vx), su = uf.eval(sx);
  const auto L = velocity_gradient<G, Space>(sx, su, vx, vu, s2v, p);
  for (int i = 0; i < sx.n; ++i) {
    INFO("stress point " << i);
    REQUIRE(L.status[i] == hullpoint::neighbor_status::ok);
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) CHECK(std::abs(L.out(i, a * D + b) - uf.grad(a, b)) <= tol * uf.max_grad());
    if (G::axisymmetric) {
      const double r = sx(i, 0);
      const double hoop = r == 0.0 ? uf.grad(0, 0) : su(i, 0) / r;  // (M11), on the axis (M12)
      CHECK(std::abs(L.out(i, D * D) - hoop) <= tol * (std::abs(hoop) + uf.max_grad()));
    }
  }
  const auto us = stress_point_velocity<G, Space>(sx, vx, vu, s2v, p);
  const double uscale = max_abs(su);
  for (int i = 0; i < sx.n; ++i) {
    INFO("stress point " << i);
    REQUIRE(us.status[i] == hullpoint::neighbor_status::ok);
    for (int a = 0; a < D; ++a) CHECK(std::abs(us.out(i, a) - su(i, a)) <= tol * uscale);
  }
}

// Divergence (M5, M13) and interpolation (M6) at velocity points vx from
// stress points sx.
template <class G, class Space>
void check_divergence(const Rows& vx, const Rows& sx, const Lists& v2s, MlsWeight w) {
  constexpr int D = G::dim;
  constexpr int NC = G::stress_components;
  const auto p = with_weight(w);
  INFO(G::name << " " << weight_name(w) << ", " << vx.n << " velocity points from " << sx.n << " stress points");
  const LinearField sf(D, NC, 12);
  const auto div = stress_divergence<G, Space>(vx, sx, sf.eval(sx), v2s, p);
  const double sscale = max_abs(sf.eval(vx));
  for (int i = 0; i < vx.n; ++i) {
    INFO("velocity point " << i);
    REQUIRE(div.status[i] == hullpoint::neighbor_status::ok);
    double expected[D];
    for (int a = 0; a < D; ++a) {
      expected[a] = 0.0;
      for (int b = 0; b < D; ++b) expected[a] += sf.grad(hullpoint::sym_index<D>(a, b), b);
    }
    double scale = sf.max_grad();
    if (G::axisymmetric) {
      const double r = vx(i, 0);
      REQUIRE(r > 0.0);
      expected[0] += (sf.value(vx, i, 0) - sf.value(vx, i, 3)) / r;  // rr, zz, rz, tt
      expected[1] += sf.value(vx, i, 2) / r;
      scale += sscale / r;
    }
    for (int a = 0; a < D; ++a) CHECK(std::abs(div.out(i, a) - expected[a]) <= tol * scale);
  }
  // 1 + NC fields: more than one register chunk in 3D and rz.
  const LinearField ff(D, 1 + NC, 13);
  const auto val = interpolate<G, Space>(vx, sx, ff.eval(sx), v2s, p);
  const Rows exact = ff.eval(vx);
  const double fscale = max_abs(exact);
  for (int i = 0; i < vx.n; ++i) {
    INFO("velocity point " << i);
    REQUIRE(val.status[i] == hullpoint::neighbor_status::ok);
    for (int c = 0; c < ff.k; ++c) CHECK(std::abs(val.out(i, c) - exact(i, c)) <= tol * fscale);
  }
}

template <class G, class Space>
void random_clouds(unsigned seed) {
  constexpr int D = G::dim;
  const int n = D == 2 ? 300 : 400, k = D == 2 ? 6 : 10;
  Rows vx = random_cloud(n, D, seed), sx = random_cloud(n, D, seed + 1);
  if (G::axisymmetric) {
    for (int i = 0; i < vx.n; ++i) vx(i, 0) = 0.05 + 0.95 * vx(i, 0);  // velocity points off the axis
    for (int i = 0; i < sx.n; i += 10) sx(i, 0) = 0.0;               // some stress points on it
  }
  const Lists s2v = knn(sx, vx, k), v2s = knn(vx, sx, k);
  for (MlsWeight w : all_weights) {
    check_gradient<G, Space>(sx, vx, s2v, w);
    check_divergence<G, Space>(vx, sx, v2s, w);
  }
}

// The natural staggered stencils: 2^dim corner nodes of each cell, 2^dim
// cells around each interior node.
template <class G, class Space>
void distorted_lattice(unsigned seed) {
  constexpr int D = G::dim;
  // rz: shifted off the axis, where the nodes' hoop terms would be singular.
  const auto s = staggered(D, D == 2 ? 8 : 4, 0.2, 0.05, seed, {G::axisymmetric ? 0.05 : 0.0});
  Lists v2s;
  for (int id : s.interior_vel) v2s.push_back(s.vel_to_stress[id]);
  for (MlsWeight w : all_weights) {
    check_gradient<G, Space>(s.stress, s.vel, s.stress_to_vel, w);
    check_divergence<G, Space>(subset(s.vel, s.interior_vel), s.stress, v2s, w);
  }
}

// Collocation: one set, lists that contain the particle itself (skipped).
template <class G, class Space>
void collocated(unsigned seed) {
  constexpr int D = G::dim;
  const int n = 200, k = D == 2 ? 7 : 11;
  Rows x = random_cloud(n, D, seed);
  if (G::axisymmetric)  // a few on the axis, sparse enough to keep off-axis neighbours
    for (int i = 0; i < n; i += 40) x(i, 0) = 0.0;
  const Lists nb = knn(x, x, k);  // self first, at distance 0
  const LinearField uf(D, D, 14);
  const Rows u = uf.eval(x);
  for (MlsWeight w : all_weights) {
    for (auto fit : {hullpoint::MlsCollocatedFit::constrained, hullpoint::MlsCollocatedFit::centred}) {
      INFO(G::name << " " << weight_name(w) << (fit == hullpoint::MlsCollocatedFit::centred ? " centred" : " constrained"));
      const auto L = gradient_collocated<G, Space>(x, u, nb, with_weight(w), fit);
      for (int i = 0; i < n; ++i) {
        INFO("particle " << i);
        REQUIRE(L.status[i] == hullpoint::neighbor_status::ok);
        for (int a = 0; a < D; ++a)
          for (int b = 0; b < D; ++b) CHECK(std::abs(L.out(i, a * D + b) - uf.grad(a, b)) <= tol * uf.max_grad());
        if (G::axisymmetric) {
          const double hoop = x(i, 0) == 0.0 ? uf.grad(0, 0) : u(i, 0) / x(i, 0);
          CHECK(std::abs(L.out(i, D * D) - hoop) <= tol * (std::abs(hoop) + uf.max_grad()));
        }
      }
    }
  }
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("MLS reproduces linear fields on random clouds", "[mls][exact]", Backends) {
  random_clouds<hullpoint::Planar2D, TestType>(21u);
  random_clouds<hullpoint::Axisymmetric2D, TestType>(22u);
  random_clouds<hullpoint::Cartesian3D, TestType>(23u);
}

TEMPLATE_LIST_TEST_CASE("MLS reproduces linear fields on distorted staggered lattices", "[mls][exact]", Backends) {
  distorted_lattice<hullpoint::Planar2D, TestType>(31u);
  distorted_lattice<hullpoint::Axisymmetric2D, TestType>(32u);
  distorted_lattice<hullpoint::Cartesian3D, TestType>(33u);
}

TEMPLATE_LIST_TEST_CASE("Collocated MLS gradient reproduces linear fields in both fits", "[mls][exact]", Backends) {
  collocated<hullpoint::Planar2D, TestType>(41u);
  collocated<hullpoint::Axisymmetric2D, TestType>(42u);
  collocated<hullpoint::Cartesian3D, TestType>(43u);
}

namespace {

// (r, z) lattice with stress points on the axis: velocity points at
// r = (i + 1/2) h, stress points at r = i h (exactly 0 for i = 0), both
// jittered by up to 0.2 h except in r on the axis. Optionally velocity points
// on the axis too, where the hoop terms of (M13) need their limits.
struct AxisLattice {
  Rows vel, stress;
};

AxisLattice axis_lattice(int N, unsigned seed, bool vel_on_axis) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  const double h = 1.0 / N;
  AxisLattice a;
  for (int i = 0; i < N; ++i)
    for (int k = 0; k <= N; ++k) a.vel.push({(i + 0.5 + u(rng)) * h, (k + u(rng)) * h});
  if (vel_on_axis)
    for (int k = 1; k < N; ++k) a.vel.push({0.0, (k + u(rng)) * h});
  for (int i = 0; i <= N; ++i)
    for (int k = 0; k < N; ++k) a.stress.push({i == 0 ? 0.0 : (i + u(rng)) * h, (k + 0.5 + u(rng)) * h});
  return a;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("Axisymmetric velocity gradient of u = eps (r z) has div u = 3 eps on and off the axis",
                        "[mls][axisymmetric]", Backends) {
  using Space = TestType;
  using G = hullpoint::Axisymmetric2D;
  const auto lat = axis_lattice(8, 51u, false);
  const double eps = 0.3, uz0 = -0.7;  // plus a rigid axial translation
  auto field = [&](const Rows& x) {
    Rows u(x.n, 2);
    for (int i = 0; i < x.n; ++i) {
      u(i, 0) = eps * x(i, 0);
      u(i, 1) = eps * x(i, 1) + uz0;
    }
    return u;
  };
  const Lists s2v = knn(lat.stress, lat.vel, 4);
  for (MlsWeight w : all_weights) {
    INFO(weight_name(w));
    const auto L = velocity_gradient<G, Space>(lat.stress, field(lat.stress), lat.vel, field(lat.vel), s2v,
                                               with_weight(w));
    int on_axis = 0;
    for (int i = 0; i < lat.stress.n; ++i) {
      INFO("stress point " << i << " at r = " << lat.stress(i, 0));
      REQUIRE(L.status[i] == hullpoint::neighbor_status::ok);
      on_axis += lat.stress(i, 0) == 0.0;
      // L = eps I in plane, hoop rate eps (u_r / r off the axis, L_rr on it).
      CHECK(std::abs(L.out(i, 0) - eps) <= tol * eps);
      CHECK(std::abs(L.out(i, 1)) <= tol * eps);
      CHECK(std::abs(L.out(i, 2)) <= tol * eps);
      CHECK(std::abs(L.out(i, 3) - eps) <= tol * eps);
      CHECK(std::abs(L.out(i, 4) - eps) <= tol * eps);
      CHECK(std::abs(L.out(i, 0) + L.out(i, 3) + L.out(i, 4) - 3.0 * eps) <= 3.0 * tol * eps);
    }
    CHECK(on_axis == 8);
  }
}

TEMPLATE_LIST_TEST_CASE("Axisymmetric divergence of a linear stress is exact with hoop terms and on-axis limits",
                        "[mls][axisymmetric]", Backends) {
  using Space = TestType;
  using G = hullpoint::Axisymmetric2D;
  const auto lat = axis_lattice(8, 52u, true);
  // Regular on the axis (sigma_rr = sigma_tt, sigma_rz = 0 at r = 0), so the
  // hoop terms are bounded: (s_rr - s_tt)/r = al - ga and s_rz/r = de.
  const double p0 = 0.4, al = 1.3, be = -0.6, ga = 0.2, de = 0.9, q0 = -0.3, mu = 0.5, nu = 0.8;
  Rows sigma(lat.stress.n, 4);
  for (int i = 0; i < lat.stress.n; ++i) {
    const double r = lat.stress(i, 0), z = lat.stress(i, 1);
    sigma(i, 0) = p0 + al * r + be * z;  // rr
    sigma(i, 1) = q0 + mu * r + nu * z;  // zz
    sigma(i, 2) = de * r;                // rz
    sigma(i, 3) = p0 + ga * r + be * z;  // tt
  }
  // (M13): d_r s_rr + d_z s_rz + (s_rr - s_tt)/r, d_r s_rz + d_z s_zz + s_rz/r
  const double div_r = al + 0.0 + (al - ga), div_z = de + nu + de;
  const double scale = std::abs(al) + std::abs(ga) + std::abs(de) + std::abs(nu) + std::abs(be) + std::abs(mu);
  const Lists v2s = knn(lat.vel, lat.stress, 6);
  for (MlsWeight w : all_weights) {
    INFO(weight_name(w));
    const auto div = stress_divergence<G, Space>(lat.vel, lat.stress, sigma, v2s, with_weight(w));
    int on_axis = 0;
    for (int i = 0; i < lat.vel.n; ++i) {
      INFO("velocity point " << i << " at r = " << lat.vel(i, 0));
      REQUIRE(div.status[i] == hullpoint::neighbor_status::ok);
      on_axis += lat.vel(i, 0) == 0.0;
      // 1/r amplifies the intercepts' round-off near the axis.
      const double t = tol * scale * (1.0 + 1.0 / std::max(lat.vel(i, 0), 1.0 / 8));
      CHECK(std::abs(div.out(i, 0) - div_r) <= t);
      CHECK(std::abs(div.out(i, 1) - div_z) <= t);
    }
    CHECK(on_axis == 7);
  }
}

// Stencils whose centroid lies far off compared with their spread: all
// neighbours within 2^-10 of a point at distance ~1 (centring about x_i would
// amplify round-off by ~2^20), and, listed first, a far neighbour followed by
// a tight cluster near x_i (with W1 the centroid is far from that first
// neighbour; W0 and W2 weigh the far one so much more that C has condition
// ~1e6 there, so those stencils are checked with W1 only). Positions and fields are dyadic (exact in double), so the data
// carry no rounding of their own and the 1e-12 bound tests the fit alone.
TEMPLATE_LIST_TEST_CASE("MLS fits stay exact on far one-sided stencils", "[mls][exact]", Backends) {
  using Space = TestType;
  using G = hullpoint::Planar2D;
  const int nt = 20, k = 6;
  Rows targets(nt, 2), src(nt * k, 2), sigma(nt * k, 3);
  Lists nb(nt);
  std::mt19937_64 rng(112u);
  std::uniform_int_distribution<int> m(-4, 4);
  const double step = std::ldexp(1.0, -12);
  // sigma_c = s0[c] + sx[c] x + sy[c] y, dyadic coefficients
  const double s0[3] = {0.5, -1.25, 0.75}, sx[3] = {1.5, -0.25, 0.5}, sy[3] = {-0.75, 1.0, 0.125};
  for (int t = 0; t < nt; ++t) {
    targets(t, 0) = 0.0625 * (t % 5);
    targets(t, 1) = 0.0625 * (t / 5);
    const bool far_first = t % 2 == 1;
    for (int q = 0; q < k; ++q) {
      const int j = t * k + q;
      const double cx = far_first ? (q == 0 ? 1.0 : 8 * step) : 0.75, cy = far_first ? (q == 0 ? 0.5 : 0.0) : -0.5;
      src(j, 0) = targets(t, 0) + cx + step * m(rng);
      src(j, 1) = targets(t, 1) + cy + step * m(rng);
      for (int c = 0; c < 3; ++c) sigma(j, c) = s0[c] + sx[c] * src(j, 0) + sy[c] * src(j, 1);
      nb[t].push_back(j);
    }
  }
  for (MlsWeight w : all_weights) {
    INFO(weight_name(w));
    const auto val = interpolate<G, Space>(targets, src, sigma, nb, with_weight(w));
    const auto div = stress_divergence<G, Space>(targets, src, sigma, nb, with_weight(w));
    for (int t = 0; t < nt; ++t) {
      INFO("target " << t);
      REQUIRE(val.status[t] == hullpoint::neighbor_status::ok);
      if (t % 2 == 1 && w != MlsWeight::inverse_square) continue;
      for (int c = 0; c < 3; ++c)
        CHECK(std::abs(val.out(t, c) - (s0[c] + sx[c] * targets(t, 0) + sy[c] * targets(t, 1))) <= tol * 2.0);
      CHECK(std::abs(div.out(t, 0) - (sx[0] + sy[2])) <= tol * 1.5);
      CHECK(std::abs(div.out(t, 1) - (sx[2] + sy[1])) <= tol * 1.5);
    }
  }
}
