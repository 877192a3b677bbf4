// Hourglass damping of the dual scheme (detail/hourglass_damping.hpp) on a
// lattice of cells, each interior node a stress point fitting the 2^dim
// velocity points around it: a linear velocity field feels no force and
// makes no heat; the checkerboard (hourglass) pattern on top of it is
// damped, with no net momentum and with the work of the forces equal to the
// heat given to the stress points; on the exact lattice, where the fits do
// not see the pattern at all, the damping's step limit is 2 / (its decay
// rate) at every velocity point.
#include <hullpoint/kernels/detail/hourglass_damping.hpp>
#include <hullpoint/kernels/detail/state_checks.hpp>
#include <hullpoint/kernels/mls_gradient.hpp>

#include <backends.hpp>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace {

using hullpoint::HourglassParams;
using hullpoint::MlsParams;

struct Lattice {
  int dim = 2;
  std::vector<double> sx, vx, ms, mv, c;  // row-major (n, dim)
  std::vector<int> offsets{0}, indices;
  int ns() const { return static_cast<int>(ms.size()); }
  int nv() const { return static_cast<int>(mv.size()); }
};

// n^dim cells of side h, jittered by up to jitter_fraction h; stress points
// at the interior nodes.
Lattice cell_lattice(int dim, int n, double h, unsigned seed, double jitter_fraction = 0.05) {
  Lattice l;
  l.dim = dim;
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> jitter(-jitter_fraction * h, jitter_fraction * h), mass(0.5, 2.0);
  const int cells = dim == 2 ? n * n : n * n * n;
  auto cell_id = [&](int i, int j, int k) { return (i * n + j) * (dim == 3 ? n : 1) + (dim == 3 ? k : 0); };
  for (int id = 0; id < cells; ++id) {
    const int i = dim == 3 ? id / (n * n) : id / n, j = dim == 3 ? (id / n) % n : id % n, k = id % n;
    const int ijk[3] = {i, j, k};
    for (int a = 0; a < dim; ++a) l.vx.push_back((ijk[a] + 0.5) * h + jitter(gen));
    l.mv.push_back(mass(gen));
  }
  for (int i = 1; i < n; ++i)
    for (int j = 1; j < n; ++j)
      for (int k = 1; k < (dim == 3 ? n : 2); ++k) {
        const int ijk[3] = {i, j, k};
        for (int a = 0; a < dim; ++a) l.sx.push_back(ijk[a] * h + jitter(gen));
        l.ms.push_back(mass(gen));
        l.c.push_back(0.5 + 0.1 * mass(gen));
        for (int di = -1; di <= 0; ++di)
          for (int dj = -1; dj <= 0; ++dj)
            for (int dk = (dim == 3 ? -1 : 0); dk <= 0; ++dk) l.indices.push_back(cell_id(i + di, j + dj, k + dk));
        l.offsets.push_back(static_cast<int>(l.indices.size()));
      }
  return l;
}

struct Result {
  std::vector<double> acc, heat;  // (nv, dim), (ns)
  std::vector<double> step;       // (nv): each velocity point's stable step of the damping at cfl 1
  double least_step = 0.0;        // their minimum, as the stepper takes it
};

template <class Geometry, class Space>
Result damp(const Lattice& l, const std::vector<double>& vu, const HourglassParams& hg) {
  using Mem = typename Space::memory_space;
  namespace hp = hullpoint;
  namespace t = hullpoint::test;
  constexpr int D = Geometry::dim;
  const Space space;
  const auto sx = t::to_device_2d<Space>(l.sx, l.ns(), D), vx = t::to_device_2d<Space>(l.vx, l.nv(), D);
  const auto u = t::to_device_2d<Space>(vu, l.nv(), D);
  const auto ms = t::to_device<Space>(l.ms), mv = t::to_device<Space>(l.mv), c = t::to_device<Space>(l.c);
  hp::NeighborList<Mem> list;
  list.offsets = t::to_device<Space>(l.offsets);
  list.indices = t::to_device<Space>(l.indices);
  list.status = Kokkos::View<std::uint32_t*, Mem>("status", l.ns());
  const Kokkos::View<std::uint32_t*, Mem> flags("flags", l.ns()), status("fit_status", l.ns());
  hp::detail::SymmetryMirrors<Mem> m;
  hp::detail::build_symmetry_mirrors<D>(space, list, flags, 0u, l.nv(), m);
  hp::detail::update_symmetry_mirrors<D>(space, m, vx, u);
  const MlsParams mls;
  hp::VectorView<Mem> us("u_s", l.ns(), D), acc("acc", l.nv(), D);
  hp::TensorView<Mem> L("L", l.ns(), Geometry::gradient_components);
  hp::mls_stress_point_velocity<Geometry>(space, sx, m.x, m.u, m.list, mls, us, status);
  hp::mls_velocity_gradient<Geometry>(space, sx, us, m.x, m.u, m.list, mls, L, status);
  hp::detail::MirrorTranspose<Mem> transpose;
  hp::detail::build_mirror_transpose(space, m, transpose);
  hp::detail::HourglassWork<Mem> w;
  hp::detail::hourglass_forces<D>(space, sx, us, L, c, ms, m, mls, hg, w);
  hp::detail::add_entry_acceleration<D>(space, m, transpose, w.edge_force, mv, acc);
  const auto limit = hp::detail::hourglass_step_limit(transpose, w, mv, 1.0);
  hp::ScalarView<Mem> step("step", l.nv());
  Kokkos::parallel_for(
      "step", Kokkos::RangePolicy<Space>(space, 0, l.nv()), KOKKOS_LAMBDA(int v) {
        double dt = hp::unlimited_time_step;
        limit(v, dt);
        step(v) = dt;
      });
  const auto acc_h = t::to_host(acc);
  const auto heat_h = t::to_host(w.heat);
  const auto step_h = t::to_host(step);
  Result r;
  for (int v = 0; v < l.nv(); ++v) {
    for (int a = 0; a < D; ++a) r.acc.push_back(acc_h(v, a));
    r.step.push_back(step_h(v));
  }
  for (int i = 0; i < l.ns(); ++i) r.heat.push_back(heat_h(i));
  r.least_step = hp::detail::least_limit(space, l.nv(), limit, hp::unlimited_time_step);
  return r;
}

