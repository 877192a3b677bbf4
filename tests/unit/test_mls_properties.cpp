// MLS properties on every backend (METHOD.md 4.7): shape-function identities
// (T-M2), covariance under rotation, translation, scaling, weight scaling and
// neighbour order (T-M3), the centred kernels against the augmented normal
// equations solved by Eigen (T-M4), first-order convergence
// on irregular sets and exactness on point-symmetric ones (T-M5).
#include "mls_test_support.hpp"

#include <catch2/catch.hpp>

namespace {

using namespace hullpoint::test::mls;
using hullpoint::MlsWeight;

constexpr double tol = 1e-12;  // round-off, relative to the quantity's scale

double max_abs(const Rows& r) {
  double m = 0.0;
  for (double v : r.v) m = std::max(m, std::abs(v));
  return m;
}

// A smooth nonlinear field with k components, so the invariance and oracle
// checks are not satisfied trivially by linear exactness.
Rows smooth_field(const Rows& x, int k, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> kv(static_cast<std::size_t>(k) * x.k), mv(kv.size()), ph(k);
  for (auto& v : kv) v = 2.0 * u(rng);
  for (auto& v : mv) v = u(rng);
  for (auto& v : ph) v = 3.0 * u(rng);
  Rows f(x.n, k);
  for (int i = 0; i < x.n; ++i)
    for (int c = 0; c < k; ++c) {
      double a = ph[c], b = 0.0;
      for (int e = 0; e < x.k; ++e) {
        a += kv[static_cast<std::size_t>(c) * x.k + e] * x(i, e);
        b += mv[static_cast<std::size_t>(c) * x.k + e] * x(i, e);
      }
      f(i, c) = std::sin(a) + 0.5 * b * b;
    }
  return f;
}

// ---- T-M2 -------------------------------------------------------------------

// Shape functions read off the kernels with indicator fields: the
// divergence of sigma_xy = delta_jk gives (Phi_jy, Phi_jx) (3D: sigma_xz gives
// Phi_jz), the intercept of delta_jk gives N_j, and the gradient of
// u_x = delta_jk (own u = 0) gives Psi_j.
template <class G, class Space>
void shape_functions(MlsWeight w) {
  constexpr int D = G::dim;
  constexpr int NC = G::stress_components;
  const auto p = with_weight(w);
  INFO(G::name << " " << weight_name(w));
  const int n_src = D == 2 ? 40 : 60, n_t = 12, k = D == 2 ? 6 : 10;
  const Rows src = random_cloud(n_src, D, 61u), tgt = random_cloud(n_t, D, 62u, 0.3, 0.7);
  const Lists nb = knn(tgt, src, k);
  std::vector<double> phi(static_cast<std::size_t>(n_t) * n_src * D, 0.0), psi(phi.size(), 0.0);
  auto at = [&](std::vector<double>& v, int t, int j, int e) -> double& {
    return v[(static_cast<std::size_t>(t) * n_src + j) * D + e];
  };
  const int xy = hullpoint::sym_index<D>(0, 1), xz = D == 3 ? hullpoint::sym_index<D>(0, 2) : -1;
  for (int j = 0; j < n_src; ++j) {
    Rows sigma(n_src, NC);
    sigma(j, xy) = 1.0;
    const auto d = stress_divergence<G, Space>(tgt, src, sigma, nb, p);
    for (int t = 0; t < n_t; ++t) {
      REQUIRE(d.status[t] == 0u);
      at(phi, t, j, 1) = d.out(t, 0);
      at(phi, t, j, 0) = d.out(t, 1);
    }
    if (D == 3) {
      Rows s2(n_src, NC);
      s2(j, xz) = 1.0;
      const auto d2 = stress_divergence<G, Space>(tgt, src, s2, nb, p);
      for (int t = 0; t < n_t; ++t) at(phi, t, j, D - 1) = d2.out(t, 0);
    }
    Rows uj(n_src, D);
    uj(j, 0) = 1.0;
    const auto L = velocity_gradient<G, Space>(tgt, Rows(n_t, D), src, uj, nb, p);
    for (int t = 0; t < n_t; ++t)
      for (int b = 0; b < D; ++b) at(psi, t, j, b) = L.out(t, b);
  }
  Rows identity(n_src, n_src);
  for (int j = 0; j < n_src; ++j) identity(j, j) = 1.0;
  const auto N = interpolate<G, Space>(tgt, src, identity, nb, p);

  for (int t = 0; t < n_t; ++t) {
    INFO("target " << t);
    std::vector<bool> in(n_src, false);
    for (int j : nb[t]) in[j] = true;
    double sum_n = 0.0, abs_n = 0.0;
    for (int j = 0; j < n_src; ++j) {
      if (!in[j]) {  // no support outside the stencil
        CHECK(N.out(t, j) == 0.0);
        for (int e = 0; e < D; ++e) {
          CHECK(at(phi, t, j, e) == 0.0);
          CHECK(at(psi, t, j, e) == 0.0);
        }
      }
      sum_n += N.out(t, j);
      abs_n += std::abs(N.out(t, j));
    }
    CHECK(std::abs(sum_n - 1.0) <= tol * abs_n);  // sum_j N_j = 1
    for (int e = 0; e < D; ++e) {
      double sum_phi = 0.0, abs_phi = 0.0, nx = 0.0, abs_nx = 0.0;
      for (int j = 0; j < n_src; ++j) {
        sum_phi += at(phi, t, j, e);
        abs_phi += std::abs(at(phi, t, j, e));
        const double xe = src(j, e) - tgt(t, e);
        nx += N.out(t, j) * xe;
        abs_nx += std::abs(N.out(t, j) * xe);
      }
      CHECK(std::abs(sum_phi) <= tol * abs_phi);  // sum_j Phi_j = 0
      CHECK(std::abs(nx) <= tol * abs_nx);        // sum_j N_j x_ij = 0
      for (int c = 0; c < D; ++c) {
        double s_phi = 0.0, a_phi = 0.0, s_psi = 0.0, a_psi = 0.0;
        for (int j = 0; j < n_src; ++j) {
          const double xc = src(j, c) - tgt(t, c);
          s_phi += at(phi, t, j, e) * xc;
          a_phi += std::abs(at(phi, t, j, e) * xc);
          s_psi += at(psi, t, j, e) * xc;
          a_psi += std::abs(at(psi, t, j, e) * xc);
        }
        const double delta = e == c ? 1.0 : 0.0;
        CHECK(std::abs(s_phi - delta) <= tol * a_phi);  // sum_j Phi_je x_cij = delta_ec
        CHECK(std::abs(s_psi - delta) <= tol * a_psi);  // sum_j Psi_je x_cij = delta_ec
      }
    }
  }
}

// ---- T-M3 -------------------------------------------------------------------

template <int D>
std::array<std::array<double, D>, D> random_rotation(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix<double, D, D> g;
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) g(r, c) = u(rng);
  Eigen::HouseholderQR<Eigen::Matrix<double, D, D>> qr(g);
  Eigen::Matrix<double, D, D> q = qr.householderQ();
  if (q.determinant() < 0) q.col(0) *= -1.0;
  std::array<std::array<double, D>, D> out;
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) out[r][c] = q(r, c);
  return out;
}

