// Noh figures of merit on synthetic profiles: the exact solution sampled on
// the paper's lattice gives zero density error, the exact plateau and the
// exact shock radius within one spacing, overall and along each ray; known
// perturbations give known errors; stray points and a wall-heating dip do
// not move the shock; mass and energy of the initial state are closed forms.
#include <hullpoint/kernels/problems/dual_totals.hpp>
#include <hullpoint/kernels/problems/noh_exact.hpp>
#include <hullpoint/kernels/problems/noh_metrics.hpp>
#include <hullpoint/kernels/problems/noh_setup.hpp>

#include <catch2/catch.hpp>

#include <cmath>

namespace noh = hullpoint::noh;

namespace {

// Stress-point lattice of [0, extent]^dim at `spacing`, with the exact
// state at time t (volumes: the lattice's, uniform here).
noh::Profile exact_profile(int dim, double spacing, double extent, const noh::Exact& ex, double t) {
  noh::Profile p;
  p.dim = dim;
  const int n = static_cast<int>(std::lround(extent / spacing)) + 1;
  const int total = dim == 3 ? n * n * n : n * n;
  for (int q = 0; q < total; ++q) {
    const int idx[3] = {q % n, (q / n) % n, q / (n * n)};
    double r2 = 0.0;
    for (int a = 0; a < dim; ++a) {
      p.x.push_back(idx[a] * spacing);
      r2 += idx[a] * spacing * idx[a] * spacing;
    }
    const double R = std::sqrt(r2);
    p.radius.push_back(R);
    p.density.push_back(ex.density(R, t));
    p.pressure.push_back(ex.pressure(R, t));
    p.energy.push_back(ex.energy(R, t));
    p.velocity.push_back(ex.velocity(R, t));
  }
  return p;
}

}  // namespace

TEST_CASE("an exact Noh profile has no density error and the exact shock", "[noh][metrics]") {
  const double t = 60.0, h = 2.0;
  for (int k : {2, 3}) {
    const noh::Exact ex{k, 5.0 / 3.0, 1.0, 1.0};
    const auto p = exact_profile(2, h, 100.0, ex, t);
    INFO("k = " << k);
    const double threshold = noh::shock_threshold(ex);
    CHECK(threshold == Approx(k == 3 ? 40.0 : 10.0).epsilon(1e-14));  // (64 + 16) / 2, (16 + 4) / 2
    const double rs = noh::shock_radius(p, ex);
    CHECK(std::abs(rs - 20.0) <= h);
    CHECK(std::abs(rs - ex.shock_radius(t)) <= 0.5 * h);  // in fact the midpoint of the gap around 20
    const auto rays = noh::shock_radius_rays(p, threshold, 0.5 * h, noh::axis_names<hullpoint::Axisymmetric2D>());
    REQUIRE(rays.size() == 3);
    CHECK(rays[0].name == "r");
    CHECK(rays[1].name == "z");
    CHECK(rays[2].name == "diagonal");
    for (const auto& ray : rays) {
      INFO(ray.name);
      CHECK(ray.points == 51);  // the lattice points on the ray, no others
      CHECK(std::abs(ray.radius - 20.0) <= h);
    }
    // On the axis the crossing is the midpoint of the last shocked lattice
    // point and the next one (20 itself falls on either side by round-off in
    // r_s = (gamma - 1) t / 2).
    double last_in = 0.0;
    while (ex.shocked(last_in + h, t)) last_in += h;
    CHECK(rays[0].radius == Approx(last_in + 0.5 * h).epsilon(1e-14));

    const auto plateau = noh::plateau_density(p, ex, t);
    CHECK(plateau.mean == Approx(std::pow(4.0, k)).epsilon(1e-14));
    CHECK(plateau.exact == Approx(std::pow(4.0, k)).epsilon(1e-14));
    CHECK(plateau.points > 20);
    const auto err = noh::density_errors(p, ex, t);
    CHECK(err.l1 == 0.0);
    CHECK(err.l2 == 0.0);
    CHECK(err.linf == 0.0);
    CHECK(err.points > 100);
  }
}

TEST_CASE("known perturbations give known density errors", "[noh][metrics]") {
  const double t = 60.0;
  const noh::Exact ex{3, 5.0 / 3.0, 1.0, 1.0};
  auto p = exact_profile(2, 2.0, 100.0, ex, t);
  SECTION("a constant offset") {
    for (auto& rho : p.density) rho += 0.5;
    const auto err = noh::density_errors(p, ex, t);
    CHECK(err.l1 == Approx(0.5).epsilon(1e-12));
    CHECK(err.l2 == Approx(0.5).epsilon(1e-12));
    CHECK(err.linf == Approx(0.5).epsilon(1e-12));
  }
  SECTION("one outlier, uniform and volume weights") {
    const auto clean = noh::density_errors(p, ex, t);
    const int n = clean.points;
    std::size_t at = 0;
    while (!(p.radius[at] > 10.0 && p.radius[at] < 11.0)) ++at;
    p.density[at] += 10.0;
    auto err = noh::density_errors(p, ex, t);
    CHECK(err.points == n);
    CHECK(err.linf == Approx(10.0).epsilon(1e-12));
    CHECK(err.l1 == Approx(10.0 / n).epsilon(1e-12));
    CHECK(err.l2 == Approx(10.0 / std::sqrt(static_cast<double>(n))).epsilon(1e-12));
    // Volume weights: the outlier weighs 3 where the others weigh 1.
    p.volume.assign(p.size(), 1.0);
    p.volume[at] = 3.0;
    err = noh::density_errors(p, ex, t);
    CHECK(err.l1 == Approx(30.0 / (n + 2)).epsilon(1e-12));
  }
  SECTION("only R < 1.5 r_s counts") {
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.radius[i] >= 1.5 * ex.shock_radius(t)) p.density[i] = 1e6;
    const auto err = noh::density_errors(p, ex, t);
    CHECK(err.linf == 0.0);
  }
}

