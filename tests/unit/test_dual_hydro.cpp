// The dual-particle step on exact solutions of the field equations:
// a uniformly translating cold block stays rigid (Galilean invariance of
// every kernel in the chain), a homogeneous compression gives the exact
// density and energy rates in the interior, and a rigid rotation has no
// compression, no heating and no viscosity; a stiff hourglass damping
// shortens the step instead of making the pattern grow; the planar Noh
// problem on the 2-D lattice with symmetry planes stays one-dimensional near
// the planes and has the shock speed and plateau density of the exact
// solution (METHOD 8.2).
#include <hullpoint/kernels/dual_hydro_step.hpp>
#include <hullpoint/kernels/materials/ideal_gas.hpp>
#include <hullpoint/kernels/problems/noh_setup.hpp>

#include <backends.hpp>
#include <catch2/catch.hpp>

#include <cmath>

namespace {

using hullpoint::DualHydroParams;
using hullpoint::DualHydroState;
using hullpoint::IdealGas;
using hullpoint::Material;
using hullpoint::Planar2D;

// Staggered n x n block: stress points at (i, k) * h, velocity points at the
// cell centres, velocity u(x) = u0 + G x; the outer stress layer is a free
// surface.
template <class Space>
DualHydroState<Planar2D, typename Space::memory_space> staggered_block(int n, double h, const double u0[2],
                                                                      const double G[2][2], double rho0, double e0) {
  using Mem = typename Space::memory_space;
  DualHydroState<Planar2D, Mem> y;
  const int ns = (n + 1) * (n + 1), nv = n * n;
  y.stress = hullpoint::make_stress_points<Planar2D, Mem>(ns);
  y.velocity = hullpoint::VelocityPoints<2, Mem>(nv);
  auto sx = Kokkos::create_mirror_view(y.stress.x);
  auto rho = Kokkos::create_mirror_view(y.stress.rho);
  auto e = Kokkos::create_mirror_view(y.stress.e);
  auto fl = Kokkos::create_mirror_view(y.stress.flags);
  auto mass = Kokkos::create_mirror_view(y.stress.mass);
  for (int i = 0; i <= n; ++i)
    for (int k = 0; k <= n; ++k) {
      const int s = i * (n + 1) + k;
      sx(s, 0) = i * h;
      sx(s, 1) = k * h;
      rho(s) = rho0;
      e(s) = e0;
      mass(s) = rho0 * h * h;
      const bool edge = i == 0 || k == 0 || i == n || k == n;
      fl(s) = edge ? (hullpoint::flags::boundary | hullpoint::flags::free_surface) : 0u;
    }
  auto vx = Kokkos::create_mirror_view(y.velocity.x);
  auto vu = Kokkos::create_mirror_view(y.velocity.u);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k) {
      const int v = i * n + k;
      vx(v, 0) = (i + 0.5) * h;
      vx(v, 1) = (k + 0.5) * h;
      for (int a = 0; a < 2; ++a) vu(v, a) = u0[a] + G[a][0] * vx(v, 0) + G[a][1] * vx(v, 1);
    }
  Kokkos::deep_copy(y.stress.x, sx);
  Kokkos::deep_copy(y.stress.rho, rho);
  Kokkos::deep_copy(y.stress.e, e);
  Kokkos::deep_copy(y.stress.flags, fl);
  Kokkos::deep_copy(y.stress.mass, mass);
  Kokkos::deep_copy(y.velocity.x, vx);
  Kokkos::deep_copy(y.velocity.u, vu);
  return y;
}

bool interior(double x, double y, double lo, double hi) { return x > lo && x < hi && y > lo && y < hi; }

}  // namespace

