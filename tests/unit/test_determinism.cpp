// Determinism (issue 9, part 5): the same input gives bit-identical results
// on Kokkos::Serial and Kokkos::OpenMP (with whatever thread count OpenMP
// runs: OMP_NUM_THREADS or Kokkos's thread flag), and reordering the input
// points reorders the neighbor sets and nothing else.
//  - Interior Hull selection (radius candidates, an isotropic pass, then a
//    blended pass with the first result as previous neighbors), collocated
//    and dual, 2-D and 3-D random clouds with boundary flags: the lists and
//    status words of Serial and OpenMP are equal, and those of a permuted
//    input, mapped back through the permutation, equal the original's.
//  - DualHydroStepper on small Noh lattices (planar, rz, 3-D): every state
//    array, both neighbor lists, t and dt after a few steps are the same
//    bytes on Serial and OpenMP.
// Host spaces only: a Cuda build contracts a * b + c into FMAs, so its
// doubles are not expected to match the host's bit for bit, and the test
// does not compare them.
#include <hullpoint/core/particle_flags.hpp>
#include <hullpoint/kernels/candidate_search.hpp>
#include <hullpoint/kernels/dual_hydro_step.hpp>
#include <hullpoint/kernels/interior_hull.hpp>
#include <hullpoint/kernels/materials/ideal_gas.hpp>
#include <hullpoint/kernels/problems/noh_setup.hpp>

#include <backends.hpp>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace {

using Host = Kokkos::HostSpace;
using Lists = std::vector<std::vector<int>>;

struct Cloud {
  int dim = 2;
  std::vector<double> x;  // rows of dim
  std::vector<std::uint32_t> flags;
  int size() const { return static_cast<int>(x.size()) / dim; }
};

// Uniform in [0, side]^dim; points within `skin` of a face are flagged boundary.
Cloud random_cloud(int dim, int n, double side, double skin, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, side);
  Cloud c;
  c.dim = dim;
  for (int i = 0; i < n; ++i) {
    bool edge = false;
    for (int a = 0; a < dim; ++a) {
      const double v = u(rng);
      c.x.push_back(v);
      edge = edge || v < skin || v > side - skin;
    }
    c.flags.push_back(edge ? hullpoint::flags::boundary : hullpoint::flags::none);
  }
  return c;
}

struct Selection {
  Lists candidates, first, second;
  std::vector<std::uint32_t> first_status, second_status;
};

template <class Mem>
void to_lists(const hullpoint::NeighborList<Mem>& list, Lists& rows, std::vector<std::uint32_t>* status) {
  auto off = Kokkos::create_mirror_view_and_copy(Host(), list.offsets);
  auto idx = Kokkos::create_mirror_view_and_copy(Host(), list.indices);
  rows.assign(list.size(), {});
  for (int i = 0; i < list.size(); ++i) rows[i].assign(idx.data() + off(i), idx.data() + off(i + 1));
  if (status) {
    auto st = Kokkos::create_mirror_view_and_copy(Host(), list.status);
    status->assign(st.data(), st.data() + list.size());
  }
}

// The selection pipeline of hullpoint-neighbors on Space; sources == nullptr
// is the collocated case.
template <class Space>
Selection select_on(const Cloud& targets, const Cloud* sources, double radius) {
  using Mem = typename Space::memory_space;
  const Space space;
  const auto tx = hullpoint::test::to_device_2d<Space>(targets.x, targets.size(), targets.dim, "hullpoint::test::tx");
  const auto sx = sources ? hullpoint::test::to_device_2d<Space>(sources->x, sources->size(), sources->dim,
                                                                "hullpoint::test::sx")
                          : tx;
  const auto candidates = hullpoint::radius_candidates(space, tx, sx, radius, sources == nullptr);
  hullpoint::InteriorHullInputs<Mem> inputs;
  inputs.target_flags = hullpoint::test::to_device<Space>(targets.flags, "hullpoint::test::flags");
  hullpoint::InteriorHullParams params;
  params.blend = 0.0;
  hullpoint::NeighborList<Mem> first, second;
  hullpoint::select_interior_hull<128>(space, tx, sx, candidates, params, inputs, first);
  params.blend = 0.75;
  inputs.previous = first;
  hullpoint::select_interior_hull<128>(space, tx, sx, candidates, params, inputs, second);
  Selection s;
  to_lists(candidates, s.candidates, nullptr);
  to_lists(first, s.first, &s.first_status);
  to_lists(second, s.second, &s.second_status);
  return s;
}

// Rows of `ref` whose indices, mapped through `map`, differ from row of[i]
// of `got` (both rows sorted ascending).
int count_mismatches(const Lists& ref, const Lists& got, const std::vector<int>& of, const std::vector<int>& map) {
  int bad = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    std::vector<int> want;
    for (int j : ref[i]) want.push_back(map[j]);
    std::sort(want.begin(), want.end());
    if (want != got[of[i]]) ++bad;
  }
  return bad;
}

