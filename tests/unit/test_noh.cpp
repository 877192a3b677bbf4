// The Noh problem's library pieces on every backend: the exact solution
// (METHOD.md 8.2, E1-E3) and the ideal-gas EOS (G10) evaluated inside a
// kernel, and the initial dual lattice of the three geometries (counts,
// positions, inflow, flags, volumes that fill the domain exactly).
#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/particle_flags.hpp>
#include <hullpoint/kernels/materials/ideal_gas.hpp>
#include <hullpoint/kernels/problems/noh_exact.hpp>
#include <hullpoint/kernels/problems/noh_setup.hpp>

#include <backends.hpp>
#include <catch2/catch.hpp>

#include <cmath>

namespace {

struct Probe {
  int k;
  double gamma, R, t;
};

constexpr int n_out = 8;  // values per probe

// Evaluates the exact solution and the EOS in a kernel on Space.
template <class Space>
std::vector<double> on_device(const std::vector<Probe>& probes) {
  auto in = hullpoint::test::to_device<Space>(probes, "hullpoint::test::probes");
  Kokkos::View<double**, Kokkos::LayoutLeft, typename Space::memory_space> out("hullpoint::test::noh_out", probes.size(), n_out);
  Kokkos::parallel_for(
      "hullpoint::test::noh_exact", Kokkos::RangePolicy<Space>(0, static_cast<int>(probes.size())), KOKKOS_LAMBDA(int i) {
        const hullpoint::noh::Exact ex{in(i).k, in(i).gamma, 1.0, 1.0};
        const hullpoint::IdealGas gas{in(i).gamma};
        const double R = in(i).R, t = in(i).t;
        out(i, 0) = ex.density(R, t);
        out(i, 1) = ex.pressure(R, t);
        out(i, 2) = ex.energy(R, t);
        out(i, 3) = ex.velocity(R, t);
        out(i, 4) = ex.shock_radius(t);
        out(i, 5) = gas.pressure(ex.density(R, t), ex.energy(R, t));  // must equal the exact pressure
        out(i, 6) = gas.sound_speed(ex.density(R, t), ex.energy(R, t));
        out(i, 7) = ex.pre_shock_density();
      });
  auto h = hullpoint::test::to_host(out);
  std::vector<double> v;
  for (std::size_t i = 0; i < probes.size(); ++i)
    for (int c = 0; c < n_out; ++c) v.push_back(h(i, c));
  return v;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("Noh exact solution E1-E3 and the ideal gas on the device", "[noh][exact]", Backends) {
  using Space = TestType;
  const double g = 5.0 / 3.0;
  std::vector<Probe> probes;
  for (int k = 1; k <= 3; ++k) {
    probes.push_back({k, g, 10.0, 60.0});   // behind the shock at 20
    probes.push_back({k, g, 0.0, 60.0});    // the origin
    probes.push_back({k, g, 30.0, 60.0});   // ahead
    probes.push_back({k, g, 20.5, 60.0});   // just ahead of the shock
    probes.push_back({k, 1.4, 5.0, 60.0});  // gamma 1.4: shock at 12, compression 6
    probes.push_back({k, g, 50.0, 0.0});    // t = 0
  }
  const auto v = on_device<Space>(probes);
  const auto at = [&](std::size_t probe, int c) { return v[probe * n_out + c]; };
  const double tol = 1e-14;
  for (int k = 1; k <= 3; ++k) {
    INFO("k = " << k);
    const std::size_t b = 6 * static_cast<std::size_t>(k - 1);
    const double plateau = std::pow(4.0, k);  // 4, 16, 64
    // Behind the shock (E2): rho0 4^k, p = 4^k / 3, e = 1/2, u = 0; r_s = t/3 (E1).
    CHECK(at(b, 0) == Approx(plateau).epsilon(tol));
    CHECK(at(b, 1) == Approx(plateau / 3.0).epsilon(tol));
    CHECK(at(b, 2) == 0.5);
    CHECK(at(b, 3) == 0.0);
    CHECK(at(b, 4) == Approx(20.0).epsilon(tol));
    CHECK(at(b, 5) == Approx(at(b, 1)).epsilon(tol));            // (G10) p = (gamma - 1) rho e
    CHECK(at(b, 6) == Approx(std::sqrt(g * (g - 1) * 0.5)).epsilon(tol));  // c^2 = gamma (gamma - 1) e
    CHECK(at(b, 6) == Approx(std::sqrt(g * at(b, 1) / at(b, 0))).epsilon(tol));  // = gamma p / rho
    CHECK(at(b, 7) == Approx(std::pow(4.0, k - 1)).epsilon(tol));  // 1, 4, 16
    CHECK(at(b + 1, 0) == Approx(plateau).epsilon(tol));
    // Ahead (E3): rho0 (1 + t/R)^(k-1), u = -1, e = p = c = 0.
    CHECK(at(b + 2, 0) == Approx(std::pow(1.0 + 60.0 / 30.0, k - 1)).epsilon(tol));
    CHECK(at(b + 2, 1) == 0.0);
    CHECK(at(b + 2, 2) == 0.0);
    CHECK(at(b + 2, 3) == -1.0);
    CHECK(at(b + 2, 6) == 0.0);
    CHECK(at(b + 3, 0) == Approx(std::pow(1.0 + 60.0 / 20.5, k - 1)).epsilon(tol));  // -> 1, 4, 16 at the shock
    CHECK(at(b + 3, 3) == -1.0);
    // gamma = 1.4: r_s = 0.2 t, rho = 6^k, p = 0.2 * 6^k.
    CHECK(at(b + 4, 4) == Approx(12.0).epsilon(tol));
    CHECK(at(b + 4, 0) == Approx(std::pow(6.0, k)).epsilon(tol));
    CHECK(at(b + 4, 1) == Approx(0.2 * std::pow(6.0, k)).epsilon(tol));
    // t = 0: the undisturbed inflow.
    CHECK(at(b + 5, 0) == 1.0);
    CHECK(at(b + 5, 3) == -1.0);
  }
  CHECK(hullpoint::noh::symmetry_factor<hullpoint::Axisymmetric2D>() == 3);
  CHECK(hullpoint::noh::symmetry_factor<hullpoint::Planar2D>() == 2);
  CHECK(hullpoint::noh::symmetry_factor<hullpoint::Cartesian3D>() == 3);
  // Cold gas and round-off below e = 0 have c = 0, not NaN.
  CHECK(hullpoint::IdealGas{g}.sound_speed(1.0, -1e-300) == 0.0);
}

namespace {

template <class Geometry, class Space>
void check_lattice(const hullpoint::noh::Setup& setup) {
  constexpr int D = Geometry::dim;
  const auto state = hullpoint::noh::initial_state<Geometry>(Space(), setup);
  const int N = hullpoint::noh::lattice_cells(setup);
  const int ns = D == 3 ? (N + 1) * (N + 1) * (N + 1) : (N + 1) * (N + 1);
  const int nv = D == 3 ? N * N * N : N * N;
  REQUIRE(state.stress.size() == ns);
  REQUIRE(state.velocity.size() == nv);
  REQUIRE(static_cast<int>(state.stress.S.extent(1)) == Geometry::stress_components);

  auto sx = hullpoint::test::to_host(state.stress.x);
  auto su = hullpoint::test::to_host(state.stress.u);
  auto srho = hullpoint::test::to_host(state.stress.rho);
  auto se = hullpoint::test::to_host(state.stress.e);
  auto sp = hullpoint::test::to_host(state.stress.p);
  auto sc = hullpoint::test::to_host(state.stress.c);
  auto svol = hullpoint::test::to_host(state.stress.volume);
  auto smass = hullpoint::test::to_host(state.stress.mass);
  auto sflags = hullpoint::test::to_host(state.stress.flags);
  auto vx = hullpoint::test::to_host(state.velocity.x);
  auto vu = hullpoint::test::to_host(state.velocity.u);
  auto vmass = hullpoint::test::to_host(state.velocity.mass);
  auto vflags = hullpoint::test::to_host(state.velocity.flags);

  const double h = setup.spacing, L = setup.extent;
  const double pi = 3.14159265358979323846;
  const double domain = Geometry::axisymmetric ? pi * L * L * L : std::pow(L, D);  // rz: int 2 pi r dr dz
  double vol_s = 0.0, mass_v = 0.0;
  int on_plane[3] = {0, 0, 0}, on_face = 0;
  for (int p = 0; p < ns; ++p) {
    int idx[3] = {p % (N + 1), (p / (N + 1)) % (N + 1), p / ((N + 1) * (N + 1))};
    double r2 = 0.0, u2 = 0.0, ux = 0.0;
    std::uint32_t want = hullpoint::flags::none;
    for (int a = 0; a < D; ++a) {
      CHECK(sx(p, a) == Approx(idx[a] * h).epsilon(1e-15));  // nodes (i, k[, l]) * spacing
      r2 += sx(p, a) * sx(p, a);
      u2 += su(p, a) * su(p, a);
      ux += su(p, a) * sx(p, a);
      if (idx[a] == 0) {
        want |= hullpoint::flags::boundary | hullpoint::flags::symmetry(a);
        ++on_plane[a];
      }
      if (idx[a] == N) want |= hullpoint::flags::boundary | hullpoint::flags::free_surface;
    }
    on_face += (want & hullpoint::flags::free_surface) != 0;
    CHECK(sflags(p) == want);
    if (r2 > 0) {
      CHECK(std::sqrt(u2) == Approx(setup.inflow_speed).epsilon(1e-14));
      CHECK(ux == Approx(-setup.inflow_speed * std::sqrt(r2)).epsilon(1e-14));  // radially inward
    } else {
      CHECK(u2 == 0.0);
    }
    CHECK(srho(p) == setup.rho0);
    CHECK(se(p) == 0.0);
    CHECK(sp(p) == 0.0);
    CHECK(sc(p) == 0.0);
    CHECK(svol(p) > 0.0);  // the axis points too (rz)
    CHECK(smass(p) == Approx(setup.rho0 * svol(p)).epsilon(1e-15));
    vol_s += svol(p);
  }
  for (int a = 0; a < D; ++a) CHECK(on_plane[a] == ns / (N + 1));
  CHECK(on_face == ns - (D == 3 ? N * N * N : N * N));
  for (int p = 0; p < nv; ++p) {
    int idx[3] = {p % N, (p / N) % N, p / (N * N)};
    double r2 = 0.0, u2 = 0.0;
    for (int a = 0; a < D; ++a) {
      CHECK(vx(p, a) == Approx((idx[a] + 0.5) * h).epsilon(1e-15));  // cell centres
      r2 += vx(p, a) * vx(p, a);
      u2 += vu(p, a) * vu(p, a);
    }
    CHECK(std::sqrt(u2) == Approx(setup.inflow_speed).epsilon(1e-14));
    CHECK(vflags(p) == hullpoint::flags::none);
    double cell = std::pow(h, D);
    if (Geometry::axisymmetric) cell = pi * ((idx[0] + 1) * (idx[0] + 1) - idx[0] * idx[0]) * h * h * h;
    CHECK(vmass(p) == Approx(setup.rho0 * cell).epsilon(1e-13));
    mass_v += vmass(p);
  }
  // Both sets fill the domain exactly.
  CHECK(vol_s == Approx(domain).epsilon(1e-12));
  CHECK(mass_v == Approx(setup.rho0 * domain).epsilon(1e-12));
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("Noh initial lattice: the paper's rz case", "[noh][setup]", Backends) {
  hullpoint::noh::Setup setup;  // 2 cm spacing, 100 cm quadrant, rho0 1, inflow 1
  REQUIRE(hullpoint::noh::stress_point_count<hullpoint::Axisymmetric2D>(setup) == 51 * 51);
  REQUIRE(hullpoint::noh::velocity_point_count<hullpoint::Axisymmetric2D>(setup) == 50 * 50);
  check_lattice<hullpoint::Axisymmetric2D, TestType>(setup);
}

TEMPLATE_LIST_TEST_CASE("Noh initial lattice: planar quadrant and 3D octant", "[noh][setup]", Backends) {
  hullpoint::noh::Setup setup;
  setup.rho0 = 2.5;
  setup.inflow_speed = 0.5;
  check_lattice<hullpoint::Planar2D, TestType>(setup);
  setup.spacing = 5.0;
  setup.extent = 50.0;
  check_lattice<hullpoint::Cartesian3D, TestType>(setup);
}

TEMPLATE_LIST_TEST_CASE("Noh setup refuses a domain that is not whole cells", "[noh][setup]", Backends) {
  hullpoint::noh::Setup setup;
  setup.extent = 99.0;
  CHECK_THROWS_WITH(hullpoint::noh::initial_state<hullpoint::Planar2D>(TestType(), setup),
                    Catch::Contains("must be a whole number of cells"));
  setup.extent = 2.0;
  CHECK_THROWS_WITH(hullpoint::noh::lattice_cells(setup), Catch::Contains(">= 2"));
  setup.extent = 20.0;
  setup.spacing = 0.001;  // 20001^2 stress points: more than 2^31 / 64, where the int count used to wrap
  CHECK_THROWS_WITH(hullpoint::noh::initial_state<hullpoint::Planar2D>(TestType(), setup),
                    Catch::Contains("the stress points would be 4e+08, more than the 33554432 allowed"));
  setup.spacing = 2.0;
  setup.extent = 100.0;
  setup.gamma = 1.0;
  CHECK_THROWS_WITH(hullpoint::noh::initial_state<hullpoint::Planar2D>(TestType(), setup), Catch::Contains("gamma > 1"));
}
