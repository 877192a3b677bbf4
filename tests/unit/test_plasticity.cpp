// J2 plasticity with Johnson-Cook flow stress (METHOD.md 6.3), inside kernels
// on every backend: the Johnson-Cook clamps and slopes, T-C2 pure shear,
// T-C3 uniaxial strain (through the batched update_deviatoric_stress), T-C5
// the implicit radial return, the explicit variant, and the batched entry
// points' argument checks.
#include <hullpoint/core/error.hpp>
#include <hullpoint/kernels/materials/copper.hpp>
#include <hullpoint/kernels/materials/hypoelastic.hpp>
#include <hullpoint/kernels/materials/johnson_cook.hpp>
#include <hullpoint/kernels/materials/radial_return.hpp>
#include <hullpoint/kernels/stress_update.hpp>

#include <backends.hpp>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace {

using hullpoint::Axisymmetric2D;
using hullpoint::Cartesian3D;
using hullpoint::J2Plasticity;
using hullpoint::JohnsonCook;
using hullpoint::Planar2D;
using hullpoint::VelocityGradient;

template <class Space>
using Matrix = Kokkos::View<double**, Kokkos::LayoutLeft, typename Space::memory_space>;
template <class Space>
using Vector = Kokkos::View<double*, Kokkos::LayoutLeft, typename Space::memory_space>;

// Copper with constant Y = A: B = C = 0, and the point kept at T_room.
J2Plasticity<JohnsonCook> constant_yield(double chi) {
  auto m = hullpoint::ofhc_copper::strength();
  m.flow.B = 0.0;
  m.flow.C = 0.0;
  m.chi = chi;
  return m;
}

// Host Johnson-Cook, written out from (G8).
double jc_host(const JohnsonCook& jc, double eps, double rate, double T) {
  const double rs = std::max(rate / jc.rate0, 1.0);
  const double ts = std::min(std::max((T - jc.T_room) / (jc.T_melt - jc.T_room), 0.0), 1.0);
  return (jc.A + jc.B * std::pow(eps, jc.n)) * (1.0 + jc.C * std::log(rs)) * (1.0 - std::pow(ts, jc.m));
}

