// The Jaumann deviatoric stress rate (METHOD.md 6.2, G6) at one point, run
// inside kernels on every backend: T-C4 objectivity (planar and 3D), the rz
// expansion and its hoop component, and the agreement of rz and planar 2D
// with 3D on inputs they both represent.
#include <hullpoint/kernels/materials/copper.hpp>
#include <hullpoint/kernels/materials/hypoelastic.hpp>
#include <hullpoint/kernels/materials/radial_return.hpp>

#include <backends.hpp>
#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace {

using hullpoint::Axisymmetric2D;
using hullpoint::Cartesian3D;
using hullpoint::Planar2D;
using hullpoint::VelocityGradient;
using HostMatrix = Kokkos::View<double**, Kokkos::LayoutLeft, Kokkos::HostSpace>;

constexpr double pi = 3.14159265358979323846;

// Full 3x3 deviator of a packed one (planar: implied S_zz = -(S_xx + S_yy)).
template <class Geometry>
Eigen::Matrix3d full_deviator(const double* c) {
  Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
  if constexpr (Geometry::dim == 2) {
    s << c[0], c[2], 0.0, c[2], c[1], 0.0, 0.0, 0.0, -(c[0] + c[1]);
  } else {
    s << c[0], c[5], c[4], c[5], c[1], c[3], c[4], c[3], c[2];
  }
  return s;
}

// T-C4: a pre-stressed point in rigid rotation L = omega [k]x (D = 0),
// integrated with Heun's method for one revolution in n_steps[k] steps.
// Returns (case, component) at a quarter and at a full revolution.
template <class Space, class Geometry>
void heun_rotation(const std::vector<double>& L_host, const std::vector<double>& S0, const std::vector<int>& n_steps,
                   double period, HostMatrix& quarter, HostMatrix& full) {
  constexpr int nc = Geometry::stress_components;
  const int ncase = static_cast<int>(n_steps.size());
  auto steps = hullpoint::test::to_device<Space>(n_steps, "hullpoint::test::steps");
  auto L_dev = hullpoint::test::to_device<Space>(L_host, "hullpoint::test::L");
  auto S_dev = hullpoint::test::to_device<Space>(S0, "hullpoint::test::S0");
  Kokkos::View<double**, Kokkos::LayoutLeft, typename Space::memory_space> q("hullpoint::test::quarter", ncase, nc),
      f("hullpoint::test::full", ncase, nc);
  Kokkos::parallel_for(
      "hullpoint::test::heun_rotation", Kokkos::RangePolicy<Space>(0, ncase), KOKKOS_LAMBDA(int k) {
        VelocityGradient<Geometry> L;
        for (int a = 0; a < Geometry::gradient_components; ++a) L.c[a] = L_dev(a);
        typename Geometry::Stress S;
        for (int a = 0; a < nc; ++a) S.c[a] = S_dev(a);
        const int n = steps(k);
        const double dt = period / n;
        for (int step = 0; step < n; ++step) {
          const auto k1 = hullpoint::deviatoric_rate<Geometry>(L, S, 0.477);
          auto Sp = S;
          for (int a = 0; a < nc; ++a) Sp.c[a] += dt * k1.c[a];
          const auto k2 = hullpoint::deviatoric_rate<Geometry>(L, Sp, 0.477);
          for (int a = 0; a < nc; ++a) S.c[a] += 0.5 * dt * (k1.c[a] + k2.c[a]);
          if (step + 1 == n / 4)
            for (int a = 0; a < nc; ++a) q(k, a) = S.c[a];
        }
        for (int a = 0; a < nc; ++a) f(k, a) = S.c[a];
      });
  quarter = hullpoint::test::to_host(q);
  full = hullpoint::test::to_host(f);
}