// The checkerboard (hourglass) pattern of the cells of side h.
std::vector<double> hourglass_pattern(const Lattice& l, double h) {
  const int D = l.dim;
  std::vector<double> pattern(l.vx.size());
  for (int v = 0; v < l.nv(); ++v) {
    int parity = 0;
    for (int a = 0; a < D; ++a) parity += static_cast<int>(std::floor(l.vx[v * D + a] / h));
    for (int a = 0; a < D; ++a) pattern[v * D + a] = (a == 0 ? 0.05 : 0.02) * (parity % 2 ? 1.0 : -1.0);
  }
  return pattern;
}

template <class Geometry, class Space>
void check_damping() {
  constexpr int D = Geometry::dim;
  const double h = 0.5;
  const Lattice l = cell_lattice(D, D == 2 ? 6 : 4, h, 7u);
  const double u0[3] = {0.3, -0.2, 0.1}, G[3][3] = {{-0.4, 0.2, 0.1}, {0.3, 0.5, -0.2}, {0.1, -0.3, 0.2}};
  std::vector<double> linear(l.vx.size());
  const std::vector<double> pattern = hourglass_pattern(l, h);
  for (int v = 0; v < l.nv(); ++v) {
    for (int a = 0; a < D; ++a) {
      double ua = u0[a];
      for (int b = 0; b < D; ++b) ua += G[a][b] * l.vx[v * D + b];
      linear[v * D + a] = ua;
    }
  }
  HourglassParams hg;
  hg.linear = 0.7;
  hg.quadratic = 0.4;
  SECTION("a linear field feels nothing") {
    const Result r = damp<Geometry, Space>(l, linear, hg);
    for (double a : r.acc) CHECK(std::abs(a) < 1e-12);
    for (double q : r.heat) CHECK(std::abs(q) < 1e-24);
  }
  SECTION("the hourglass pattern is damped, conserving momentum and energy") {
    std::vector<double> u(linear);
    for (std::size_t k = 0; k < u.size(); ++k) u[k] += pattern[k];
    const Result r = damp<Geometry, Space>(l, u, hg);
    double momentum[3] = {0.0, 0.0, 0.0}, work = 0.0, heat = 0.0, along = 0.0, scale = 0.0;
    for (int v = 0; v < l.nv(); ++v)
      for (int a = 0; a < D; ++a) {
        const double f = l.mv[v] * r.acc[v * D + a];
        momentum[a] += f;
        work += f * u[v * D + a];
        along += f * pattern[v * D + a];
        scale += std::abs(f);
      }
    for (int s = 0; s < l.ns(); ++s) {
      CHECK(r.heat[s] >= 0.0);
      heat += l.ms[s] * r.heat[s];
    }
    REQUIRE(scale > 0.0);
    for (int a = 0; a < D; ++a) CHECK(std::abs(momentum[a]) < 1e-12 * scale);
    CHECK(along < 0.0);                                   // it opposes the pattern
    CHECK(heat > 0.0);
    CHECK(std::abs(work + heat) < 1e-10 * heat);          // the work done is the heat given
  }
  SECTION("the step limit is 2 / the pattern's decay rate where the fits do not see it") {
    // On the exact lattice the pattern is orthogonal to every fit's basis,
    // so each velocity point's acceleration is -nu_v times its velocity.
    const Lattice exact = cell_lattice(D, D == 2 ? 6 : 4, h, 7u, 0.0);
    const std::vector<double> p = hourglass_pattern(exact, h);
    const Result r = damp<Geometry, Space>(exact, p, hg);
    double least = hullpoint::unlimited_time_step;
    for (int v = 0; v < exact.nv(); ++v) {
      INFO("velocity point " << v);
      double ap = 0.0, pp = 0.0, residual = 0.0;
      for (int a = 0; a < D; ++a) {
        ap += r.acc[v * D + a] * p[v * D + a];
        pp += p[v * D + a] * p[v * D + a];
      }
      const double nu = -ap / pp;
      for (int a = 0; a < D; ++a) residual += std::abs(r.acc[v * D + a] + nu * p[v * D + a]);
      CHECK(residual <= 1e-12 * nu * std::sqrt(pp));
      REQUIRE(nu > 0.0);
      CHECK(r.step[v] == Approx(2.0 / nu).epsilon(1e-12));
      least = std::min(least, r.step[v]);
    }
    CHECK(r.least_step == least);
  }
  SECTION("off when both coefficients are zero") {
    std::vector<double> u(linear);
    for (std::size_t k = 0; k < u.size(); ++k) u[k] += pattern[k];
    const Result r = damp<Geometry, Space>(l, u, HourglassParams{0.0, 0.0});
    for (double a : r.acc) CHECK(a == 0.0);
  }
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("hourglass damping: 2-D", "[hydro][hourglass]", Backends) {
  check_damping<hullpoint::Planar2D, TestType>();
}

TEMPLATE_LIST_TEST_CASE("hourglass damping: 3-D", "[hydro][hourglass]", Backends) {
  check_damping<hullpoint::Cartesian3D, TestType>();
}