// T-C2 for one geometry: shear rate gdot in the (0, 1) plane (rz: the r-z
// plane) with W = 0, forward Euler (exact for this constant rate) and the
// implicit return; per step S_01, d_eps_p, plastic work, dT, and the largest
// other component.
template <class Space, class Geometry>
void check_pure_shear() {
  constexpr int steps = 300;
  const double gdot = 0.01, dt = 1e-3, rho = 8.93, T = 294.0;  // 1/us, us, g/cm^3, K
  const auto m = constant_yield(0.9);
  const double G = m.G, Y = m.flow.A;
  Matrix<Space> out("hullpoint::test::shear", steps, 5);
  Kokkos::parallel_for(
      "hullpoint::test::pure_shear", Kokkos::RangePolicy<Space>(0, 1), KOKKOS_LAMBDA(int) {
        VelocityGradient<Geometry> L;
        for (int a = 0; a < Geometry::gradient_components; ++a) L.c[a] = 0.0;
        L(0, 1) = 0.5 * gdot;  // D_01 = gdot / 2, W = 0
        L(1, 0) = 0.5 * gdot;
        const int shear = Geometry::dim == 2 ? 2 : 5;  // packed xy (rz: rz)
        typename Geometry::Stress S;
        for (int a = 0; a < Geometry::stress_components; ++a) S.c[a] = 0.0;
        double eps_p = 0.0;
        for (int k = 0; k < steps; ++k) {
          const auto rate = hullpoint::deviatoric_rate<Geometry>(L, S, m);
          for (int a = 0; a < Geometry::stress_components; ++a) S.c[a] += dt * rate.c[a];
          const auto r = hullpoint::radial_return<Geometry>(S, eps_p, T, rho, dt, 0.0, m);
          S = r.S;
          eps_p += r.d_eps_p;
          double other = 0.0;
          for (int a = 0; a < Geometry::stress_components; ++a)
            if (a != shear) other = hullpoint::math::max(other, hullpoint::math::abs(S.c[a]));
          out(k, 0) = S.c[shear];
          out(k, 1) = r.d_eps_p;
          out(k, 2) = r.plastic_work;
          out(k, 3) = r.dT;
          out(k, 4) = other;
        }
      });
  auto o = hullpoint::test::to_host(out);
  const double t_yield = Y / (std::sqrt(3.0) * G * gdot);  // sqrt(3) G gdot t = Y
  double eps_p = 0.0;
  int plastic_steps = 0;
  for (int k = 0; k < steps; ++k) {
    const double t = (k + 1) * dt;
    INFO("step " << k << ", t = " << t << " us (yield at " << t_yield << ")");
    CHECK(o(k, 4) == 0.0);  // the normal components stay exactly 0
    eps_p += o(k, 1);
    if (t < t_yield) {
      CHECK(std::abs(o(k, 0) - G * gdot * t) <= 1e-13 * G * gdot * t);
      CHECK(o(k, 1) == 0.0);
    } else {
      CHECK(std::abs(o(k, 0) - Y / std::sqrt(3.0)) <= 1e-13 * Y);
      // The accumulated plastic strain is gdot (t - t_yield) / sqrt(3) exactly.
      CHECK(std::abs(eps_p - gdot * (t - t_yield) / std::sqrt(3.0)) <= 1e-12 * gdot * t);
      // Plastic work rate = Y eps_p_dot; the heating is chi W_p / (rho c_p).
      CHECK(std::abs(o(k, 2) - Y * o(k, 1)) <= 1e-12 * Y * o(k, 1));
      CHECK(std::abs(o(k, 3) - m.chi * o(k, 2) / (rho * m.c_p)) <= 1e-14 * o(k, 3));
      if ((k * dt) > t_yield) {
        // Steady flow: eps_p_dot = gdot / sqrt(3) and the plastic work is the
        // whole stress power S:D dt = 2 S_01 D_01 dt.
        ++plastic_steps;
        CHECK(std::abs(o(k, 1) - gdot * dt / std::sqrt(3.0)) <= 1e-10 * gdot * dt);
        CHECK(std::abs(o(k, 2) - 2.0 * o(k, 0) * 0.5 * gdot * dt) <= 1e-10 * o(k, 2));
      }
    }
  }
  CHECK(plastic_steps > steps / 2);
}