// Packed symmetric tensor rows -> Q sigma Q^T.
template <int D>
Rows rotate_tensors(const Rows& s, const std::array<std::array<double, D>, D>& Q) {
  Rows out(s.n, s.k);
  for (int i = 0; i < s.n; ++i)
    for (int a = 0; a < D; ++a)
      for (int b = a; b < D; ++b) {
        double v = 0.0;
        for (int c = 0; c < D; ++c)
          for (int e = 0; e < D; ++e) v += Q[a][c] * s(i, hullpoint::sym_index<D>(c, e)) * Q[b][e];
        out(i, hullpoint::sym_index<D>(a, b)) = v;
      }
  return out;
}

template <int D>
Rows rotate_vectors(const Rows& v, const std::array<std::array<double, D>, D>& Q, double scale = 1.0,
                    const std::vector<double>& shift = {}) {
  Rows out(v.n, D);
  for (int i = 0; i < v.n; ++i)
    for (int a = 0; a < D; ++a) {
      double s = 0.0;
      for (int c = 0; c < D; ++c) s += Q[a][c] * v(i, c);
      out(i, a) = scale * s + (shift.empty() ? 0.0 : shift[a]);
    }
  return out;
}

// Rotation with translation and scaling together: x' = lam Q x + t with
// u' = Q u, sigma' = Q sigma Q^T gives L' = Q L Q^T / lam, div' = Q div / lam,
// and rotated intercepts. Planar and 3D.
template <class G, class Space>
void covariance(MlsWeight w, unsigned seed) {
  constexpr int D = G::dim;
  constexpr int NC = G::stress_components;
  const auto p = with_weight(w);
  INFO(G::name << " " << weight_name(w));
  const int n = D == 2 ? 150 : 200, k = D == 2 ? 6 : 10;
  const Rows vx = random_cloud(n, D, seed), sx = random_cloud(n, D, seed + 1);
  const Lists s2v = knn(sx, vx, k), v2s = knn(vx, sx, k);
  const Rows vu = smooth_field(vx, D, seed + 2), su = smooth_field(sx, D, seed + 3);
  const Rows sigma = smooth_field(sx, NC, seed + 4);
  const auto Q = random_rotation<D>(seed + 5);
  const double lam = 3.7;
  const std::vector<double> t = {0.3, -1.1, 2.0};
  const Rows vx2 = rotate_vectors<D>(vx, Q, lam, t), sx2 = rotate_vectors<D>(sx, Q, lam, t);

  const auto L = velocity_gradient<G, Space>(sx, su, vx, vu, s2v, p);
  const auto L2 = velocity_gradient<G, Space>(sx2, rotate_vectors<D>(su, Q), vx2, rotate_vectors<D>(vu, Q), s2v, p);
  const double lscale = max_abs(L.out);
  for (int i = 0; i < sx.n; ++i)
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) {
        double e = 0.0;  // (Q L Q^T)_ab / lam
        for (int c = 0; c < D; ++c)
          for (int f = 0; f < D; ++f) e += Q[a][c] * L.out(i, c * D + f) * Q[b][f];
        CHECK(std::abs(L2.out(i, a * D + b) - e / lam) <= tol * lscale / lam);
      }

  const auto us = stress_point_velocity<G, Space>(sx, vx, vu, s2v, p);
  const auto us2 = stress_point_velocity<G, Space>(sx2, vx2, rotate_vectors<D>(vu, Q), s2v, p);
  const Rows us_rot = rotate_vectors<D>(us.out, Q);
  for (std::size_t q = 0; q < us_rot.v.size(); ++q) CHECK(std::abs(us2.out.v[q] - us_rot.v[q]) <= tol * max_abs(vu));

  const auto div = stress_divergence<G, Space>(vx, sx, sigma, v2s, p);
  const auto div2 = stress_divergence<G, Space>(vx2, sx2, rotate_tensors<D>(sigma, Q), v2s, p);
  const Rows div_rot = rotate_vectors<D>(div.out, Q, 1.0 / lam);
  const double dscale = max_abs(div.out) / lam;
  for (std::size_t q = 0; q < div_rot.v.size(); ++q) CHECK(std::abs(div2.out.v[q] - div_rot.v[q]) <= tol * dscale);

  const auto val = interpolate<G, Space>(vx, sx, sigma, v2s, p);
  const auto val2 = interpolate<G, Space>(vx2, sx2, rotate_tensors<D>(sigma, Q), v2s, p);
  const Rows val_rot = rotate_tensors<D>(val.out, Q);
  for (std::size_t q = 0; q < val_rot.v.size(); ++q)
    CHECK(std::abs(val2.out.v[q] - val_rot.v[q]) <= tol * max_abs(sigma));
}

