// The checks that stop a bad run (detail/state_checks.hpp) and what a failed
// step leaves: a point beyond a symmetry plane is named with its coordinate
// (rounding-size excursions and planes not in the set pass), the limiting
// point of a time step is the smallest index among equal limits, and a step
// that falls below dt_floor names its stress point and leaves the last good
// state whole: fields, p and c bit for bit, and the neighbour lists it
// ended with (the restart file holds them).
#include <hullpoint/kernels/detail/state_checks.hpp>
#include <hullpoint/kernels/dual_hydro_step.hpp>
#include <hullpoint/kernels/materials/ideal_gas.hpp>
#include <hullpoint/kernels/problems/noh_setup.hpp>

#include <backends.hpp>
#include <catch2/catch.hpp>

#include <functional>
#include <string>
#include <vector>

namespace {

using hullpoint::DualHydroState;
using hullpoint::Planar2D;
namespace flags = hullpoint::flags;

// 3 stress and 4 velocity points of a 2-D state, positions only; extent 10.
template <class Space>
DualHydroState<Planar2D, typename Space::memory_space> points(const std::vector<double>& sx,
                                                             const std::vector<double>& vx) {
  using Mem = typename Space::memory_space;
  DualHydroState<Planar2D, Mem> y;
  y.stress = hullpoint::make_stress_points<Planar2D, Mem>(3);
  y.velocity = hullpoint::VelocityPoints<2, Mem>(4);
  Kokkos::deep_copy(y.stress.x, hullpoint::test::to_device_2d<Space>(sx, 3, 2));
  Kokkos::deep_copy(y.velocity.x, hullpoint::test::to_device_2d<Space>(vx, 4, 2));
  return y;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const hullpoint::Error& e) {
    return e.what();
  }
  return "";
}

// Per-point limits from a View, as ViscousTimeStepKernel lowers dt.
template <class View>
struct ViewLimit {
  View lim;
  KOKKOS_INLINE_FUNCTION void operator()(int i, double& dt) const {
    if (lim(i) < dt) dt = lim(i);
  }
};

}  // namespace

TEMPLATE_LIST_TEST_CASE("state checks: a point beyond a symmetry plane is named", "[state]", Backends) {
  using Space = TestType;
  const std::uint32_t both = flags::symmetry(0) | flags::symmetry(1);
  const std::vector<double> sx = {0.0, 0.0, 10.0, 0.0, 0.0, 10.0};  // two on the plane x_0 = 0, one on both
  // Inside, on a plane, and 1e-12 beyond one (rounding: the tolerance is 1e-9 x extent 10).
  auto good = points<Space>(sx, {0.5, 0.5, 9.5, 0.5, 0.0, 3.0, -1e-12, 2.0});
  CHECK(message_of([&] { hullpoint::detail::require_inside_domain(Space(), good, both, "step 3"); }).empty());

  // Velocity points 1 and 2 beyond y = 0: the first is named, with its coordinate.
  auto bad = points<Space>(sx, {0.5, 0.5, 9.5, -0.0123, 1.0, -0.5, 2.0, 2.0});
  CHECK(message_of([&] { hullpoint::detail::require_inside_domain(Space(), bad, both, "step 12 (t = 1.5 us)"); }) ==
        "hullpoint: step 12 (t = 1.5 us): velocity point 1: position x_1 = -0.0123 left the domain through the "
        "symmetry plane x_1 = 0");
  // y = 0 is not a plane of this set: nothing left the domain.
  CHECK(message_of([&] {
          hullpoint::detail::require_inside_domain(Space(), bad, flags::symmetry(0), "step 12");
        }).empty());
  CHECK(message_of([&] { hullpoint::detail::require_inside_domain(Space(), bad, flags::none, "step 12"); }).empty());

  // A stress point beyond x = 0, by more than the tolerance (1e-8).
  auto stress = points<Space>({0.0, 1.0, -2e-8, 4.0, 10.0, 10.0}, {0.5, 0.5, 9.5, 0.5, 0.5, 9.5, 9.5, 9.5});
  CHECK(message_of([&] { hullpoint::detail::require_inside_domain(Space(), stress, both, "step 2"); }) ==
        "hullpoint: step 2: stress point 1: position x_0 = -2e-08 left the domain through the symmetry plane x_0 = 0");
}