// T-C3 through the batched update_deviatoric_stress: uniaxial compression
// at rate edot along axis `axis` (a gradient column), n points with
// different rates, chi = 0 so Y stays A. After yield (2 G edot t = Y): the
// compressed deviator is -(2/3) Y, the others Y/3, and eps_p = (2/3) edot
// (t - t_yield).
template <class Space, class Geometry>
void check_uniaxial_strain(int axis_component, int axis_packed, std::vector<int> lateral_packed) {
  const std::vector<double> edot{0.005, 0.01, 0.02, 0.04};
  const int n = static_cast<int>(edot.size()), steps = 200;
  const double dt = 1e-3;
  const auto m = constant_yield(0.0);
  const double G = m.G, Y = m.flow.A;
  std::vector<double> L_rows(static_cast<std::size_t>(n) * Geometry::gradient_components, 0.0);
  for (int i = 0; i < n; ++i) L_rows[i * Geometry::gradient_components + axis_component] = -edot[i];
  auto L = hullpoint::test::to_device_2d<Space>(L_rows, n, Geometry::gradient_components, "hullpoint::test::L");
  Matrix<Space> S("hullpoint::test::S", n, Geometry::stress_components);
  Vector<Space> eps_p("hullpoint::test::eps_p", n), T("hullpoint::test::T", n), rho("hullpoint::test::rho", n);
  Kokkos::deep_copy(T, 294.0);
  Kokkos::deep_copy(rho, 8.93);
  Space space;
  for (int k = 0; k < steps; ++k)  // in place: outputs alias the inputs
    hullpoint::update_deviatoric_stress<Geometry>(space, L, S, eps_p, T, rho, dt, m, S, eps_p, T);
  auto hS = hullpoint::test::to_host(S);
  auto he = hullpoint::test::to_host(eps_p);
  auto hT = hullpoint::test::to_host(T);
  const double t = steps * dt;
  for (int i = 0; i < n; ++i) {
    const double t_yield = Y / (2.0 * G * edot[i]);
    INFO("edot " << edot[i] << ", yield at " << t_yield << " us");
    REQUIRE(t_yield < t);
    CHECK(std::abs(hS(i, axis_packed) + 2.0 / 3.0 * Y) <= 1e-13 * Y);
    for (int a : lateral_packed) {
      CHECK(std::abs(hS(i, a) - Y / 3.0) <= 1e-13 * Y);
      CHECK(std::abs(hS(i, axis_packed) - hS(i, a) + Y) <= 1e-13 * Y);  // sigma_axis - sigma_lateral = -Y
    }
    CHECK(std::abs(he(i) - 2.0 / 3.0 * edot[i] * (t - t_yield)) <= 1e-11 * edot[i] * t);
    CHECK(hT(i) == 294.0);
  }
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("Johnson-Cook flow stress clamps and slopes", "[materials][johnson_cook]", Backends) {
  using Space = TestType;
  const JohnsonCook jc = hullpoint::ofhc_copper::johnson_cook();
  // Columns in: eps_p, rate, T. Out: Y, dY/deps, dY/drate, and central
  // differences of Y in eps_p and in rate.
  std::vector<double> rows;
  const double eps_values[] = {0.0, 1e-3, 0.05, 0.3, 1.0, 2.0};
  const double rate_values[] = {0.0, 5e-7, 1e-6, 1e-4, 1e-2, 1.0};
  const double T_values[] = {200.0, 294.0, 500.0, 1000.0, 1356.0, 1500.0};
  for (double e : eps_values)
    for (double r : rate_values)
      for (double T : T_values) rows.insert(rows.end(), {e, r, T});
  const int n = static_cast<int>(rows.size() / 3);
  auto in = hullpoint::test::to_device_2d<Space>(rows, n, 3, "hullpoint::test::jc_in");
  Matrix<Space> out("hullpoint::test::jc_out", n, 5);
  Kokkos::parallel_for(
      "hullpoint::test::johnson_cook", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int k) {
        const double e = in(k, 0), r = in(k, 1), T = in(k, 2);
        const auto s = jc.flow_stress_slopes(e, r, T);
        out(k, 0) = jc.flow_stress(e, r, T);
        out(k, 1) = s.dY_deps_p;
        out(k, 2) = s.dY_drate;
        const double he = 1e-6 * e, hr = 1e-6 * r;
        out(k, 3) = he > 0.0 ? (jc.flow_stress(e + he, r, T) - jc.flow_stress(e - he, r, T)) / (2.0 * he) : 0.0;
        out(k, 4) = hr > 0.0 ? (jc.flow_stress(e, r + hr, T) - jc.flow_stress(e, r - hr, T)) / (2.0 * hr) : 0.0;
        if (s.Y != out(k, 0)) out(k, 0) = -1.0;  // the two evaluations agree exactly
      });
  auto o = hullpoint::test::to_host(out);
  for (int k = 0; k < n; ++k) {
    const double e = rows[3 * k], r = rows[3 * k + 1], T = rows[3 * k + 2];
    INFO("eps_p " << e << ", rate " << r << ", T " << T);
    const double Y = jc_host(jc, e, r, T);
    CHECK(std::abs(o(k, 0) - Y) <= 1e-14 * jc.A * 10);
    if (T >= jc.T_melt) CHECK(o(k, 0) == 0.0);
    if (T <= jc.T_room && r <= jc.rate0) CHECK(std::abs(o(k, 0) - (jc.A + jc.B * std::pow(e, jc.n))) <= 1e-15);
    // Slopes against the central differences (O(h^2) ~ 1e-12 relative),
    // where Y is smooth: away from eps = 0 and the rate clamp.
    if (e > 0.0 && T < jc.T_melt) CHECK(std::abs(o(k, 1) - o(k, 3)) <= 1e-7 * std::abs(o(k, 1)));
    if (r > 1.001 * jc.rate0 && T < jc.T_melt) CHECK(std::abs(o(k, 2) - o(k, 4)) <= 1e-7 * std::abs(o(k, 2)));
    if (r <= jc.rate0) CHECK(o(k, 2) == 0.0);
    if (e == 0.0 && T < jc.T_melt) CHECK(o(k, 1) >= 1e299);  // eps^(n-1) unbounded at 0
  }
}