// rz admits no rotation: axial translation and scaling, hoop terms included.
template <class Space>
void covariance_rz(MlsWeight w, unsigned seed) {
  using G = hullpoint::Axisymmetric2D;
  const auto p = with_weight(w);
  INFO("rz " << weight_name(w));
  Rows vx = random_cloud(150, 2, seed, 0.05, 1.0), sx = random_cloud(150, 2, seed + 1);
  const Lists s2v = knn(sx, vx, 6), v2s = knn(vx, sx, 6);
  const Rows vu = smooth_field(vx, 2, seed + 2), su = smooth_field(sx, 2, seed + 3);
  const Rows sigma = smooth_field(sx, 4, seed + 4);
  const double lam = 0.37, tz = 5.0;
  auto move = [&](const Rows& x) {
    Rows y = x;
    for (int i = 0; i < x.n; ++i) {
      y(i, 0) *= lam;
      y(i, 1) = lam * y(i, 1) + tz;
    }
    return y;
  };
  const auto L = velocity_gradient<G, Space>(sx, su, vx, vu, s2v, p);
  const auto L2 = velocity_gradient<G, Space>(move(sx), su, move(vx), vu, s2v, p);
  for (std::size_t q = 0; q < L.out.v.size(); ++q)
    CHECK(std::abs(L2.out.v[q] - L.out.v[q] / lam) <= tol * max_abs(L.out) / lam);
  const auto d = stress_divergence<G, Space>(vx, sx, sigma, v2s, p);
  const auto d2 = stress_divergence<G, Space>(move(vx), move(sx), sigma, v2s, p);
  for (std::size_t q = 0; q < d.out.v.size(); ++q)
    CHECK(std::abs(d2.out.v[q] - d.out.v[q] / lam) <= tol * max_abs(d.out) / lam);
}

