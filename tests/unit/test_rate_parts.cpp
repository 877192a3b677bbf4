// DualHydroStepper::rate_parts on jittered Noh lattices with noisy
// velocities, a pressure gradient, a deviatoric stress, the viscosity and
// the hourglass damping all acting:
//   - the pressure, deviator, viscosity and hourglass parts sum to du/dt and
//     de/dt of evaluate_rates, with the divergence and the compatible force,
//     in 2-D, rz and 3-D, symmetry planes on;
//   - each part is there (none is zero), and the deviator part vanishes
//     exactly where S = 0;
//   - the call leaves the state and the next rate evaluation as they were.
#include "perturbed_noh_lattice.hpp"

#include <hullpoint/kernels/dual_hydro_step.hpp>
#include <hullpoint/kernels/materials/ideal_gas.hpp>

#include <backends.hpp>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

namespace {

using hullpoint::Axisymmetric2D;
using hullpoint::Cartesian3D;
using hullpoint::Material;
using hullpoint::Planar2D;
using hullpoint::StressForce;
using hullpoint::test::to_host;

template <class Space>
void fill_deviator(const hullpoint::TensorView<typename Space::memory_space>& S, double amplitude) {
  auto h = Kokkos::create_mirror_view(S);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uni(-amplitude, amplitude);
  for (std::size_t s = 0; s < h.extent(0); ++s)
    for (std::size_t k = 0; k < h.extent(1); ++k) h(s, k) = uni(rng);
  Kokkos::deep_copy(S, h);
}

// Largest |value| of a rank-1 or rank-2 View.
template <class View>
double largest(const View& v) {
  auto h = to_host(v);
  double m = 0.0;
  for (std::size_t i = 0; i < h.extent(0); ++i)
    for (std::size_t a = 0; a < h.extent(1); ++a) m = std::max(m, std::abs(h.access(i, a)));
  return m;
}

template <class A, class B>
bool same_bits(const A& a, const B& b) {
  auto ha = to_host(a);
  auto hb = to_host(b);
  for (std::size_t i = 0; i < ha.extent(0); ++i)
    for (std::size_t c = 0; c < ha.extent(1); ++c)
      if (std::memcmp(&ha.access(i, c), &hb.access(i, c), sizeof(double)) != 0) return false;
  return true;
}

template <class Geometry, class Space>
void check_parts(int cells, StressForce force, bool deviator) {
  constexpr int D = Geometry::dim;
  using Mem = typename Space::memory_space;
  using Mat = Material<hullpoint::IdealGas>;
  auto y = hullpoint::test::perturbed_lattice<Geometry, Space>(cells, 0.15, 0.1, true, 5);
  if (deviator) fill_deviator<Space>(y.stress.S, 0.05);
  const auto params = hullpoint::test::test_params<Geometry>(force, true);
  hullpoint::initialize_dual_neighbors(Space(), y, params, 1.0);
  const Mat gas{hullpoint::IdealGas{hullpoint::test::gamma_gas}};
  hullpoint::DualHydroStepper<Geometry, Mat, Space> stepper(Space(), y, gas, params);
  const int n_s = y.stress.size(), n_v = y.velocity.size();
  hullpoint::DualRates<D, Mem> before(n_s, n_v, Geometry::stress_components, "test::before");
  stepper.evaluate_rates(y, before, "test");
  const auto p_before = hullpoint::test::host_copy(y.stress.p);  // to_host would alias a host View

  hullpoint::RateParts<D, Mem> parts;
  stepper.rate_parts(y, parts);
  {  // du/dt at the velocity points
    const auto a = to_host(before.uv);
    const auto ap = to_host(parts.a_pressure), ad = to_host(parts.a_deviator), aq = to_host(parts.a_viscosity),
               ah = to_host(parts.a_hourglass);
    double scale = 0.0, worst = 0.0;
    for (int v = 0; v < n_v; ++v)
      for (int c = 0; c < D; ++c) {
        const double sum = ap(v, c) + ad(v, c) + aq(v, c) + ah(v, c);
        scale = std::max({scale, std::abs(ap(v, c)), std::abs(ad(v, c)), std::abs(aq(v, c)), std::abs(ah(v, c))});
        worst = std::max(worst, std::abs(sum - a(v, c)));
      }
    CHECK(scale > 0.0);
    CHECK(worst <= 1e-12 * scale);
    CHECK(largest(parts.a_pressure) > 1e-3 * scale);
    CHECK(largest(parts.a_viscosity) > 1e-3 * scale);
    CHECK(largest(parts.a_hourglass) > 1e-6 * scale);
    if (deviator) CHECK(largest(parts.a_deviator) > 1e-3 * scale);
    else CHECK(largest(parts.a_deviator) == 0.0);
  }
  {  // de/dt at the stress points
    const auto de = to_host(before.e);
    const auto ep = to_host(parts.de_pressure), ed = to_host(parts.de_deviator), eq = to_host(parts.de_viscosity),
               eh = to_host(parts.de_hourglass);
    double scale = 0.0, worst = 0.0, hourglass_min = 0.0;
    for (int s = 0; s < n_s; ++s) {
      const double sum = ep(s) + ed(s) + eq(s) + eh(s);
      scale = std::max({scale, std::abs(ep(s)), std::abs(ed(s)), std::abs(eq(s)), std::abs(eh(s))});
      worst = std::max(worst, std::abs(sum - de(s)));
      hourglass_min = std::min(hourglass_min, eh(s));
    }
    CHECK(scale > 0.0);
    CHECK(worst <= 1e-12 * scale);
    CHECK(largest(parts.de_pressure) > 1e-3 * scale);
    CHECK(largest(parts.de_viscosity) > 1e-3 * scale);
    CHECK(largest(parts.de_hourglass) > 1e-6 * scale);
    CHECK(hourglass_min >= 0.0);  // the damping only heats
    if (deviator) CHECK(largest(parts.de_deviator) > 1e-3 * scale);
    else CHECK(largest(parts.de_deviator) == 0.0);
  }

  // Nothing of the state moved, and the next evaluation gives the same bits.
  CHECK(same_bits(y.stress.p, p_before));
  hullpoint::DualRates<D, Mem> after(n_s, n_v, Geometry::stress_components, "test::after");
  stepper.evaluate_rates(y, after, "test");
  CHECK(same_bits(before.uv, after.uv));
  CHECK(same_bits(before.S, after.S));
  CHECK(same_bits(before.e, after.e));
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("rate parts: pressure, deviator, viscosity and hourglass sum to du/dt and de/dt",
                        "[hydro][diagnostics]", Backends) {
  using Space = TestType;
  for (const StressForce force : {StressForce::divergence, StressForce::compatible}) {
    for (const bool deviator : {false, true}) {
      INFO("compatible force: " << (force == StressForce::compatible) << ", deviator: " << deviator);
      check_parts<Planar2D, Space>(8, force, deviator);
      check_parts<Axisymmetric2D, Space>(8, force, deviator);
      check_parts<Cartesian3D, Space>(4, force, deviator);
    }
  }
}