TEMPLATE_LIST_TEST_CASE("T-C2 pure shear with constant yield in planar 2D", "[materials][plasticity]", Backends) {
  check_pure_shear<TestType, Planar2D>();
}
TEMPLATE_LIST_TEST_CASE("T-C2 pure shear with constant yield in rz", "[materials][plasticity]", Backends) {
  check_pure_shear<TestType, Axisymmetric2D>();
}
TEMPLATE_LIST_TEST_CASE("T-C2 pure shear with constant yield in 3D", "[materials][plasticity]", Backends) {
  check_pure_shear<TestType, Cartesian3D>();
}

TEMPLATE_LIST_TEST_CASE("T-C3 uniaxial strain saturates at -2/3 Y in planar 2D", "[materials][plasticity]",
                        Backends) {
  check_uniaxial_strain<TestType, Planar2D>(0, 0, {1});  // along x; S_zz is implied
}
TEMPLATE_LIST_TEST_CASE("T-C3 uniaxial strain saturates at -2/3 Y in rz", "[materials][plasticity]", Backends) {
  check_uniaxial_strain<TestType, Axisymmetric2D>(3, 1, {0, 3});  // along z: L_zz; S_rr = S_tt = Y/3
}
TEMPLATE_LIST_TEST_CASE("T-C3 uniaxial strain saturates at -2/3 Y in 3D", "[materials][plasticity]", Backends) {
  check_uniaxial_strain<TestType, Cartesian3D>(0, 0, {1, 2});
}