std::vector<int> identity(int n) {
  std::vector<int> p(n);
  std::iota(p.begin(), p.end(), 0);
  return p;
}

// The cloud with point i moved to row perm[i].
Cloud permuted(const Cloud& c, const std::vector<int>& perm) {
  Cloud out = c;
  for (int i = 0; i < c.size(); ++i) {
    for (int a = 0; a < c.dim; ++a) out.x[perm[i] * c.dim + a] = c.x[i * c.dim + a];
    out.flags[perm[i]] = c.flags[i];
  }
  return out;
}

void check_same_selection(const Selection& a, const Selection& b, const std::vector<int>& pt,
                          const std::vector<int>& ps) {
  CHECK(count_mismatches(a.candidates, b.candidates, pt, ps) == 0);
  CHECK(count_mismatches(a.first, b.first, pt, ps) == 0);
  CHECK(count_mismatches(a.second, b.second, pt, ps) == 0);
  int status_bad = 0;
  for (std::size_t i = 0; i < a.first.size(); ++i)
    status_bad += a.first_status[i] != b.first_status[pt[i]] || a.second_status[i] != b.second_status[pt[i]];
  CHECK(status_bad == 0);
}

// Bytes of a host copy of a View (contiguous LayoutLeft).
template <class View>
std::vector<unsigned char> bytes_of(const View& v) {
  auto h = Kokkos::create_mirror_view_and_copy(Host(), v);
  const auto* p = reinterpret_cast<const unsigned char*>(h.data());
  return std::vector<unsigned char>(p, p + h.span() * sizeof(typename View::value_type));
}

template <class Mem>
void add_list(std::vector<std::pair<std::string, std::vector<unsigned char>>>& out, const std::string& name,
              const hullpoint::NeighborList<Mem>& l) {
  out.push_back({name + ".offsets", bytes_of(l.offsets)});
  out.push_back({name + ".indices", bytes_of(l.indices)});
  out.push_back({name + ".status", bytes_of(l.status)});
}

using Named = std::vector<std::pair<std::string, std::vector<unsigned char>>>;

template <class Value>
std::vector<unsigned char> scalar_bytes(const Value& v) {
  const auto* p = reinterpret_cast<const unsigned char*>(&v);
  return std::vector<unsigned char>(p, p + sizeof v);
}

// Every array of a Noh run of `steps` steps on Space, as named bytes.
// dt_max > 0 bounds the steps (see the 3-D case below).
template <class Geometry, class Space>
Named noh_run(int cells, int steps, double dt_max) {
  using Mem = typename Space::memory_space;
  using Gas = hullpoint::Material<hullpoint::IdealGas>;
  const Space space;
  hullpoint::noh::Setup setup;
  setup.spacing = 1.0;
  setup.extent = cells;
  auto init = hullpoint::noh::initial_state<Geometry>(space, setup);
  hullpoint::DualHydroState<Geometry, Mem> y;
  y.stress = init.stress;
  y.velocity = init.velocity;
  hullpoint::DualHydroParams params;  // the Noh decks' settings: a1 0.75, a2 4, hourglass 1, CFL 0.8
  if (dt_max > 0.0) params.dt_max = dt_max;
  for (int a = 0; a < Geometry::dim; ++a) params.symmetry_planes |= hullpoint::flags::symmetry(a);
  params.viscosity.hoop_q1 = params.viscosity.hoop_q2 = Geometry::axisymmetric;
  hullpoint::initialize_dual_neighbors(space, y, params, setup.spacing);
  hullpoint::DualHydroStepper<Geometry, Gas, Space> stepper(space, y, Gas{hullpoint::IdealGas{setup.gamma}}, params);
  for (int k = 0; k < steps; ++k) stepper.step(y, 1e3);
  const auto& s = y.stress;
  const auto& v = y.velocity;
  Named out = {{"stress.x", bytes_of(s.x)},         {"stress.u", bytes_of(s.u)},
               {"stress.rho", bytes_of(s.rho)},     {"stress.e", bytes_of(s.e)},
               {"stress.p", bytes_of(s.p)},         {"stress.c", bytes_of(s.c)},
               {"stress.S", bytes_of(s.S)},         {"stress.eps_p", bytes_of(s.eps_p)},
               {"stress.T", bytes_of(s.T)},         {"stress.volume", bytes_of(s.volume)},
               {"stress.mass", bytes_of(s.mass)},   {"stress.flags", bytes_of(s.flags)},
               {"velocity.x", bytes_of(v.x)},       {"velocity.u", bytes_of(v.u)},
               {"velocity.mass", bytes_of(v.mass)}, {"velocity.flags", bytes_of(v.flags)},
               {"viscosity Q", bytes_of(stepper.viscosity())},
               {"velocity gradient L", bytes_of(stepper.velocity_gradient())},
               {"t", scalar_bytes(y.t)},            {"dt_last", scalar_bytes(y.dt_last)},
               {"steps", scalar_bytes(y.steps)}};
  add_list(out, "stress_to_vel", y.stress_to_vel);
  add_list(out, "vel_to_stress", y.vel_to_stress);
  return out;
}

