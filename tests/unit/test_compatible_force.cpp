// The compatible stress force (StressForce::compatible,
// detail/compatible_stress_force.hpp) on jittered Noh lattices with random
// velocities and a varying pressure, viscosity and hourglass damping on:
//   - the work done on the velocity points equals minus the stress points'
//     heating to round-off, in 2-D, rz (axis, hoop terms) and 3-D, with the
//     symmetry planes' mirror images (the divergence scheme misses it by far);
//   - without symmetry planes the forces carry no net momentum and, in 2-D
//     with full-rank fits, no moment;
//   - on the regular lattice with a linear pressure it gives the interior
//     velocity points -grad p / rho, as the divergence scheme does.
#include "perturbed_noh_lattice.hpp"

#include <hullpoint/kernels/dual_hydro_step.hpp>
#include <hullpoint/kernels/materials/ideal_gas.hpp>
#include <hullpoint/kernels/problems/noh_setup.hpp>

#include <backends.hpp>
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

namespace {

using hullpoint::Axisymmetric2D;
using hullpoint::Cartesian3D;
using hullpoint::DualHydroParams;
using hullpoint::DualHydroState;
using hullpoint::IdealGas;
using hullpoint::Material;
using hullpoint::Planar2D;
using hullpoint::StressForce;

using hullpoint::test::gamma_gas;
using hullpoint::test::perturbed_lattice;
using hullpoint::test::test_params;

template <class Geometry, class Space>
hullpoint::DualRates<Geometry::dim, typename Space::memory_space> rates_of(
    DualHydroState<Geometry, typename Space::memory_space>& y, const DualHydroParams& params) {
  using Mat = Material<IdealGas>;
  hullpoint::initialize_dual_neighbors(Space(), y, params, 1.0);
  hullpoint::DualHydroStepper<Geometry, Mat, Space> stepper(Space(), y, Mat{IdealGas{gamma_gas}}, params);
  hullpoint::DualRates<Geometry::dim, typename Space::memory_space> r(
      y.stress.size(), y.velocity.size(), Geometry::stress_components, "hullpoint::test");
  stepper.evaluate_rates(y, r, "test");
  return r;
}

// Kinetic plus internal energy rate, and the sum of the magnitudes of its terms.
struct PowerBalance {
  double net = 0.0, scale = 0.0;
};

template <class Geometry, class Space>
PowerBalance power_balance(const DualHydroState<Geometry, typename Space::memory_space>& y,
                           const hullpoint::DualRates<Geometry::dim, typename Space::memory_space>& r) {
  constexpr int D = Geometry::dim;
  auto mv = hullpoint::test::to_host(y.velocity.mass);
  auto u = hullpoint::test::to_host(y.velocity.u);
  auto a = hullpoint::test::to_host(r.uv);
  auto ms = hullpoint::test::to_host(y.stress.mass);
  auto de = hullpoint::test::to_host(r.e);
  PowerBalance b;
  for (std::size_t v = 0; v < mv.extent(0); ++v)
    for (int c = 0; c < D; ++c) {
      b.net += mv(v) * u(v, c) * a(v, c);
      b.scale += std::abs(mv(v) * u(v, c) * a(v, c));
    }
  for (std::size_t s = 0; s < ms.extent(0); ++s) {
    b.net += ms(s) * de(s);
    b.scale += std::abs(ms(s) * de(s));
  }
  return b;
}

template <class Geometry, class Space>
void check_energy(int cells) {
  auto y = perturbed_lattice<Geometry, Space>(cells, 0.15, 0.1, true, 7);
  const auto r = rates_of<Geometry, Space>(y, test_params<Geometry>(StressForce::compatible, true));
  const auto b = power_balance<Geometry, Space>(y, r);
  CHECK(b.scale > 1.0);
  CHECK(std::abs(b.net) <= 1e-12 * b.scale);
  // The paper's divergence scheme on the same state: not conservative.
  auto y2 = perturbed_lattice<Geometry, Space>(cells, 0.15, 0.1, true, 7);
  const auto r2 = rates_of<Geometry, Space>(y2, test_params<Geometry>(StressForce::divergence, true));
  const auto b2 = power_balance<Geometry, Space>(y2, r2);
  CHECK(std::abs(b2.net) > 1e-4 * b2.scale);
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("compatible force: work equals heat (2-D, rz, 3-D, symmetry planes)", "[hydro][compatible]",
                        Backends) {
  using Space = TestType;
  SECTION("Planar2D") { check_energy<Planar2D, Space>(8); }
  SECTION("Axisymmetric2D") { check_energy<Axisymmetric2D, Space>(8); }
  SECTION("Cartesian3D") { check_energy<Cartesian3D, Space>(4); }
}

TEMPLATE_LIST_TEST_CASE("compatible force: a free block's forces carry no momentum nor moment", "[hydro][compatible]",
                        Backends) {
  using Space = TestType;
  {
    auto y = perturbed_lattice<Planar2D, Space>(8, 0.15, 0.1, false, 11);
    // The moment vanishes where every fit reproduces linear fields: the
    // corner of a free block alone has a single velocity neighbour, so its
    // surface points get affine fits.
    auto params = test_params<Planar2D>(StressForce::compatible, false);
    params.free_surface_affine = true;
    const auto r = rates_of<Planar2D, Space>(y, params);
    auto mv = hullpoint::test::to_host(y.velocity.mass);
    auto x = hullpoint::test::to_host(y.velocity.x);
    auto a = hullpoint::test::to_host(r.uv);
    double P[2] = {0.0, 0.0}, M = 0.0, scale = 0.0, mscale = 0.0;
    for (std::size_t v = 0; v < mv.extent(0); ++v) {
      for (int c = 0; c < 2; ++c) {
        P[c] += mv(v) * a(v, c);
        scale += std::abs(mv(v) * a(v, c));
      }
      M += mv(v) * (x(v, 0) * a(v, 1) - x(v, 1) * a(v, 0));
      mscale += std::abs(mv(v) * x(v, 0) * a(v, 1)) + std::abs(mv(v) * x(v, 1) * a(v, 0));
    }
    CHECK(scale > 1.0);
    for (int c = 0; c < 2; ++c) CHECK(std::abs(P[c]) <= 1e-12 * scale);
    CHECK(std::abs(M) <= 1e-12 * mscale);
  }
  {
    auto y = perturbed_lattice<Cartesian3D, Space>(4, 0.15, 0.1, false, 13);
    const auto r = rates_of<Cartesian3D, Space>(y, test_params<Cartesian3D>(StressForce::compatible, false));
    auto mv = hullpoint::test::to_host(y.velocity.mass);
    auto a = hullpoint::test::to_host(r.uv);
    double P[3] = {0.0, 0.0, 0.0}, scale = 0.0;
    for (std::size_t v = 0; v < mv.extent(0); ++v)
      for (int c = 0; c < 3; ++c) {
        P[c] += mv(v) * a(v, c);
        scale += std::abs(mv(v) * a(v, c));
      }
    CHECK(scale > 1.0);
    for (int c = 0; c < 3; ++c) CHECK(std::abs(P[c]) <= 1e-12 * scale);
  }
}

TEMPLATE_LIST_TEST_CASE("compatible force: a linear pressure on the regular lattice gives -grad p / rho",
                        "[hydro][compatible]", Backends) {
  using Space = TestType;
  constexpr int cells = 10;
  // At rest (no Q, no hourglass force), e = 0.5 + 0.3 x / cells: p = (gamma - 1) rho e.
  const double dpdx = (gamma_gas - 1.0) * 1.0 * 0.3 / cells;
  for (const StressForce force : {StressForce::compatible, StressForce::divergence}) {
    auto y = perturbed_lattice<Planar2D, Space>(cells, 0.0, 0.0, false, 1);
    Kokkos::deep_copy(y.velocity.u, 0.0);
    const auto r = rates_of<Planar2D, Space>(y, test_params<Planar2D>(force, false));
    auto x = hullpoint::test::to_host(y.velocity.x);
    auto a = hullpoint::test::to_host(r.uv);
    int checked = 0;
    for (std::size_t v = 0; v < x.extent(0); ++v) {
      if (!(x(v, 0) > 2.0 && x(v, 0) < cells - 2.0 && x(v, 1) > 2.0 && x(v, 1) < cells - 2.0)) continue;
      ++checked;
      CHECK(a(v, 0) == Approx(-dpdx).epsilon(1e-12));
      CHECK(a(v, 1) == Approx(0.0).margin(1e-14));
    }
    CHECK(checked == 6 * 6);
  }
}