TEMPLATE_LIST_TEST_CASE("T-C5 implicit radial return lands on the Johnson-Cook yield surface",
                        "[materials][plasticity]", Backends) {
  using Space = TestType;
  constexpr int n = 20000;
  const auto m = hullpoint::ofhc_copper::strength();
  // Random 3D trial deviators of sigma_eq* up to ~30 A, eps_p in [0, 2],
  // T in [250, 1400] K (some at or above melt), dt in [1e-5, 1e-1] us.
  std::mt19937_64 rng(31u);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> rows;
  for (int i = 0; i < n; ++i) {
    double s[6];
    for (double& c : s) c = 2.0 * u(rng) - 1.0;
    const double tr = (s[0] + s[1] + s[2]) / 3.0;
    for (int a = 0; a < 3; ++a) s[a] -= tr;
    const double seq = std::sqrt(1.5 * (s[0] * s[0] + s[1] * s[1] + s[2] * s[2] +
                                        2 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5])));
    const double target = m.flow.A * 30.0 * std::pow(u(rng), 2.0);
    for (double& c : s) c *= target / seq;
    rows.insert(rows.end(), s, s + 6);
    rows.push_back(2.0 * std::pow(u(rng), 2.0));
    rows.push_back(250.0 + 1150.0 * u(rng));
    rows.push_back(std::pow(10.0, -5.0 + 4.0 * u(rng)));
  }
  auto in = hullpoint::test::to_device_2d<Space>(rows, n, 9, "hullpoint::test::trial");
  // Out: S (6), d, sigma_eq of S recomputed, Y(eps_p + d, d / dt, T), iterations, converged.
  Matrix<Space> out("hullpoint::test::returned", n, 11);
  Kokkos::parallel_for(
      "hullpoint::test::radial_return", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int i) {
        hullpoint::SymTensor<3> S;
        for (int a = 0; a < 6; ++a) S.c[a] = in(i, a);
        const double eps_p = in(i, 6), T = in(i, 7), dt = in(i, 8);
        const auto r = hullpoint::radial_return<Cartesian3D>(S, eps_p, T, 8.93, dt, 0.0, m);
        for (int a = 0; a < 6; ++a) out(i, a) = r.S.c[a];
        out(i, 6) = r.d_eps_p;
        out(i, 7) = hullpoint::equivalent_stress<Cartesian3D>(r.S);
        out(i, 8) = m.flow.flow_stress(eps_p + r.d_eps_p, r.d_eps_p / dt, T);
        out(i, 9) = r.iterations;
        out(i, 10) = r.converged ? 1.0 : 0.0;
      });
  auto o = hullpoint::test::to_host(out);
  int plastic = 0, melted = 0, max_iterations = 0;
  for (int i = 0; i < n; ++i) {
    const double* s = &rows[9 * i];
    const double eps_p = s[6], T = s[7], dt = s[8];
    const double seq = std::sqrt(1.5 * (s[0] * s[0] + s[1] * s[1] + s[2] * s[2] +
                                        2 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5])));
    const double Y0 = jc_host(m.flow, eps_p, 0.0, T);
    INFO("point " << i << ": sigma_eq* " << seq << ", eps_p " << eps_p << ", T " << T << ", dt " << dt);
    CHECK(o(i, 10) == 1.0);
    if (seq <= Y0) {  // elastic: untouched
      CHECK(o(i, 6) == 0.0);
      for (int a = 0; a < 6; ++a) CHECK(std::abs(o(i, a) - s[a]) <= 1e-15 * seq);  // trace removal: round-off
      continue;
    }
    ++plastic;
    melted += T >= m.flow.T_melt ? 1 : 0;
    max_iterations = std::max(max_iterations, static_cast<int>(o(i, 9)));
    // On the yield surface at the end-of-step state, to the return's tolerance.
    CHECK(std::abs(o(i, 7) - o(i, 8)) <= 1e-10 * seq);
    CHECK(o(i, 6) > 0.0);
    CHECK(o(i, 6) <= seq / (3.0 * m.G) * (1.0 + 1e-15));  // the bracket's upper end, up to round-off
    // Radial: S = (1 - 3G d / sigma_eq*) S*.
    const double scale = 1.0 - 3.0 * m.G * o(i, 6) / seq;
    for (int a = 0; a < 6; ++a) CHECK(std::abs(o(i, a) - scale * s[a]) <= 1e-14 * seq);
  }
  INFO(plastic << " plastic returns (" << melted << " melted), at most " << max_iterations << " iterations");
  CHECK(plastic >= n / 2);
  CHECK(melted > 0);
  CHECK(max_iterations <= 10);  // Newton in ln d: 7 at most on this set
}