// The order of a particle's neighbours does not matter (to round-off).
template <class G, class Space>
void order_independence(unsigned seed) {
  constexpr int D = G::dim;
  const Rows vx = random_cloud(100, D, seed, 0.05, 1.0), sx = random_cloud(100, D, seed + 1);
  Lists s2v = knn(sx, vx, 2 * D + 2), v2s = knn(vx, sx, 2 * D + 2);
  Lists s2v_r = s2v, v2s_r = v2s;
  for (auto& l : s2v_r) std::reverse(l.begin(), l.end());
  for (auto& l : v2s_r) std::reverse(l.begin(), l.end());
  const Rows vu = smooth_field(vx, D, seed + 2), su = smooth_field(sx, D, seed + 3);
  const Rows sigma = smooth_field(sx, G::stress_components, seed + 4);
  const hullpoint::MlsParams p;
  const auto a = velocity_gradient<G, Space>(sx, su, vx, vu, s2v, p);
  const auto b = velocity_gradient<G, Space>(sx, su, vx, vu, s2v_r, p);
  for (std::size_t q = 0; q < a.out.v.size(); ++q) CHECK(std::abs(a.out.v[q] - b.out.v[q]) <= tol * max_abs(a.out));
  const auto c = stress_divergence<G, Space>(vx, sx, sigma, v2s, p);
  const auto d = stress_divergence<G, Space>(vx, sx, sigma, v2s_r, p);
  for (std::size_t q = 0; q < c.out.v.size(); ++q) CHECK(std::abs(c.out.v[q] - d.out.v[q]) <= tol * max_abs(c.out));
}

// Multiplying every weight by alpha changes nothing: the fits run through a
// stencil whose weights are scaled (the kernels never see a bare weight).
template <class Stencil>
struct ScaledWeightStencil : Stencil {
  double alpha = 1.0;

  template <class F>
  KOKKOS_INLINE_FUNCTION int visit(F&& f) const {
    const double a = alpha;
    return Stencil::visit([&](int j, const hullpoint::Vec<Stencil::dim>& y, double w) { f(j, y, a * w); });
  }
};