TEMPLATE_LIST_TEST_CASE("state checks: the limiting point is the smallest index of the least limit", "[state]",
                        Backends) {
  using Space = TestType;
  const double none = hullpoint::unlimited_time_step;
  auto lim = hullpoint::test::to_device<Space>(std::vector<double>{5.0, 2.0, none, 2.0, 7.0});
  using Limit = ViewLimit<decltype(lim)>;
  CHECK(hullpoint::detail::smallest_limit_point(Space(), 5, Limit{lim}, none) == 1);
  auto one = hullpoint::test::to_device<Space>(std::vector<double>{none, none, none, 0.5});
  CHECK(hullpoint::detail::smallest_limit_point(Space(), 4, ViewLimit<decltype(one)>{one}, none) == 3);
}

TEMPLATE_LIST_TEST_CASE("state checks: a step below dt_floor names its stress point and keeps the last good state",
                        "[state]", Backends) {
  using Space = TestType;
  using Gas = hullpoint::Material<hullpoint::IdealGas>;
  hullpoint::noh::Setup setup;
  setup.spacing = 1.0;
  setup.extent = 6.0;
  auto init = hullpoint::noh::initial_state<Planar2D>(Space(), setup);
  DualHydroState<Planar2D, typename Space::memory_space> y;
  y.stress = init.stress;
  y.velocity = init.velocity;
  hullpoint::DualHydroParams params;
  params.symmetry_planes = flags::symmetry(0) | flags::symmetry(1);
  hullpoint::initialize_dual_neighbors(Space(), y, params, setup.spacing);
  hullpoint::DualHydroStepper<Planar2D, Gas, Space> stepper(Space(), y, Gas{hullpoint::IdealGas{5.0 / 3.0}}, params);
  stepper.step(y, 10.0);  // one good step: p and c are the stepper's own
  const double dt_good = y.dt_last;

  // A floor above any step the state allows (and below the time left, which
  // is never refused).
  params.dt_floor = 1e3;
  hullpoint::DualHydroStepper<Planar2D, Gas, Space> floored(Space(), y, Gas{hullpoint::IdealGas{5.0 / 3.0}}, params);
  const auto s2v = y.stress_to_vel, v2s = y.vel_to_stress;
  const auto x = hullpoint::test::host_copy(y.velocity.x);  // one auto per View type (nvcc)
  const auto rho = hullpoint::test::host_copy(y.stress.rho);
  const auto p = hullpoint::test::host_copy(y.stress.p), c = hullpoint::test::host_copy(y.stress.c);
  const std::string what = message_of([&] { floored.step(y, 1e6); });
  INFO(what);
  CHECK(what.find("hullpoint: step 2 (t = ") == 0);
  CHECK(what.find("us fell below the floor 1000 us (dt_floor); stress point ") != std::string::npos);
  CHECK(y.steps == 1);
  CHECK(y.dt_last == dt_good);
  // The lists the good step ended with, not the failed step's refresh.
  CHECK(y.stress_to_vel.indices.data() == s2v.indices.data());
  CHECK(y.vel_to_stress.indices.data() == v2s.indices.data());
  const auto x1 = hullpoint::test::to_host(y.velocity.x);
  const auto rho1 = hullpoint::test::to_host(y.stress.rho);
  const auto p1 = hullpoint::test::to_host(y.stress.p), c1 = hullpoint::test::to_host(y.stress.c);
  int changed = 0;
  for (std::size_t i = 0; i < x.extent(0); ++i) changed += x(i, 0) != x1(i, 0) || x(i, 1) != x1(i, 1);
  for (std::size_t i = 0; i < rho.extent(0); ++i) changed += rho(i) != rho1(i) || p(i) != p1(i) || c(i) != c1(i);
  CHECK(changed == 0);
}