TEMPLATE_LIST_TEST_CASE("T-C5 implicit radial return is monotonic in dt", "[materials][plasticity]", Backends) {
  using Space = TestType;
  const auto m = hullpoint::ofhc_copper::strength();
  // One rz trial state, sigma_eq* = 5 A; dt from 1e-6 us to 1e3 us. A longer
  // step at the same trial stress means a lower plastic strain rate, so a
  // lower Y: d_eps_p grows and sigma_eq falls, up to the solver tolerance
  // (|f| <= tol sigma_eq*, i.e. tol sigma_eq* / (3G) in d).
  constexpr int n = 46;
  Matrix<Space> out("hullpoint::test::dt_scan", n, 3);
  Kokkos::parallel_for(
      "hullpoint::test::dt_scan", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int k) {
        hullpoint::AxiSymTensor S{{-2.0, 1.0, 0.5, 1.0}};
        const double seq = hullpoint::equivalent_stress<Axisymmetric2D>(S);
        for (int a = 0; a < 4; ++a) S.c[a] *= 5.0 * m.flow.A / seq;
        const double dt = hullpoint::math::pow(10.0, -6.0 + 0.2 * k);
        const auto r = hullpoint::radial_return<Axisymmetric2D>(S, 0.1, 400.0, 8.93, dt, 0.0, m);
        out(k, 0) = r.d_eps_p;
        out(k, 1) = r.sigma_eq;
        out(k, 2) = hullpoint::equivalent_stress<Axisymmetric2D>(r.S);
      });
  auto o = hullpoint::test::to_host(out);
  const double seq = 5.0 * m.flow.A, slack = m.tolerance * seq / (3.0 * m.G);
  for (int k = 0; k < n; ++k) {
    INFO("dt = 1e" << (-6.0 + 0.2 * k) << " us: d_eps_p " << o(k, 0) << ", sigma_eq " << o(k, 1));
    CHECK(std::abs(o(k, 1) - o(k, 2)) <= 1e-14 * seq);
    if (k > 0) {
      CHECK(o(k, 0) >= o(k - 1, 0) - slack);
      CHECK(o(k, 1) <= o(k - 1, 1) + m.tolerance * seq);
    }
  }
  CHECK(o(n - 1, 0) > o(0, 0) * 1.01);  // the rate dependence is visible over the range
}

TEMPLATE_LIST_TEST_CASE("explicit radial return scales to Y at the start state", "[materials][plasticity]",
                        Backends) {
  using Space = TestType;
  const auto m = hullpoint::ofhc_copper::strength(hullpoint::ofhc_copper::shear_modulus,
                                                  hullpoint::ReturnMapping::explicit_yield);
  // Planar 2D trial states along one direction at growing sigma_eq*, with
  // eq_strain_rate 1e-2 / us: d = (sigma_eq* - Y) / (3G), S = (Y / sigma_eq*) S*.
  constexpr int n = 40;
  const double eps_p = 0.2, T = 500.0, rate = 1e-2;
  Matrix<Space> out("hullpoint::test::explicit", n, 6);
  Kokkos::parallel_for(
      "hullpoint::test::explicit_return", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int k) {
        hullpoint::SymTensor<2> S{{1.0, -0.5, 0.7}};
        const double seq = hullpoint::equivalent_stress<Planar2D>(S);
        for (int a = 0; a < 3; ++a) S.c[a] *= 1e-4 * (k + 1) / seq;
        const auto r = hullpoint::radial_return<Planar2D>(S, eps_p, T, 8.93, 1e-3, rate, m);
        for (int a = 0; a < 3; ++a) out(k, a) = r.S.c[a];
        out(k, 3) = r.d_eps_p;
        out(k, 4) = r.sigma_eq;
        out(k, 5) = r.dT;
      });
  auto o = hullpoint::test::to_host(out);
  const double Y = jc_host(m.flow, eps_p, rate, T);
  const double dir[3] = {1.0, -0.5, 0.7};
  const double dir_eq = std::sqrt(1.5 * (1.0 + 0.25 + 0.25 + 2 * 0.49));
  int plastic = 0;
  for (int k = 0; k < n; ++k) {
    const double seq = 1e-4 * (k + 1);
    INFO("sigma_eq* " << seq << ", Y " << Y);
    const double d = seq > Y ? (seq - Y) / (3.0 * m.G) : 0.0;
    const double scale = seq > Y ? Y / seq : 1.0;
    plastic += seq > Y ? 1 : 0;
    CHECK(std::abs(o(k, 3) - d) <= 1e-15);
    for (int a = 0; a < 3; ++a) CHECK(std::abs(o(k, a) - scale * seq * dir[a] / dir_eq) <= 1e-15 * seq);
    CHECK(std::abs(o(k, 4) - std::min(seq, Y)) <= 1e-15 * seq);
    CHECK(std::abs(o(k, 5) - m.chi * Y * d / (8.93 * m.c_p)) <= 1e-12 * (o(k, 5) + 1e-30));
  }
  CHECK(plastic > 0);
  CHECK(plastic < n);
}