// Checks T-C4 for one geometry: error against R S0 R^T falls 4x per halving
// of dt, stays under the Heun phase-error bound, and sigma_eq stays constant.
template <class Space, class Geometry>
void check_objectivity(const Eigen::Vector3d& axis, const std::vector<double>& S0) {
  const double omega = 1.0;  // rad/us
  const double period = 2.0 * pi / omega;
  const Eigen::Vector3d k = axis.normalized();
  Eigen::Matrix3d K;
  K << 0.0, -k(2), k(1), k(2), 0.0, -k(0), -k(1), k(0), 0.0;  // K x = k cross x
  std::vector<double> L(Geometry::gradient_components, 0.0);
  for (int a = 0; a < Geometry::dim; ++a)
    for (int b = 0; b < Geometry::dim; ++b) L[a * Geometry::dim + b] = omega * K(a, b);  // u = omega k x x
  const std::vector<int> n_steps{100, 200, 400, 800};
  HostMatrix quarter, full;
  heun_rotation<Space, Geometry>(L, S0, n_steps, period, quarter, full);

  const Eigen::Matrix3d s0 = full_deviator<Geometry>(S0.data());
  const double norm0 = s0.norm();
  const double sigma0 = std::sqrt(1.5) * norm0;
  std::vector<double> err_quarter, err_full;
  for (std::size_t c = 0; c < n_steps.size(); ++c) {
    const int n = n_steps[c];
    for (int which = 0; which < 2; ++which) {
      const double t = which == 0 ? period * (n / 4) / n : period;
      const double th = omega * t;
      const Eigen::Matrix3d R = Eigen::Matrix3d::Identity() + std::sin(th) * K + (1.0 - std::cos(th)) * K * K;
      const Eigen::Matrix3d exact = R * s0 * R.transpose();
      double comp[6];
      for (int a = 0; a < Geometry::stress_components; ++a) comp[a] = which == 0 ? quarter(c, a) : full(c, a);
      const Eigen::Matrix3d got = full_deviator<Geometry>(comp);
      (which == 0 ? err_quarter : err_full).push_back((got - exact).norm() / norm0);
      if (which == 1) {
        // Heun on a rotation of angular rate <= 2 omega (the deviator's
        // components turn at 0, omega or 2 omega) grows amplitudes by
        // (2 omega dt)^4 / 8 per step to leading order.
        const double w_dt = 2.0 * omega * period / n;
        const double drift = std::abs(std::sqrt(1.5) * got.norm() / sigma0 - 1.0);
        INFO(n << " steps per revolution: sigma_eq drift " << drift);
        CHECK(drift <= 1.5 * n * std::pow(w_dt, 4) / 8.0);
        CHECK(std::abs(got.trace()) <= 1e-13 * norm0);
      }
    }
  }
  for (std::size_t c = 0; c < n_steps.size(); ++c) {
    // Phase error of Heun: (2 omega dt)^3 / 6 per step, n steps per revolution.
    const double bound = n_steps[c] * std::pow(4.0 * pi / n_steps[c], 3) / 6.0;
    INFO(n_steps[c] << " steps per revolution: error " << err_full[c] << " (quarter " << err_quarter[c]
                    << "), bound " << bound);
    CHECK(err_full[c] <= 1.1 * bound);
    CHECK(err_quarter[c] <= 1.1 * bound / 4.0);
    if (c > 0) {
      const double ratio = err_full[c - 1] / err_full[c], ratio_q = err_quarter[c - 1] / err_quarter[c];
      INFO("error ratio on halving dt: " << ratio << " (quarter " << ratio_q << ")");
      CHECK(ratio >= 3.8);
      CHECK(ratio <= 4.2);
      CHECK(ratio_q >= 3.8);
      CHECK(ratio_q <= 4.2);
    }
  }
}

std::vector<double> random_rows(int n, int ncol, unsigned seed, double lo, double hi) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<double> out(static_cast<std::size_t>(n) * ncol);
  for (auto& v : out) v = u(rng);
  return out;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("T-C4 Jaumann rate is objective in planar 2D", "[materials][jaumann]", Backends) {
  // S0 = (xx, yy, xy) with the implied S_zz = -2e-4, rotation about z.
  check_objectivity<TestType, Planar2D>(Eigen::Vector3d(0.0, 0.0, 1.0), {3e-4, -1e-4, 2e-4});
}