template <class G, class Space>
void weight_scaling(MlsWeight w, unsigned seed) {
  constexpr int D = G::dim;
  using Mem = typename Space::memory_space;
  const Rows vx = random_cloud(100, D, seed), sx = random_cloud(100, D, seed + 1);
  const auto list = make_list<Space>(knn(sx, vx, 2 * D + 2));
  auto d_vx = upload<Space>(vx), d_sx = upload<Space>(sx), d_vu = upload<Space>(smooth_field(vx, D, seed + 2));
  const auto p = with_weight(w);
  Kokkos::View<double**, Mem> out("hullpoint::test::scaled", sx.n, 4 * D * D + 2 * D);
  auto offsets = list.offsets;
  auto indices = list.indices;
  Kokkos::parallel_for(
      "hullpoint::test::weight_scaling", Kokkos::RangePolicy<Space>(0, sx.n), KOKKOS_LAMBDA(int i) {
        const auto base = hullpoint::detail::make_stencil<D>(i, d_sx, d_vx, offsets, indices, -1, p);
        int col = 0;
        for (int q = 0; q < 2; ++q) {
          using Base = std::decay_t<decltype(base)>;
          const ScaledWeightStencil<Base> s{base, q == 0 ? 1.0 : 1e-7};
          double g[D][D], c[D], own[D];
          for (int a = 0; a < D; ++a) own[a] = 0.1 * a;
          hullpoint::detail::centred_fit<D, D>(s, d_vu, 0, D, p.max_condition, g, c);
          for (int a = 0; a < D; ++a) {
            out(i, col++) = c[a];
            for (int b = 0; b < D; ++b) out(i, col++) = g[a][b];
          }
          hullpoint::detail::constrained_gradient<D, D>(s, d_vu, own, p.max_condition, g);
          for (int a = 0; a < D; ++a)
            for (int b = 0; b < D; ++b) out(i, col++) = g[a][b];
        }
      });
  const Rows r = download(out);
  const int half = r.k / 2;
  for (int i = 0; i < r.n; ++i)
    for (int c = 0; c < half; ++c) CHECK(std::abs(r(i, c) - r(i, half + c)) <= tol * (1.0 + std::abs(r(i, c))));
}

// ---- T-M4 -------------------------------------------------------------------

// Oracle divergence (M5, M13) from oracle gradients and intercepts.
template <class G>
std::vector<double> oracle_divergence(const OracleFit& f, double r) {
  constexpr int D = G::dim;
  std::vector<double> d(D, 0.0);
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) d[a] += f.g[hullpoint::sym_index<D>(a, b)][b];
  if (G::axisymmetric) {
    d[0] += (f.c[0] - f.c[3]) / r;
    d[1] += f.c[2] / r;
  }
  return d;
}

template <class G, class Space>
void against_augmented(MlsWeight w, unsigned seed) {
  constexpr int D = G::dim;
  constexpr int NC = G::stress_components;
  const auto p = with_weight(w);
  INFO(G::name << " " << weight_name(w));
  const int n = D == 2 ? 200 : 250, k = D == 2 ? 7 : 12;
  const Rows vx = random_cloud(n, D, seed, 0.05, 1.0), sx = random_cloud(n, D, seed + 1, 0.05, 1.0);
  const Lists s2v = knn(sx, vx, k), v2s = knn(vx, sx, k);
  const Rows vu = smooth_field(vx, D, seed + 2), su = smooth_field(sx, D, seed + 3);
  const Rows sigma = smooth_field(sx, NC, seed + 4);

  const auto L = velocity_gradient<G, Space>(sx, su, vx, vu, s2v, p);
  const auto us = stress_point_velocity<G, Space>(sx, vx, vu, s2v, p);
  for (int i = 0; i < sx.n; ++i) {
    INFO("stress point " << i);
    const std::vector<double> own(su.v.begin() + static_cast<long>(i) * D, su.v.begin() + static_cast<long>(i + 1) * D);
    const auto con = oracle_fit(sx, i, vx, s2v[i], vu, w, p.kernel_support, &own);
    const auto unc = oracle_fit(sx, i, vx, s2v[i], vu, w, p.kernel_support);
    double gscale = 0.0;
    for (const auto& row : con.g)
      for (double v : row) gscale = std::max(gscale, std::abs(v));
    for (int a = 0; a < D; ++a) {
      for (int b = 0; b < D; ++b) CHECK(std::abs(L.out(i, a * D + b) - con.g[a][b]) <= tol * gscale);
      CHECK(std::abs(us.out(i, a) - unc.c[a]) <= tol * max_abs(vu));
    }
  }

  const auto div = stress_divergence<G, Space>(vx, sx, sigma, v2s, p);
  const auto val = interpolate<G, Space>(vx, sx, sigma, v2s, p);
  for (int i = 0; i < vx.n; ++i) {
    INFO("velocity point " << i);
    const auto aug = oracle_fit(vx, i, sx, v2s[i], sigma, w, p.kernel_support);
    const auto d = oracle_divergence<G>(aug, vx(i, 0));
    double gscale = 0.0;
    for (const auto& row : aug.g)
      for (double v : row) gscale = std::max(gscale, std::abs(v));
    if (G::axisymmetric) gscale += max_abs(sigma) / vx(i, 0);
    for (int a = 0; a < D; ++a) CHECK(std::abs(div.out(i, a) - d[a]) <= tol * gscale);
    for (int c = 0; c < NC; ++c) CHECK(std::abs(val.out(i, c) - aug.c[c]) <= tol * max_abs(sigma));
  }
}