TEMPLATE_LIST_TEST_CASE("batched stress-update stages match the point functions", "[materials][stress_update]",
                        Backends) {
  using Space = TestType;
  using Geometry = Axisymmetric2D;
  constexpr int n = 500;
  const auto m = hullpoint::ofhc_copper::strength();
  std::mt19937_64 rng(41u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> L_rows(n * 5), S_rows(n * 4), eps_rows(n), T_rows(n), rho_rows(n);
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < 5; ++a) L_rows[5 * i + a] = 0.05 * u(rng);
    for (int a = 0; a < 3; ++a) S_rows[4 * i + a] = 2e-3 * u(rng);
    S_rows[4 * i + 3] = -(S_rows[4 * i] + S_rows[4 * i + 1]);
    eps_rows[i] = 0.5 * (1.0 + u(rng));
    T_rows[i] = 500.0 + 200.0 * u(rng);
    rho_rows[i] = 8.93 * (1.0 + 0.05 * u(rng));
  }
  auto L = hullpoint::test::to_device_2d<Space>(L_rows, n, 5, "hullpoint::test::L");
  auto S = hullpoint::test::to_device_2d<Space>(S_rows, n, 4, "hullpoint::test::S");
  auto eps = hullpoint::test::to_device<Space>(eps_rows, "hullpoint::test::eps_p");
  auto T = hullpoint::test::to_device<Space>(T_rows, "hullpoint::test::T");
  auto rho = hullpoint::test::to_device<Space>(rho_rows, "hullpoint::test::rho");
  const double dt = 1e-2;
  Space space;
  // Stage by stage: rate, S* = S + dt rate, return (S_out, d, dT).
  Matrix<Space> rate("hullpoint::test::rate", n, 4), trial("hullpoint::test::trial", n, 4),
      S_staged("hullpoint::test::S_staged", n, 4);
  Vector<Space> d("hullpoint::test::d", n), dT("hullpoint::test::dT", n);
  hullpoint::deviatoric_stress_rate<Geometry>(space, L, S, m, rate);
  Kokkos::deep_copy(trial, S);
  Kokkos::parallel_for(
      "hullpoint::test::axpy", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int i) {
        for (int a = 0; a < 4; ++a) trial(i, a) += dt * rate(i, a);
      });
  hullpoint::apply_radial_return<Geometry>(space, trial, eps, T, rho, Matrix<Space>(), dt, m, S_staged, d, dT);
  // Fused, out of place.
  Matrix<Space> S_fused("hullpoint::test::S_fused", n, 4);
  Vector<Space> eps_out("hullpoint::test::eps_out", n), T_out("hullpoint::test::T_out", n);
  hullpoint::update_deviatoric_stress<Geometry>(space, L, S, eps, T, rho, dt, m, S_fused, eps_out, T_out);
  // And the point functions, on the device.
  Matrix<Space> ref("hullpoint::test::ref", n, 6);
  Kokkos::parallel_for(
      "hullpoint::test::reference", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int i) {
        const auto Li = hullpoint::load_velocity_gradient<Geometry>(L, i);
        auto Si = hullpoint::load_stress<Geometry>(S, i);
        const auto r = hullpoint::deviatoric_rate<Geometry>(Li, Si, m.G);
        for (int a = 0; a < 4; ++a) Si.c[a] += dt * r.c[a];
        const auto q = hullpoint::radial_return<Geometry>(Si, eps(i), T(i), rho(i), dt, 0.0, m);
        for (int a = 0; a < 4; ++a) ref(i, a) = q.S.c[a];
        ref(i, 4) = q.d_eps_p;
        ref(i, 5) = q.dT;
      });
  auto hs = hullpoint::test::to_host(S_staged);
  auto hf = hullpoint::test::to_host(S_fused);
  auto hd = hullpoint::test::to_host(d);
  auto hdT = hullpoint::test::to_host(dT);
  auto he = hullpoint::test::to_host(eps_out);
  auto hT = hullpoint::test::to_host(T_out);
  auto hr = hullpoint::test::to_host(ref);
  int plastic = 0;
  for (int i = 0; i < n; ++i) {
    INFO("point " << i);
    for (int a = 0; a < 4; ++a) {
      CHECK(hs(i, a) == hr(i, a));  // the same arithmetic, bit for bit
      CHECK(hf(i, a) == hr(i, a));
    }
    CHECK(hd(i) == hr(i, 4));
    CHECK(hdT(i) == hr(i, 5));
    CHECK(he(i) == eps_rows[i] + hr(i, 4));
    CHECK(hT(i) == T_rows[i] + hr(i, 5));
    plastic += hr(i, 4) > 0.0 ? 1 : 0;
  }
  CHECK(plastic >= n / 4);
}