TEMPLATE_LIST_TEST_CASE("T-C4 Jaumann rate is objective in 3D", "[materials][jaumann]", Backends) {
  // A traceless S0 with every component set, rotation about (1, 2, 2) / 3.
  check_objectivity<TestType, Cartesian3D>(Eigen::Vector3d(1.0, 2.0, 2.0), {3e-4, -1e-4, -2e-4, 1.5e-4, -0.5e-4, 2e-4});
}

TEMPLATE_LIST_TEST_CASE("Jaumann rate in rz follows the expansion and keeps the hoop deviator", "[materials][jaumann]",
                        Backends) {
  using Space = TestType;
  constexpr int n = 1000;
  const double G = 0.477;
  // Random L (5 entries) and S (rr, zz, rz, tt with tt = -(rr + zz)).
  const auto L_rows = random_rows(n, 5, 21u, -1.0, 1.0);
  auto S_rows = random_rows(n, 4, 22u, -1e-3, 1e-3);
  for (int i = 0; i < n; ++i) S_rows[4 * i + 3] = -(S_rows[4 * i] + S_rows[4 * i + 1]);
  auto L = hullpoint::test::to_device_2d<Space>(L_rows, n, 5, "hullpoint::test::L");
  auto S = hullpoint::test::to_device_2d<Space>(S_rows, n, 4, "hullpoint::test::S");
  Kokkos::View<double**, Kokkos::LayoutLeft, typename Space::memory_space> rate("hullpoint::test::rate", n, 4);
  Kokkos::parallel_for(
      "hullpoint::test::rz_rate", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int i) {
        const auto r = hullpoint::deviatoric_rate<Axisymmetric2D>(hullpoint::load_velocity_gradient<Axisymmetric2D>(L, i),
                                                                  hullpoint::load_stress<Axisymmetric2D>(S, i), G);
        hullpoint::store_stress<Axisymmetric2D>(rate, i, r);
      });
  auto r = hullpoint::test::to_host(rate);
  for (int i = 0; i < n; ++i) {
    const double* l = &L_rows[5 * i];
    const double* s = &S_rows[4 * i];
    const double w = 0.5 * (l[1] - l[2]);  // W_rz = (du_r/dz - du_z/dr) / 2
    const double theta = l[0] + l[3] + l[4];
    const double expected[4] = {2 * G * (l[0] - theta / 3) + 2 * w * s[2], 2 * G * (l[3] - theta / 3) - 2 * w * s[2],
                                2 * G * 0.5 * (l[1] + l[2]) + w * (s[1] - s[0]), 2 * G * (l[4] - theta / 3)};
    const double scale = std::max({std::abs(expected[0]), std::abs(expected[1]), std::abs(expected[2]),
                                   std::abs(expected[3])});
    INFO("point " << i);
    for (int a = 0; a < 4; ++a) CHECK(std::abs(r(i, a) - expected[a]) <= 1e-14 * scale);
    CHECK(r(i, 0) + r(i, 1) + r(i, 3) == 0.0);  // the hoop rate is -(rr + zz) exactly
  }
}