TEMPLATE_LIST_TEST_CASE("dual hydro: a translating cold block moves rigidly", "[hydro]", Backends) {
  using Space = TestType;
  const double u0[2] = {0.3, -0.2}, G[2][2] = {{0.0, 0.0}, {0.0, 0.0}};
  auto y = staggered_block<Space>(8, 1.0, u0, G, 1.0, 0.0);
  auto x0 = hullpoint::test::host_copy(y.velocity.x);
  auto s0 = hullpoint::test::host_copy(y.stress.x);
  DualHydroParams params;
  params.dt_max = 0.5;  // cold and at rest relative to itself: (V9) sets no limit
  hullpoint::initialize_dual_neighbors(Space(), y, params, 1.0);
  hullpoint::DualHydroStepper<Planar2D, Material<IdealGas>, Space> stepper(Space(), y, Material<IdealGas>{IdealGas{}},
                                                                          params);
  while (y.t < 5.0) stepper.step(y, 5.0);
  REQUIRE(y.steps == 10);
  REQUIRE(y.t == 5.0);
  auto x = hullpoint::test::to_host(y.velocity.x);
  auto u = hullpoint::test::to_host(y.velocity.u);
  auto sx = hullpoint::test::to_host(y.stress.x);
  auto rho = hullpoint::test::to_host(y.stress.rho);
  auto e = hullpoint::test::to_host(y.stress.e);
  auto su = hullpoint::test::to_host(y.stress.u);  // the output u_s of the last step (block starts with 0)
  for (std::size_t v = 0; v < x.extent(0); ++v)
    for (int a = 0; a < 2; ++a) {
      CHECK(u(v, a) == Approx(u0[a]).margin(1e-12));
      CHECK(x(v, a) == Approx(x0(v, a) + u0[a] * y.t).margin(1e-11));
    }
  for (std::size_t s = 0; s < sx.extent(0); ++s) {
    for (int a = 0; a < 2; ++a) {
      CHECK(sx(s, a) == Approx(s0(s, a) + u0[a] * y.t).margin(1e-11));
      CHECK(su(s, a) == Approx(u0[a]).margin(1e-12));
    }
    CHECK(rho(s) == Approx(1.0).margin(1e-12));
    CHECK(e(s) == Approx(0.0).margin(1e-12));
  }
}

TEMPLATE_LIST_TEST_CASE("dual hydro: homogeneous compression gives the exact interior rates", "[hydro]", Backends) {
  using Space = TestType;
  const double eps = 0.01, gamma = 1.4, rho0 = 2.0, e0 = 0.5;
  const double u0[2] = {0.0, 0.0}, G[2][2] = {{-eps, 0.0}, {0.0, -eps}};
  auto y = staggered_block<Space>(8, 1.0, u0, G, rho0, e0);
  DualHydroParams params;
  params.viscosity.a1 = 0.0;  // the exact rates below are those of the inviscid equations
  params.viscosity.a2 = 0.0;
  hullpoint::initialize_dual_neighbors(Space(), y, params, 1.0);
  using Mat = Material<IdealGas>;
  hullpoint::DualHydroStepper<Planar2D, Mat, Space> stepper(Space(), y, Mat{IdealGas{gamma}}, params);
  hullpoint::DualRates<2, typename Space::memory_space> r(y.stress.size(), y.velocity.size(), 3, "hullpoint::test");
  stepper.evaluate_rates(y, r, "test");
  auto sx = hullpoint::test::to_host(y.stress.x);
  auto drho = hullpoint::test::to_host(r.rho);
  auto de = hullpoint::test::to_host(r.e);
  auto us = hullpoint::test::to_host(stepper.stress_point_velocity());
  const double p = (gamma - 1.0) * rho0 * e0;
  int checked = 0;
  for (std::size_t s = 0; s < sx.extent(0); ++s) {
    if (!interior(sx(s, 0), sx(s, 1), 0.5, 7.5)) continue;
    ++checked;
    // div u = -2 eps: rho' = 2 eps rho, e' = -p div u / rho = 2 eps p / rho.
    CHECK(drho(s) == Approx(2.0 * eps * rho0).epsilon(1e-12));
    CHECK(de(s) == Approx(2.0 * eps * p / rho0).epsilon(1e-12));
    for (int a = 0; a < 2; ++a) CHECK(us(s, a) == Approx(-eps * sx(s, a)).margin(1e-12));
  }
  CHECK(checked == 7 * 7);
  // A uniform pressure has no divergence: interior velocity points do not accelerate.
  auto vx = hullpoint::test::to_host(y.velocity.x);
  auto a = hullpoint::test::to_host(r.uv);
  for (std::size_t v = 0; v < vx.extent(0); ++v) {
    if (!interior(vx(v, 0), vx(v, 1), 1.0, 7.0)) continue;
    for (int c = 0; c < 2; ++c) CHECK(a(v, c) == Approx(0.0).margin(1e-12));
  }
}