template <class Geometry>
void check_noh_bitwise(int cells, int steps, double dt_max = 0.0) {
#ifdef KOKKOS_ENABLE_OPENMP
  const auto serial = noh_run<Geometry, Kokkos::Serial>(cells, steps, dt_max);
  const auto openmp = noh_run<Geometry, Kokkos::OpenMP>(cells, steps, dt_max);
  REQUIRE(serial.size() == openmp.size());
  for (std::size_t k = 0; k < serial.size(); ++k) {
    INFO(Geometry::name << ": " << serial[k].first << " after " << steps << " steps");
    REQUIRE(serial[k].second.size() == openmp[k].second.size());
    CHECK(!serial[k].second.empty());
    CHECK(std::memcmp(serial[k].second.data(), openmp[k].second.data(), serial[k].second.size()) == 0);
  }
#else
  (void)cells;
  (void)steps;
  (void)dt_max;
  WARN("Kokkos::OpenMP is not enabled: nothing to compare Kokkos::Serial with");
#endif
}

void report_threads() {
#ifdef KOKKOS_ENABLE_OPENMP
  const int threads = Kokkos::OpenMP().concurrency();
  if (threads < 2) WARN("Kokkos::OpenMP runs on " << threads << " thread: Serial vs OpenMP compares one thread with one");
#endif
}

}  // namespace

TEST_CASE("determinism: interior hull selection is identical on Serial and OpenMP and under input permutations",
          "[determinism][interior_hull]") {
  report_threads();
  for (int dim : {2, 3})
    for (bool collocated : {true, false}) {
      INFO("dim " << dim << (collocated ? " collocated" : " dual"));
      const int n = dim == 2 ? 500 : 400;
      const double side = dim == 2 ? 18.0 : 7.5, radius = dim == 2 ? 2.4 : 1.9;
      const Cloud targets = random_cloud(dim, n, side, 0.6, 900u + dim);
      const Cloud sources = collocated ? targets : random_cloud(dim, n + 37, side, 0.6, 950u + dim);
      const Cloud* src = collocated ? nullptr : &sources;
      const auto ref = select_on<Kokkos::Serial>(targets, src, radius);
      // The selection must not be trivial, else the comparison shows nothing.
      std::size_t selected = 0;
      for (const auto& row : ref.second) selected += row.size();
      REQUIRE(selected >= static_cast<std::size_t>(4 * n));

      // A permutation of the targets and (dual) of the sources; collocated
      // sets permute once.
      std::mt19937 rng(31u + dim + (collocated ? 0u : 7u));
      std::vector<int> pt = identity(targets.size()), ps = identity(sources.size());
      std::shuffle(pt.begin(), pt.end(), rng);
      if (collocated) ps = pt;
      else std::shuffle(ps.begin(), ps.end(), rng);
      const Cloud targets_p = permuted(targets, pt);
      const Cloud sources_p = collocated ? targets_p : permuted(sources, ps);
      const Cloud* src_p = collocated ? nullptr : &sources_p;
      {
        INFO("Serial, permuted input");
        check_same_selection(ref, select_on<Kokkos::Serial>(targets_p, src_p, radius), pt, ps);
      }
#ifdef KOKKOS_ENABLE_OPENMP
      {
        INFO("OpenMP, same input");
        check_same_selection(ref, select_on<Kokkos::OpenMP>(targets, src, radius), identity(targets.size()),
                             identity(sources.size()));
      }
      {
        INFO("OpenMP, permuted input");
        check_same_selection(ref, select_on<Kokkos::OpenMP>(targets_p, src_p, radius), pt, ps);
      }
#endif
    }
}

TEST_CASE("determinism: Noh steps of the dual stepper are bitwise identical on Serial and OpenMP",
          "[determinism][hydro]") {
  report_threads();
  SECTION("planar") { check_noh_bitwise<hullpoint::Planar2D>(12, 12); }
  SECTION("rz") { check_noh_bitwise<hullpoint::Axisymmetric2D>(12, 12); }
  // A small 3-D octant loses positive density on its outer faces within a
  // few steps of the automatic dt (0.1..0.2 us here; with dt_max 0.01 by
  // step 4): dt_max 0.005 keeps six steps valid, enough to run every kernel.
  SECTION("3d") { check_noh_bitwise<hullpoint::Cartesian3D>(6, 6, 0.005); }
}