TEMPLATE_LIST_TEST_CASE("rz stress update keeps S_tt = -(S_rr + S_zz) to round-off", "[materials][jaumann]",
                        Backends) {
  using Space = TestType;
  constexpr int n = 64, steps = 2000;
  const auto strength = hullpoint::ofhc_copper::strength();
  // Random deformation rates of a few 1e-2 / us, 2000 Heun steps of 1e-3 us
  // with the radial return after each stage, as the integrator (G13) does:
  // the points yield and harden, so the return rescales S every step.
  const auto L_rows = random_rows(n, 5, 23u, -0.05, 0.05);
  auto L = hullpoint::test::to_device_2d<Space>(L_rows, n, 5, "hullpoint::test::L");
  Kokkos::View<double*, typename Space::memory_space> worst("hullpoint::test::worst", n), eps("hullpoint::test::eps", n);
  Kokkos::parallel_for(
      "hullpoint::test::rz_trace", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int i) {
        const auto Li = hullpoint::load_velocity_gradient<Axisymmetric2D>(L, i);
        const double dt = 1e-3, rate = hullpoint::equivalent_strain_rate(Li);
        hullpoint::AxiSymTensor S = hullpoint::AxiSymTensor::zero();
        double eps_p = 0.0, T = 294.0, w = 0.0;
        for (int step = 0; step < steps; ++step) {
          const auto k1 = hullpoint::deviatoric_rate<Axisymmetric2D>(Li, S, strength);
          auto Sp = S;
          for (int a = 0; a < 4; ++a) Sp.c[a] += dt * k1.c[a];
          Sp = hullpoint::radial_return<Axisymmetric2D>(Sp, eps_p, T, 8.93, dt, rate, strength).S;
          const auto k2 = hullpoint::deviatoric_rate<Axisymmetric2D>(Li, Sp, strength);
          for (int a = 0; a < 4; ++a) S.c[a] += 0.5 * dt * (k1.c[a] + k2.c[a]);
          const auto r = hullpoint::radial_return<Axisymmetric2D>(S, eps_p, T, 8.93, dt, rate, strength);
          S = r.S;
          eps_p += r.d_eps_p;
          T += r.dT;
          double big = 0.0;
          for (int a = 0; a < 4; ++a) big = hullpoint::math::max(big, hullpoint::math::abs(S.c[a]));
          if (big > 0.0) w = hullpoint::math::max(w, hullpoint::math::abs(S.c[0] + S.c[1] + S.c[3]) / big);
        }
        worst(i) = w;
        eps(i) = eps_p;
      });
  auto hw = hullpoint::test::to_host(worst);
  auto he = hullpoint::test::to_host(eps);
  int yielded = 0;
  for (int i = 0; i < n; ++i) {
    INFO("point " << i << ": eps_p " << he(i));
    CHECK(hw(i) <= 2e-15);  // ~9 ulps: three rounded products and two sums
    yielded += he(i) > 0.0 ? 1 : 0;
  }
  CHECK(yielded >= n / 2);  // the check covers plastic returns
}