TEMPLATE_LIST_TEST_CASE("dual hydro: a rigid rotation neither compresses nor heats", "[hydro]", Backends) {
  using Space = TestType;
  const double w = 0.02;
  const double u0[2] = {0.0, 0.0}, G[2][2] = {{0.0, -w}, {w, 0.0}};
  auto y = staggered_block<Space>(8, 1.0, u0, G, 1.0, 1.0);
  DualHydroParams params;  // default viscosity: Q must vanish by itself
  hullpoint::initialize_dual_neighbors(Space(), y, params, 1.0);
  using Mat = Material<IdealGas>;
  hullpoint::DualHydroStepper<Planar2D, Mat, Space> stepper(Space(), y, Mat{IdealGas{}}, params);
  hullpoint::DualRates<2, typename Space::memory_space> r(y.stress.size(), y.velocity.size(), 3, "hullpoint::test");
  stepper.evaluate_rates(y, r, "test");
  auto sx = hullpoint::test::to_host(y.stress.x);
  auto drho = hullpoint::test::to_host(r.rho);
  auto de = hullpoint::test::to_host(r.e);
  auto Q = hullpoint::test::to_host(stepper.viscosity());
  for (std::size_t s = 0; s < sx.extent(0); ++s) {
    if (!interior(sx(s, 0), sx(s, 1), 0.5, 7.5)) continue;
    CHECK(drho(s) == Approx(0.0).margin(1e-14));
    CHECK(de(s) == Approx(0.0).margin(1e-14));
    for (int k = 0; k < 3; ++k) CHECK(Q(s, k) == Approx(0.0).margin(1e-14));
  }
}

// Planar Noh (METHOD 8.2, E1-E2 with k = 1): gas at rho = 1 moving at -1
// along x onto the symmetry plane x = 0, on the Noh lattice (spacing 1,
// 12 x 12 cells) with the symmetry plane y = 0 as well and no free surfaces
// (the flow is 1-D, so the outer faces carry no traction jump). Stress
// points on the planes fit their velocity over the mirror images of their
// neighbours (METHOD 2.5); the corner (0, 0) has a single real neighbour,
// and its rank-1 fit without the images gave u_y ~ 4e-2 at the first step.
// The flow is checked 1-D in the rows next to y = 0, to 1e-3 (u_y) and 1 %
// (rows' density), not to round-off: the one-sided fits of the top layer (an
// outer face, not a symmetry plane) differ from the interior ones for the
// non-linear shock profile, and that perturbation reaches the bottom rows at
// the 1e-4..1e-3 level by t = 3.
TEMPLATE_LIST_TEST_CASE("dual hydro: a stiff hourglass damping shortens the step and the pattern decays", "[hydro]",
                        Backends) {
  // Warm gas at rest with a checkerboard on u_x. With hourglass_linear = 20
  // the damping's rate is about 20 c / l, so at the (V9) step nu dt is about
  // 16: Heun's predictor-corrector would multiply the pattern by about 100
  // per step. At the damping's own step it decays, by at most 1 - 1.6 +
  // 1.6^2 / 2 = 0.68 per step where the rate is largest.
  using Space = TestType;
  const int n = 8;
  const double h = 1.0, u0[2] = {0.0, 0.0}, G[2][2] = {{0.0, 0.0}, {0.0, 0.0}}, amplitude = 1e-3;
  auto y = staggered_block<Space>(n, h, u0, G, 1.0, 1.0);
  auto vu = hullpoint::test::to_host(y.velocity.u);
  auto mv = hullpoint::test::to_host(y.velocity.mass);
  auto checker = [&](int v) { return ((v / n + v % n) % 2 ? 1.0 : -1.0); };
  for (int v = 0; v < n * n; ++v) {
    vu(v, 0) = amplitude * checker(v);
    mv(v) = h * h;  // rho0 h^2
  }
  Kokkos::deep_copy(y.velocity.u, vu);
  Kokkos::deep_copy(y.velocity.mass, mv);
  // The pattern's amplitude over the velocity points two cells or more
  // inside the free surface, which the block's expansion has not reached.
  auto interior_amplitude = [&] {
    const auto u = hullpoint::test::to_host(y.velocity.u);
    double sum = 0.0;
    int count = 0;
    for (int v = 0; v < n * n; ++v)
      if (interior(v / n, v % n, 1.5, n - 2.5)) {
        sum += u(v, 0) * checker(v);
        ++count;
      }
    return sum / count;
  };
  DualHydroParams params;
  params.hourglass.linear = 20.0;
  hullpoint::initialize_dual_neighbors(Space(), y, params, h);
  hullpoint::DualHydroStepper<Planar2D, Material<IdealGas>, Space> stepper(Space(), y, Material<IdealGas>{IdealGas{}},
                                                                          params);
  const double c = std::sqrt(5.0 / 3.0 * (2.0 / 3.0) * 1.0), l = h / std::sqrt(2.0);
  double before = interior_amplitude();
  REQUIRE(before == Approx(amplitude));
  for (int k = 0; k < 3; ++k) {
    const double dt = stepper.step(y, 100.0);
    INFO("step " << k + 1 << ", dt " << dt);
    // Interior points have four equal neighbours: nu = 20 c / l exactly;
    // points next to the surface are damped harder.
    CHECK(dt <= 2.0 * params.cfl * l / (20.0 * c) * (1.0 + 1e-12));
    const double after = interior_amplitude();
    CHECK(after > 0.0);
    CHECK(after < 0.7 * before);
    before = after;
  }
}