TEST_CASE("the shock radius resists stray points and the wall-heating dip", "[noh][metrics]") {
  const double t = 60.0, h = 2.0;
  const noh::Exact ex{3, 5.0 / 3.0, 1.0, 1.0};
  auto p = exact_profile(2, h, 100.0, ex, t);
  const double clean = noh::shock_radius(p, ex);
  // A dip at the origin (densities ~ 30 < 40 for R < 4) and one high point far out.
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.radius[i] < 4.0) p.density[i] = 30.0;
  std::size_t far = 0;
  while (!(p.radius[far] > 40.0)) ++far;
  p.density[far] = 64.0;
  CHECK(noh::shock_radius(p, ex) == Approx(clean).epsilon(1e-14));
  // A smeared shock: a linear ramp from 64 at 18 to 16 at 22 crosses 40 at 20.
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double R = p.radius[i];
    p.density[i] = R < 18.0 ? 64.0 : R > 22.0 ? ex.density(R, t) : 64.0 - 12.0 * (R - 18.0);
  }
  CHECK(std::abs(noh::shock_radius(p, ex) - 20.0) <= h);
  // Before any shock (all at rho0) the radius is 0; empty profiles give NaN.
  auto t0 = exact_profile(2, h, 100.0, ex, 0.0);
  CHECK(noh::shock_radius(t0, ex) == 0.0);
  CHECK(std::isnan(noh::shock_radius(std::vector<double>{}, std::vector<double>{}, 40.0)));
}

TEST_CASE("shock rays in 3D and a profile built from the initial state", "[noh][metrics]") {
  const noh::Exact ex{3, 5.0 / 3.0, 1.0, 1.0};
  const auto p = exact_profile(3, 2.0, 30.0, ex, 30.0);  // shock at 10
  const auto rays = noh::shock_radius_rays(p, noh::shock_threshold(ex), 1.0, noh::axis_names<hullpoint::Cartesian3D>());
  REQUIRE(rays.size() == 4);
  CHECK(rays[3].name == "diagonal");
  CHECK(rays[3].direction[0] == Approx(1.0 / std::sqrt(3.0)).epsilon(1e-15));
  for (const auto& ray : rays) {
    INFO(ray.name);
    CHECK(ray.points == 16);
    CHECK(std::abs(ray.radius - 10.0) <= 2.0);
  }

  hullpoint::noh::Setup setup;  // the paper's rz lattice
  const auto state = noh::initial_state<hullpoint::Axisymmetric2D>(Kokkos::DefaultHostExecutionSpace(), setup);
  const auto prof = noh::make_profile(state.stress);
  REQUIRE(prof.size() == 51u * 51u);
  CHECK(prof.dim == 2);
  CHECK(prof.radius[1] == 2.0);
  CHECK(prof.velocity[0] == 0.0);  // the origin is at rest
  for (std::size_t i = 1; i < prof.size(); ++i) CHECK(prof.velocity[i] == Approx(-1.0).epsilon(1e-14));
  for (std::size_t i = 0; i < prof.size(); ++i) CHECK(prof.density[i] == 1.0);
  CHECK(std::isnan(noh::density_errors(prof, ex, 0.0).l1));  // no shock yet: R < 1.5 r_s = 0 is empty

  // M = rho0 pi L^3 on both sets; all of the energy is kinetic, M u0^2 / 2.
  const double M = 3.14159265358979323846 * 1e6;
  CHECK(hullpoint::total_mass(state.stress) == Approx(M).epsilon(1e-12));
  CHECK(hullpoint::total_energy(state.stress, state.velocity) == Approx(0.5 * M).epsilon(1e-12));
  // Two points with known sums: masses 1 and 2, e 0.5 and 0.25, u (1, 0) and (0, 2).
  hullpoint::StressPoints<2, Kokkos::HostSpace> sp(2, 3);
  hullpoint::VelocityPoints<2, Kokkos::HostSpace> vp(2);
  sp.mass(0) = vp.mass(0) = 1.0;
  sp.mass(1) = vp.mass(1) = 2.0;
  sp.e(0) = 0.5;
  sp.e(1) = 0.25;
  vp.u(0, 0) = 1.0;
  vp.u(1, 1) = 2.0;
  CHECK(hullpoint::total_mass(sp) == 3.0);
  CHECK(hullpoint::internal_energy(sp) == 1.0);
  CHECK(hullpoint::kinetic_energy(vp) == 0.5 + 4.0);
}