// ---- T-M5 -------------------------------------------------------------------

// Quadratic velocity u_a = x^T H_a x / 2 + linear, stress sigma_c likewise;
// exact gradients at every point.
struct Quadratic {
  int dim, k;
  std::vector<double> H, g;  // H(c, a, b), g(c, a)
  Quadratic(int dim_, int k_, unsigned seed) : dim(dim_), k(k_), H(k_ * dim_ * dim_), g(k_ * dim_) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int c = 0; c < k; ++c)
      for (int a = 0; a < dim; ++a) {
        g[c * dim + a] = u(rng);
        for (int b = 0; b <= a; ++b) H[(c * dim + a) * dim + b] = H[(c * dim + b) * dim + a] = u(rng);
      }
  }
  Rows eval(const Rows& x) const {
    Rows f(x.n, k);
    for (int i = 0; i < x.n; ++i)
      for (int c = 0; c < k; ++c) {
        double v = 0.0;
        for (int a = 0; a < dim; ++a) {
          v += g[c * dim + a] * x(i, a);
          for (int b = 0; b < dim; ++b) v += 0.5 * H[(c * dim + a) * dim + b] * x(i, a) * x(i, b);
        }
        f(i, c) = v;
      }
    return f;
  }
  double grad(const Rows& x, int i, int c, int b) const {
    double v = g[c * dim + b];
    for (int a = 0; a < dim; ++a) v += H[(c * dim + b) * dim + a] * x(i, a);
    return v;
  }
};

struct Errors {
  double gradient, divergence;
};

// RMS errors of the velocity gradient over all stress points and of the
// divergence over the interior velocity points of one lattice.
template <class G, class Space>
Errors lattice_errors(const Staggered& s, MlsWeight w) {
  constexpr int D = G::dim;
  constexpr int NC = G::stress_components;
  const auto p = with_weight(w);
  const Quadratic uq(D, D, 71u), sq(D, NC, 72u);
  const auto L = velocity_gradient<G, Space>(s.stress, uq.eval(s.stress), s.vel, uq.eval(s.vel), s.stress_to_vel, p);
  for (auto st : L.status) REQUIRE(st == 0u);
  double eg = 0.0;
  for (int i = 0; i < s.stress.n; ++i)
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) eg += std::pow(L.out(i, a * D + b) - uq.grad(s.stress, i, a, b), 2);
  eg = std::sqrt(eg / s.stress.n);
  Rows vx(static_cast<int>(s.interior_vel.size()), D);
  Lists v2s;
  for (std::size_t q = 0; q < s.interior_vel.size(); ++q) {
    for (int a = 0; a < D; ++a) vx(static_cast<int>(q), a) = s.vel(s.interior_vel[q], a);
    v2s.push_back(s.vel_to_stress[s.interior_vel[q]]);
  }
  const auto div = stress_divergence<G, Space>(vx, s.stress, sq.eval(s.stress), v2s, p);
  for (auto st : div.status) REQUIRE(st == 0u);
  double ed = 0.0;
  for (int i = 0; i < vx.n; ++i)
    for (int a = 0; a < D; ++a) {
      double e = 0.0;
      for (int b = 0; b < D; ++b) e += sq.grad(vx, i, hullpoint::sym_index<D>(a, b), b);
      ed += std::pow(div.out(i, a) - e, 2);
    }
  ed = std::sqrt(ed / vx.n);
  return {eg, ed};
}