TEMPLATE_LIST_TEST_CASE("dual hydro: planar Noh stays planar with the exact shock speed and plateau", "[hydro]",
                        Backends) {
  using Space = TestType;
  namespace flags = hullpoint::flags;
  hullpoint::noh::Setup setup;
  setup.spacing = 1.0;
  setup.extent = 12.0;
  auto init = hullpoint::noh::initial_state<Planar2D>(Space(), setup);
  {
    auto vu = hullpoint::test::to_host(init.velocity.u);
    for (std::size_t v = 0; v < vu.extent(0); ++v) {
      vu(v, 0) = -1.0;
      vu(v, 1) = 0.0;
    }
    Kokkos::deep_copy(init.velocity.u, vu);
    auto fl = hullpoint::test::to_host(init.stress.flags);
    for (std::size_t s = 0; s < fl.extent(0); ++s) fl(s) &= ~flags::free_surface;
    Kokkos::deep_copy(init.stress.flags, fl);
  }
  DualHydroState<Planar2D, typename Space::memory_space> y;
  y.stress = init.stress;
  y.velocity = init.velocity;
  DualHydroParams params;  // a1 = 0.75, a2 = 4, CFL 0.8 (the paper's Noh settings)
  params.symmetry_planes = flags::symmetry(0) | flags::symmetry(1);
  hullpoint::initialize_dual_neighbors(Space(), y, params, setup.spacing);
  hullpoint::DualHydroStepper<Planar2D, Material<IdealGas>, Space> stepper(Space(), y,
                                                                          Material<IdealGas>{IdealGas{5.0 / 3.0}}, params);
  const double t_end = 3.0;
  while (y.t < t_end) stepper.step(y, t_end);
  const double r_s = t_end / 3.0;  // (E1)

  auto u = hullpoint::test::to_host(y.velocity.u);
  auto sx = hullpoint::test::to_host(y.stress.x);
  auto rho = hullpoint::test::to_host(y.stress.rho);
  // 1-D next to y = 0: no transverse velocity, the rows of stress points alike.
  const int n = 13;      // stress points per row; point (i, k) is i + k n
  const int rows = 3;    // checked rows (velocity points: i + k (n - 1))
  for (int k = 0; k < rows; ++k)
    for (int i = 0; i < n - 1; ++i) {
      INFO("velocity point row " << k << " column " << i);
      CHECK(std::abs(u(i + k * (n - 1), 1)) <= 1e-3);
    }
  for (int k = 1; k < rows; ++k)
    for (int i = 0; i < n; ++i) {
      INFO("stress point row " << k << " column " << i);
      CHECK(rho(i + k * n) == Approx(rho(i)).epsilon(0.01));
      CHECK(sx(i + k * n, 0) == Approx(sx(i, 0)).margin(0.01));
    }
  // Shock: where row 0 crosses rho = 2.5 (halfway between 1 and 4), within
  // half an initial spacing of t/3.
  double x_shock = -1.0;
  for (int i = n - 1; i > 0; --i)
    if (rho(i - 1) >= 2.5 && rho(i) < 2.5) {
      const double f = (rho(i - 1) - 2.5) / (rho(i - 1) - rho(i));
      x_shock = sx(i - 1, 0) + f * (sx(i, 0) - sx(i - 1, 0));
      break;
    }
  CHECK(x_shock == Approx(r_s).margin(0.5 * setup.spacing));
  // Plateau (E2): rho = 4 within 10 % between the wall-heating layer
  // (x < 0.6) and the shock.
  int plateau = 0;
  for (int i = 0; i < n; ++i)
    if (sx(i, 0) > 0.6 && sx(i, 0) < r_s + 0.1) {
      CHECK(rho(i) == Approx(4.0).epsilon(0.1));
      ++plateau;
    }
  CHECK(plateau >= 2);
}