TEMPLATE_LIST_TEST_CASE("rz and planar 2D agree with 3D on the inputs they share", "[materials][jaumann]", Backends) {
  using Space = TestType;
  constexpr int n = 1000;
  const auto strength = hullpoint::ofhc_copper::strength();
  // Columns: 2D gradient (4) + hoop rate, 2D stress (xx, yy, xy) + hoop, eps_p, T, dt.
  auto rows = random_rows(n, 13, 24u, -1.0, 1.0);
  for (int i = 0; i < n; ++i) {
    double* r = &rows[13 * i];
    for (int a = 0; a < 5; ++a) r[a] *= 0.1;      // L, 1/us
    for (int a = 5; a < 9; ++a) r[a] *= 4e-3;     // trial deviators, most beyond yield
    r[8] = -(r[5] + r[6]);                         // rz: S_tt = -(S_rr + S_zz)
    r[9] = 0.5 * (r[9] + 1.0);                     // eps_p in [0, 1]
    r[10] = 294.0 + 400.0 * (r[10] + 1.0);         // T in [294, 1094] K
    r[11] = 1e-3 * (r[11] + 1.1);                  // dt in [1e-4, 2.1e-3] us
  }
  auto in = hullpoint::test::to_device_2d<Space>(rows, n, 13, "hullpoint::test::inputs");
  // Outputs: 0-3 rz rate, 4-7 rz returned S, 8 rz d_eps_p; 9-14 3D(rz) rate,
  // 15-20 3D(rz) S, 21 d_eps_p; 22-24 planar rate, 25-27 planar S, 28 d_eps_p;
  // 29-34 3D(planar) rate, 35-40 S, 41 d_eps_p.
  Kokkos::View<double**, Kokkos::LayoutLeft, typename Space::memory_space> out("hullpoint::test::out", n, 42);
  Kokkos::parallel_for(
      "hullpoint::test::geometry_agreement", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int i) {
        const double eps_p = in(i, 9), T = in(i, 10), dt = in(i, 11), rho = 8.93;
        // rz (r, z, theta) as 3D (x, z, y) at theta = 0: x = r, y = theta, z = z.
        VelocityGradient<Axisymmetric2D> Lrz;
        for (int a = 0; a < 5; ++a) Lrz.c[a] = in(i, a);
        const hullpoint::AxiSymTensor Srz{{in(i, 5), in(i, 6), in(i, 7), in(i, 8)}};
        VelocityGradient<Cartesian3D> L3;
        for (int a = 0; a < 9; ++a) L3.c[a] = 0.0;
        L3(0, 0) = Lrz(0, 0);
        L3(0, 2) = Lrz(0, 1);
        L3(2, 0) = Lrz(1, 0);
        L3(2, 2) = Lrz(1, 1);
        L3(1, 1) = Lrz.hoop();
        hullpoint::SymTensor<3> S3 = hullpoint::SymTensor<3>::zero();
        S3(0, 0) = Srz.c[0];
        S3(2, 2) = Srz.c[1];
        S3(0, 2) = Srz.c[2];
        S3(1, 1) = Srz.c[3];
        const auto rrz = hullpoint::deviatoric_rate<Axisymmetric2D>(Lrz, Srz, strength);
        const auto r3 = hullpoint::deviatoric_rate<Cartesian3D>(L3, S3, strength);
        const auto qrz = hullpoint::radial_return<Axisymmetric2D>(Srz, eps_p, T, rho, dt, 0.0, strength);
        const auto q3 = hullpoint::radial_return<Cartesian3D>(S3, eps_p, T, rho, dt, 0.0, strength);
        for (int a = 0; a < 4; ++a) {
          out(i, a) = rrz.c[a];
          out(i, 4 + a) = qrz.S.c[a];
        }
        out(i, 8) = qrz.d_eps_p;
        for (int a = 0; a < 6; ++a) {
          out(i, 9 + a) = r3.c[a];
          out(i, 15 + a) = q3.S.c[a];
        }
        out(i, 21) = q3.d_eps_p;
        // Planar 2D (plane strain) as 3D with zero out-of-plane rates.
        VelocityGradient<Planar2D> Lp;
        for (int a = 0; a < 4; ++a) Lp.c[a] = in(i, a);
        const hullpoint::SymTensor<2> Sp{{in(i, 5), in(i, 6), in(i, 7)}};
        VelocityGradient<Cartesian3D> Lq;
        for (int a = 0; a < 9; ++a) Lq.c[a] = 0.0;
        for (int a = 0; a < 2; ++a)
          for (int b = 0; b < 2; ++b) Lq(a, b) = Lp(a, b);
        hullpoint::SymTensor<3> Sq = hullpoint::SymTensor<3>::zero();
        Sq(0, 0) = Sp(0, 0);
        Sq(1, 1) = Sp(1, 1);
        Sq(2, 2) = -(Sp(0, 0) + Sp(1, 1));
        Sq(0, 1) = Sp(0, 1);
        const auto rp = hullpoint::deviatoric_rate<Planar2D>(Lp, Sp, strength);
        const auto rq = hullpoint::deviatoric_rate<Cartesian3D>(Lq, Sq, strength);
        const auto qp = hullpoint::radial_return<Planar2D>(Sp, eps_p, T, rho, dt, 0.0, strength);
        const auto qq = hullpoint::radial_return<Cartesian3D>(Sq, eps_p, T, rho, dt, 0.0, strength);
        for (int a = 0; a < 3; ++a) {
          out(i, 22 + a) = rp.c[a];
          out(i, 25 + a) = qp.S.c[a];
        }
        out(i, 28) = qp.d_eps_p;
        for (int a = 0; a < 6; ++a) {
          out(i, 29 + a) = rq.c[a];
          out(i, 35 + a) = qq.S.c[a];
        }
        out(i, 41) = qq.d_eps_p;
      });
  auto o = hullpoint::test::to_host(out);
  // Rates: round-off of the different summation orders, relative to the
  // largest component. Returns: both stop once |f| <= tolerance * sigma_eq*,
  // so they may differ by up to 2 tolerance * sigma_eq* / (3G) in d_eps_p and
  // 2 tolerance relative in S, plus round-off.
  auto close = [](const std::vector<double>& a, const std::vector<double>& b, double tol) {
    double big = 0.0, diff = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      big = std::max(big, std::max(std::abs(a[k]), std::abs(b[k])));
      diff = std::max(diff, std::abs(a[k] - b[k]));
    }
    return diff <= tol * big;
  };
  const double tol_S = 2.0 * strength.tolerance + 1e-13;
  int plastic_rz = 0, plastic_planar = 0;
  for (int i = 0; i < n; ++i) {
    const double* r = &rows[13 * i];
    const double sig_rz = std::sqrt(1.5 * (r[5] * r[5] + r[6] * r[6] + 2 * r[7] * r[7] + r[8] * r[8]));
    const double zz = -(r[5] + r[6]);
    const double sig_planar = std::sqrt(1.5 * (r[5] * r[5] + r[6] * r[6] + zz * zz + 2 * r[7] * r[7]));
    const double three_G = 3.0 * strength.G;
    INFO("point " << i);
    // rz (rr, zz, rz, tt) against 3D (xx, zz, xz, yy).
    CHECK(close({o(i, 0), o(i, 1), o(i, 2), o(i, 3)}, {o(i, 9), o(i, 11), o(i, 13), o(i, 10)}, 1e-14));
    CHECK(close({o(i, 4), o(i, 5), o(i, 6), o(i, 7)}, {o(i, 15), o(i, 17), o(i, 19), o(i, 16)}, tol_S));
    CHECK(o(i, 12) == 0.0);  // 3D yz and xy stay 0
    CHECK(o(i, 14) == 0.0);
    CHECK(o(i, 18) == 0.0);
    CHECK(o(i, 20) == 0.0);
    CHECK(std::abs(o(i, 8) - o(i, 21)) <= 2.0 * strength.tolerance * sig_rz / three_G + 1e-13 * o(i, 8));
    // planar (xx, yy, xy) and its implied zz against 3D.
    CHECK(close({o(i, 22), o(i, 23), o(i, 24), -(o(i, 22) + o(i, 23))}, {o(i, 29), o(i, 30), o(i, 34), o(i, 31)},
                1e-14));
    CHECK(close({o(i, 25), o(i, 26), o(i, 27), -(o(i, 25) + o(i, 26))}, {o(i, 35), o(i, 36), o(i, 40), o(i, 37)},
                tol_S));
    CHECK(std::abs(o(i, 28) - o(i, 41)) <= 2.0 * strength.tolerance * sig_planar / three_G + 1e-13 * o(i, 28));
    plastic_rz += o(i, 8) > 0.0 ? 1 : 0;
    plastic_planar += o(i, 28) > 0.0 ? 1 : 0;
  }
  CHECK(plastic_rz >= n / 2);
  CHECK(plastic_planar >= n / 2);
}

TEMPLATE_LIST_TEST_CASE("longitudinal sound speed is sqrt(c^2 + 4G / (3 rho))", "[materials]", Backends) {
  using Space = TestType;
  Kokkos::View<double*, typename Space::memory_space> out("hullpoint::test::cl", 1);
  Kokkos::parallel_for(
      "hullpoint::test::cl", Kokkos::RangePolicy<Space>(0, 1),
      KOKKOS_LAMBDA(int) { out(0) = hullpoint::longitudinal_sound_speed(0.3, 0.21, 4.0); });
  auto h = hullpoint::test::to_host(out);
  CHECK(std::abs(h(0) - 0.4) <= 1e-15);  // 0.09 + 4 * 0.21 / 12 = 0.16
}