TEMPLATE_LIST_TEST_CASE("batched stress update rejects bad arguments and handles NoStrength",
                        "[materials][stress_update]", Backends) {
  using Space = TestType;
  Space space;
  const auto m = hullpoint::ofhc_copper::strength();
  constexpr int n = 8;
  Matrix<Space> L("hullpoint::test::L", n, 4), S("hullpoint::test::S", n, 3), wrong("hullpoint::test::wrong", n, 4);
  Vector<Space> eps("hullpoint::test::eps", n), T("hullpoint::test::T", n), rho("hullpoint::test::rho", n),
      short_view("hullpoint::test::short", n - 1);
  Kokkos::deep_copy(rho, 8.93);
  Kokkos::deep_copy(S, 1e-3);
  Kokkos::deep_copy(L, 0.1);
  CHECK_THROWS_AS(hullpoint::update_deviatoric_stress<Planar2D>(space, L, wrong, eps, T, rho, 1e-3, m, S, eps, T),
                  hullpoint::Error);
  CHECK_THROWS_AS(hullpoint::update_deviatoric_stress<Planar2D>(space, L, S, short_view, T, rho, 1e-3, m, S, eps, T),
                  hullpoint::Error);
  CHECK_THROWS_AS(hullpoint::update_deviatoric_stress<Planar2D>(space, L, S, eps, T, rho, 0.0, m, S, eps, T),
                  hullpoint::Error);
  auto bad = m;
  bad.G = -1.0;
  CHECK_THROWS_AS(hullpoint::update_deviatoric_stress<Planar2D>(space, L, S, eps, T, rho, 1e-3, bad, S, eps, T),
                  hullpoint::Error);
  // The explicit return needs L; the implicit one accepts an empty View.
  auto expl = m;
  expl.mapping = hullpoint::ReturnMapping::explicit_yield;
  CHECK_THROWS_AS(hullpoint::apply_radial_return<Planar2D>(space, S, eps, T, rho, Matrix<Space>(), 1e-3, expl, S,
                                                           Vector<Space>(), Vector<Space>()),
                  hullpoint::Error);
  CHECK_NOTHROW(hullpoint::apply_radial_return<Planar2D>(space, S, eps, T, rho, Matrix<Space>(), 1e-3, m, S,
                                                         Vector<Space>(), Vector<Space>()));
  // A fluid: the rate and the returned deviator are 0.
  Matrix<Space> rate("hullpoint::test::rate", n, 3);
  Kokkos::deep_copy(rate, 1.0);
  hullpoint::deviatoric_stress_rate<Planar2D>(space, L, S, hullpoint::NoStrength{}, rate);
  hullpoint::update_deviatoric_stress<Planar2D>(space, L, S, eps, T, rho, 1e-3, hullpoint::NoStrength{}, S, eps, T);
  auto hr = hullpoint::test::to_host(rate);
  auto hs = hullpoint::test::to_host(S);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) {
      CHECK(hr(i, a) == 0.0);
      CHECK(hs(i, a) == 0.0);
    }
}