template <class G, class Space>
void convergence(MlsWeight w) {
  constexpr int D = G::dim;
  INFO(G::name << " " << weight_name(w));
  // From 16 cells in 2D: at 8 the distortion (0.05) is 0.4 cells and the
  // first step is still pre-asymptotic.
  const std::vector<int> levels = D == 2 ? std::vector<int>{16, 32, 64, 128} : std::vector<int>{4, 8, 16};
  std::vector<Errors> e;
  for (int N : levels) e.push_back(lattice_errors<G, Space>(staggered(D, N, 0.25, 0.05, 81u + N), w));
  for (std::size_t l = 1; l < levels.size(); ++l) {
    const double og = std::log2(e[l - 1].gradient / e[l].gradient);
    const double od = std::log2(e[l - 1].divergence / e[l].divergence);
    INFO("N = " << levels[l] << ": gradient error " << e[l].gradient << " order " << og << ", divergence error "
                << e[l].divergence << " order " << od);
    CHECK(og >= 0.9);
    CHECK(od >= 0.9);
  }
  // Point-symmetric stencils (an affine image of the regular lattice): the
  // quadratic part cancels, so the gradients are exact.
  auto lattice = staggered(D, 8, 0.0, 0.0, 1u);
  for (Rows* x : {&lattice.vel, &lattice.stress})
    for (int i = 0; i < x->n; ++i) {
      (*x)(i, 0) += 0.4 * (*x)(i, 1) + 0.2;  // shear and shift
      (*x)(i, 1) *= 0.7;
    }
  const auto sym = lattice_errors<G, Space>(lattice, w);
  CHECK(sym.gradient <= tol * 10.0);
  CHECK(sym.divergence <= tol * 10.0);
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("MLS shape functions satisfy the partition and linear identities", "[mls][shape]", Backends) {
  for (MlsWeight w : all_weights) {
    shape_functions<hullpoint::Planar2D, TestType>(w);
    shape_functions<hullpoint::Cartesian3D, TestType>(w);
  }
}

TEMPLATE_LIST_TEST_CASE("MLS derivatives are covariant under rotation translation and scaling", "[mls][covariance]",
                        Backends) {
  for (MlsWeight w : all_weights) {
    covariance<hullpoint::Planar2D, TestType>(w, 91u);
    covariance<hullpoint::Cartesian3D, TestType>(w, 92u);
    covariance_rz<TestType>(w, 93u);
  }
}

TEMPLATE_LIST_TEST_CASE("MLS fits are invariant under weight scaling and neighbour order", "[mls][covariance]",
                        Backends) {
  for (MlsWeight w : all_weights) {
    weight_scaling<hullpoint::Planar2D, TestType>(w, 94u);
    weight_scaling<hullpoint::Cartesian3D, TestType>(w, 95u);
  }
  order_independence<hullpoint::Planar2D, TestType>(96u);
  order_independence<hullpoint::Axisymmetric2D, TestType>(97u);
  order_independence<hullpoint::Cartesian3D, TestType>(98u);
}

TEMPLATE_LIST_TEST_CASE("Centred MLS kernels agree with the augmented normal equations", "[mls][oracle]", Backends) {
  for (MlsWeight w : all_weights) {
    against_augmented<hullpoint::Planar2D, TestType>(w, 101u);
    against_augmented<hullpoint::Axisymmetric2D, TestType>(w, 102u);
    against_augmented<hullpoint::Cartesian3D, TestType>(w, 103u);
  }
}

TEMPLATE_LIST_TEST_CASE("MLS gradients converge at first order on irregular lattices", "[mls][convergence]",
                        Backends) {
  for (MlsWeight w : all_weights) {
    convergence<hullpoint::Planar2D, TestType>(w);
    convergence<hullpoint::Cartesian3D, TestType>(w);
  }
}
