// Degenerate and bad inputs (METHOD 2.8): coincident and duplicate
// candidates, collinear and coplanar sets, fewer than d+1 candidates,
// non-finite values, capacity overflow, and host-side input errors. Each
// ends in a defined status, never a NaN index or a crash.
#include "interior_hull_test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

namespace {

using namespace hullpoint::test::hull;
namespace status = hullpoint::neighbor_status;

// The collocated square lattice around the origin, as sources of a target
// at the origin (the origin itself left out).
Cloud square_sources(int m = 3) {
  Cloud c;
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j)
      if (i != 0 || j != 0) c.add({double(i), double(j)});
  return c;
}

std::vector<int> all_indices(int n) {
  std::vector<int> v(n);
  for (int k = 0; k < n; ++k) v[k] = k;
  return v;
}

std::vector<int> unit_ring(const Cloud& c) {  // the 8 lattice neighbours of the origin
  std::vector<int> v;
  for (int j = 0; j < c.size(); ++j)
    if (std::max(std::abs(c[j][0]), std::abs(c[j][1])) == 1.0) v.push_back(j);
  return v;
}

Cloud origin(int dim) {
  Cloud t;
  t.dim = dim;
  const double z[3] = {0, 0, 0};
  t.add(z);
  return t;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("Candidates coincident with the target are excluded and flagged", "[kernel][interior_hull][degenerate]", Backends) {
  using Space = TestType;
  Cloud s = square_sources();
  const auto ring = unit_ring(s);
  const int exact = s.size();
  s.add({0.0, 0.0});
  const int near = s.size();
  s.add({1e-12, -1e-12});
  const Result r = run_hull<Space>(origin(2), &s, {all_indices(s.size())}, hullpoint::InteriorHullParams{});
  CHECK(r.neighbors[0] == ring);
  CHECK(r.status[0] == status::degenerate);
  CHECK(std::find(r.neighbors[0].begin(), r.neighbors[0].end(), exact) == r.neighbors[0].end());
  CHECK(std::find(r.neighbors[0].begin(), r.neighbors[0].end(), near) == r.neighbors[0].end());
  // Collocated: a target listed among its own candidates is dropped silently.
  Cloud c = square_sources();
  c.add({0.0, 0.0});
  const int self = c.size() - 1;
  Lists cand(c.size());
  cand[self] = all_indices(c.size());  // includes self
  const Result rc = run_hull<Space>(c, nullptr, cand, hullpoint::InteriorHullParams{});
  CHECK(rc.neighbors[self] == unit_ring(c));
  CHECK(rc.status[self] == status::ok);
}

TEMPLATE_LIST_TEST_CASE("Duplicate candidates are selected together or not at all", "[kernel][interior_hull][degenerate]", Backends) {
  using Space = TestType;
  Cloud s = square_sources();
  auto ring = unit_ring(s);
  const int twin_near = s.size();
  s.add({1.0, 1.0});  // a second copy of a ring point
  const int twin_far = s.size();
  s.add({2.0, 1.0});  // a second copy of an interior point
  const int twin_close = s.size();
  s.add({1.0, 1e-10});  // within eps_c of (1, 0)
  ring.push_back(twin_near);
  ring.push_back(twin_close);
  std::sort(ring.begin(), ring.end());
  std::vector<int> cand = all_indices(s.size());
  for (int pass = 0; pass < 3; ++pass) {  // any order, and a source listed twice, give the same set
    if (pass == 1) std::reverse(cand.begin(), cand.end());
    if (pass == 2) cand.push_back(twin_near);
    const Result r = run_hull<Space>(origin(2), &s, {cand}, hullpoint::InteriorHullParams{});
    INFO("pass " << pass);
    CHECK(r.neighbors[0] == ring);
    CHECK(r.status[0] == status::degenerate);
    CHECK(std::find(r.neighbors[0].begin(), r.neighbors[0].end(), twin_far) == r.neighbors[0].end());
  }
}

TEMPLATE_LIST_TEST_CASE("Collinear candidates in 2D give the 1D hull and flags", "[kernel][interior_hull][degenerate]", Backends) {
  using Space = TestType;
  Cloud s;
  for (double x : {-3.0, -2.0, -1.0, 1.0, 2.0, 3.0}) s.add({0.6 * x, 0.8 * x});  // a line through the target
  const Result r = run_hull<Space>(origin(2), &s, {all_indices(s.size())}, hullpoint::InteriorHullParams{});
  CHECK(r.neighbors[0] == std::vector<int>{2, 3});  // the nearest on each side
  // Rank-deficient whatever is added: flagged, selection left as the hull gave it.
  CHECK(r.status[0] == (status::degenerate | status::surface | status::too_few));
}

TEMPLATE_LIST_TEST_CASE("Coplanar candidates in 3D give the hull in their plane", "[kernel][interior_hull][degenerate]", Backends) {
  using Space = TestType;
  // The square lattice in a tilted plane through the target: the 8 ring points.
  const double e1[3] = {1 / std::sqrt(2.0), 1 / std::sqrt(2.0), 0}, e2[3] = {-0.5, 0.5, std::sqrt(0.5)};
  const Cloud flat = square_sources();
  Cloud s;
  s.dim = 3;
  for (int j = 0; j < flat.size(); ++j) {
    double p[3];
    for (int a = 0; a < 3; ++a) p[a] = flat[j][0] * e1[a] + flat[j][1] * e2[a];
    s.add(p);
  }
  const Result r = run_hull<Space>(origin(3), &s, {all_indices(s.size())}, hullpoint::InteriorHullParams{});
  CHECK(r.neighbors[0] == unit_ring(flat));
  CHECK(r.status[0] == (status::degenerate | status::surface | status::too_few));
}

TEMPLATE_LIST_TEST_CASE("Fewer than d+1 candidates are all kept with too_few", "[kernel][interior_hull][degenerate]", Backends) {
  using Space = TestType;
  for (int dim : {2, 3}) {
    Cloud s;
    s.dim = dim;
    for (int k = 0; k < dim; ++k) {
      double p[3] = {0, 0, 0};
      p[k] = 1.0 + k;
      s.add(p);
    }
    Lists cand{all_indices(s.size())};
    Result r = run_hull<Space>(origin(dim), &s, cand, hullpoint::InteriorHullParams{});
    CHECK(r.neighbors[0] == all_indices(dim));
    CHECK(r.status[0] == (status::too_few | status::surface));
    r = run_hull<Space>(origin(dim), &s, Lists{{}}, hullpoint::InteriorHullParams{});
    CHECK(r.neighbors[0].empty());
    CHECK(r.status[0] == (status::too_few | status::surface));
  }
}

TEMPLATE_LIST_TEST_CASE("Non-finite inputs are skipped and flagged", "[kernel][interior_hull][degenerate]", Backends) {
  using Space = TestType;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  Cloud s = square_sources();
  const auto ring = unit_ring(s);
  const int bad1 = s.size();
  s.add({nan, 0.0});
  const int bad2 = s.size();
  s.add({0.5, inf});
  Cloud t = origin(2);
  t.add({nan, 1.0});  // a non-finite target
  const Lists cand{all_indices(s.size()), all_indices(s.size())};
  Result r = run_hull<Space>(t, &s, cand, hullpoint::InteriorHullParams{});
  CHECK(r.neighbors[0] == ring);
  CHECK(r.status[0] == status::not_finite);
  CHECK(r.neighbors[1].empty());
  CHECK(r.status[1] == status::not_finite);
  // Non-finite previous neighbours and normals.
  HostInputs in;
  in.previous = {{bad1, bad2, ring[0], ring[1]}, {}};
  in.normals = {nan, nan, 0.0, 1.0};
  in.flags = {hullpoint::flags::boundary, 0};
  r = run_hull<Space>(t, &s, cand, hullpoint::InteriorHullParams{}, in);
  CHECK(r.status[0] & status::not_finite);
  for (int j : r.neighbors[0]) CHECK((j != bad1 && j != bad2));
}

TEMPLATE_LIST_TEST_CASE("More candidates than MaxCandidates or hull points than MaxHullPoints is an overflow", "[kernel][interior_hull][degenerate]", Backends) {
  using Space = TestType;
  const Cloud s = square_sources(5);  // 120 sources
  const Lists cand{all_indices(s.size())};
  Result r = run_hull<Space, 64>(origin(2), &s, cand, hullpoint::InteriorHullParams{});
  CHECK(r.neighbors[0].empty());
  CHECK(r.status[0] == status::overflow);
  r = run_hull<Space, 128>(origin(2), &s, cand, hullpoint::InteriorHullParams{});
  CHECK(r.neighbors[0] == unit_ring(s));
  CHECK(r.status[0] == status::ok);
  // Mirror images need hull capacity too: a target on the plane x = 0.
  Cloud half;
  for (int i = 0; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j)
      if (i != 0 || j != 0) half.add({double(i), double(j)});
  HostInputs in;
  in.planes = hullpoint::flags::symmetry_x;
  const Lists hc{all_indices(half.size())};
  r = run_hull<Space, 32, 32>(origin(2), &half, hc, hullpoint::InteriorHullParams{}, in);
  CHECK(r.status[0] == status::overflow);
  CHECK(r.neighbors[0].empty());
  r = run_hull<Space, 32, 64>(origin(2), &half, hc, hullpoint::InteriorHullParams{}, in);
  CHECK(r.status[0] == status::ok);
  CHECK(r.neighbors[0].size() == 5);  // (0, +-1), (1, -1), (1, 0), (1, 1)
}

TEMPLATE_LIST_TEST_CASE("Bad inputs throw hullpoint::Error naming them", "[kernel][interior_hull][degenerate]", Backends) {
  using Space = TestType;
  using Mem = typename Space::memory_space;
  const Cloud s = square_sources();
  auto tx = hullpoint::test::to_device_2d<Space>(origin(2).x, 1, 2);
  auto sx = hullpoint::test::to_device_2d<Space>(s.x, s.size(), 2);
  hullpoint::NeighborList<Mem> out;
  hullpoint::InteriorHullParams params;
  auto bad = make_list<Space>({{0, 1, s.size()}});
  CHECK_THROWS_WITH(hullpoint::select_interior_hull(Space(), tx, sx, bad, params, out),
                    Catch::Contains("candidates of particle 0") && Catch::Contains("outside"));
  auto two = make_list<Space>({{0}, {1}});
  CHECK_THROWS_WITH(hullpoint::select_interior_hull(Space(), tx, sx, two, params, out), Catch::Contains("candidates cover 2"));
  auto good = make_list<Space>({{0, 1, 2}});
  params.power = 1.0;
  CHECK_THROWS_WITH(hullpoint::select_interior_hull(Space(), tx, sx, good, params, out), Catch::Contains("power"));
  params = hullpoint::InteriorHullParams{};
  hullpoint::InteriorHullInputs<Mem> inputs;
  inputs.symmetry_planes = hullpoint::flags::symmetry_z;
  CHECK_THROWS_WITH(hullpoint::select_interior_hull(Space(), tx, sx, good, params, inputs, out),
                    Catch::Contains("symmetry_planes"));
  auto s3 = hullpoint::test::to_device_2d<Space>(std::vector<double>(9, 1.0), 3, 3);
  CHECK_THROWS_WITH(hullpoint::select_interior_hull(Space(), tx, s3, good, params, out), Catch::Contains("columns"));
}
