// Candidate sets on every backend: the cell-list radius search against a
// brute-force double loop (same distance formula, so the comparison is
// exact), and the neighbors-of-neighbors walk and list union against
// std::set references.
#include <hullpoint/kernels/candidate_evolution.hpp>
#include <hullpoint/kernels/candidate_search.hpp>

#include <backends.hpp>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace {

using Rows = std::vector<std::vector<int>>;

struct Cloud {
  int n = 0;
  int dim = 2;
  std::vector<double> x;  // row-major (n, dim)
};

Cloud random_cloud(int n, int dim, std::mt19937_64& rng, const std::vector<double>& box) {
  Cloud c{n, dim, std::vector<double>(static_cast<std::size_t>(n) * dim)};
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < dim; ++a) c.x[static_cast<std::size_t>(i) * dim + a] = box[a] * u(rng);
  return c;
}

// Integer lattice, m points per axis: exact coordinates, many points exactly
// on cell faces and exactly at the radius from each other.
Cloud lattice(int m, int dim, double spacing = 1.0, double shift = 0.0) {
  Cloud c;
  c.dim = dim;
  const int n = dim == 2 ? m * m : m * m * m;
  c.n = n;
  for (int k = 0; k < n; ++k) {
    int r = k;
    for (int a = 0; a < dim; ++a) {
      c.x.push_back(spacing * (r % m) + shift);
      r /= m;
    }
  }
  return c;
}

Rows brute_force(const Cloud& t, const Cloud& s, double radius, bool exclude_same_index) {
  Rows rows(t.n);
  const double r2 = radius * radius;
  for (int i = 0; i < t.n; ++i)
    for (int j = 0; j < s.n; ++j) {
      if (exclude_same_index && i == j) continue;
      double d2 = 0.0;
      for (int a = 0; a < t.dim; ++a) {
        const double d = s.x[static_cast<std::size_t>(j) * t.dim + a] - t.x[static_cast<std::size_t>(i) * t.dim + a];
        d2 += d * d;
      }
      if (d2 <= r2) rows[i].push_back(j);
    }
  return rows;
}

template <class Mem>
Rows to_rows(const hullpoint::NeighborList<Mem>& list) {
  auto off = hullpoint::test::to_host(list.offsets);
  auto idx = hullpoint::test::to_host(list.indices);
  Rows rows(list.size());
  for (int i = 0; i < list.size(); ++i)
    for (int k = off(i); k < off(i + 1); ++k) rows[i].push_back(idx(k));
  return rows;
}

template <class Space>
hullpoint::NeighborList<typename Space::memory_space> to_list(const Rows& rows) {
  std::vector<int> offsets{0}, indices;
  for (const auto& r : rows) {
    indices.insert(indices.end(), r.begin(), r.end());
    offsets.push_back(static_cast<int>(indices.size()));
  }
  hullpoint::NeighborList<typename Space::memory_space> list;
  list.offsets = hullpoint::test::to_device<Space>(offsets, "hullpoint::test::offsets");
  list.indices = hullpoint::test::to_device<Space>(indices, "hullpoint::test::indices");
  list.status = decltype(list.status)("hullpoint::test::status", rows.size());
  return list;
}

template <class Space>
Rows search(const Cloud& t, const Cloud& s, double radius, bool exclude_same_index) {
  auto tx = hullpoint::test::to_device_2d<Space>(t.x, t.n, t.dim, "hullpoint::test::targets");
  auto sx = hullpoint::test::to_device_2d<Space>(s.x, s.n, s.dim, "hullpoint::test::sources");
  auto list = hullpoint::radius_candidates(Space(), tx, sx, radius, exclude_same_index);
  REQUIRE(list.size() == t.n);
  auto status = hullpoint::test::to_host(list.status);
  for (int i = 0; i < t.n; ++i) REQUIRE(status(i) == hullpoint::neighbor_status::ok);
  return to_rows(list);
}

// One set, passed as the same View twice.
template <class Space>
Rows search_one_set(const Cloud& c, double radius) {
  auto x = hullpoint::test::to_device_2d<Space>(c.x, c.n, c.dim, "hullpoint::test::points");
  return to_rows(hullpoint::radius_candidates(Space(), x, x, radius, true));
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("radius_candidates equals brute force on random clouds", "[kernels][candidate_search]",
                        Backends) {
  using Space = TestType;
  std::mt19937_64 rng(20240611);
  for (int dim : {2, 3}) {
    const std::vector<double> unit(3, 1.0);
    for (int n : {1, 2, 37, 700}) {
      const Cloud t = random_cloud(n, dim, rng, unit);
      const Cloud s = random_cloud(n / 2 + 3, dim, rng, unit);
      for (double radius : {0.003, 0.05, 0.17, 2.5 /* larger than the domain */}) {
        INFO("dim " << dim << " n " << n << " radius " << radius);
        CHECK(search_one_set<Space>(t, radius) == brute_force(t, t, radius, true));
        CHECK(search<Space>(t, t, radius, false) == brute_force(t, t, radius, false));
        CHECK(search<Space>(t, s, radius, false) == brute_force(t, s, radius, false));
        CHECK(search<Space>(s, t, radius, false) == brute_force(s, t, radius, false));
      }
    }
  }
}

TEMPLATE_LIST_TEST_CASE("radius_candidates handles empty and single sets", "[kernels][candidate_search]", Backends) {
  using Space = TestType;
  std::mt19937_64 rng(5);
  for (int dim : {2, 3}) {
    const std::vector<double> unit(3, 1.0);
    const Cloud empty{0, dim, {}};
    const Cloud one = random_cloud(1, dim, rng, unit);
    const Cloud many = random_cloud(40, dim, rng, unit);
    CHECK(search<Space>(empty, empty, 0.1, false).empty());
    CHECK(search<Space>(empty, many, 0.1, false).empty());
    CHECK(search<Space>(many, empty, 0.1, false) == Rows(40));
    CHECK(search_one_set<Space>(one, 0.1) == Rows(1));  // itself excluded
    CHECK(search<Space>(one, one, 0.1, false) == Rows{{0}});
    CHECK(search<Space>(many, one, 10.0, false) == Rows(40, std::vector<int>{0}));
  }
}

TEMPLATE_LIST_TEST_CASE("radius_candidates on coincident points", "[kernels][candidate_search]", Backends) {
  using Space = TestType;
  for (int dim : {2, 3}) {
    Cloud c{50, dim, std::vector<double>(50 * dim, 0.25)};
    const Rows one_set = search_one_set<Space>(c, 1e-6);
    const Rows two_sets = search<Space>(c, c, 1e-6, false);
    for (int i = 0; i < 50; ++i) {
      REQUIRE(one_set[i].size() == 49u);
      REQUIRE(two_sets[i].size() == 50u);
    }
    CHECK(one_set == brute_force(c, c, 1e-6, true));
  }
}

TEMPLATE_LIST_TEST_CASE("radius_candidates on lattices with points on cell faces", "[kernels][candidate_search]",
                        Backends) {
  using Space = TestType;
  // Spacing 1 and radius 1 or 2: neighbors exactly at the radius (included),
  // and the cells (of the radius' size) have points on their faces.
  for (int dim : {2, 3}) {
    const int m = dim == 2 ? 9 : 6;
    const Cloud c = lattice(m, dim, 1.0, -2.0);
    for (double radius : {1.0, 2.0}) {
      const Rows rows = search_one_set<Space>(c, radius);
      CHECK(rows == brute_force(c, c, radius, true));
      // The point in the middle sees the full ring: 4 / 12 in 2D, 6 / 32 in 3D.
      const int centre = dim == 2 ? (m / 2) * (m + 1) : (m / 2) * (m * m + m + 1);
      const std::size_t expected = dim == 2 ? (radius == 1.0 ? 4 : 12) : (radius == 1.0 ? 6 : 32);
      CHECK(rows[centre].size() == expected);
    }
  }
  // Staggered: cell centres against cell corners, radius exactly to the
  // second ring (distance sqrt(2.5) from a centre: 0.5^2 + 1.5^2).
  const Cloud corners = lattice(8, 2);
  const Cloud centres = lattice(7, 2, 1.0, 0.5);
  const double r = std::sqrt(2.5);
  CHECK(search<Space>(centres, corners, r, false) == brute_force(centres, corners, r, false));
  CHECK(search<Space>(corners, centres, r, false) == brute_force(corners, centres, r, false));
}

TEMPLATE_LIST_TEST_CASE("radius_candidates caps the grid for a tiny radius", "[kernels][candidate_search]", Backends) {
  using Space = TestType;
  // A long thin domain and a radius 1e-9 of its length: without the cap the
  // grid would have 1e9 cells per axis. Duplicated points give non-empty rows.
  std::mt19937_64 rng(11);
  for (int dim : {2, 3}) {
    Cloud c = random_cloud(300, dim, rng, {1e6, 1.0, 1e-3});
    for (int i = 0; i < 100; ++i)
      for (int a = 0; a < dim; ++a) c.x[static_cast<std::size_t>(i + 200) * dim + a] = c.x[static_cast<std::size_t>(i) * dim + a];
    for (double radius : {1e-3, 0.5, 2e4}) {
      INFO("dim " << dim << " radius " << radius);
      CHECK(search_one_set<Space>(c, radius) == brute_force(c, c, radius, true));
    }
  }
}

TEMPLATE_LIST_TEST_CASE("radius_candidates takes Views of any layout", "[kernels][candidate_search]", Backends) {
  using Space = TestType;
  std::mt19937_64 rng(17);
  const Cloud t = random_cloud(200, 3, rng, {1.0, 1.0, 1.0});
  const Cloud s = random_cloud(150, 3, rng, {1.0, 1.0, 1.0});
  // LayoutRight targets and const LayoutStride sources (a column subview).
  Kokkos::View<double**, Kokkos::LayoutRight, typename Space::memory_space> tr("hullpoint::test::right", t.n, 3);
  Kokkos::View<double***, Kokkos::LayoutLeft, typename Space::memory_space> wide("hullpoint::test::wide", s.n, 3, 2);
  auto trh = Kokkos::create_mirror_view(tr);
  auto wh = Kokkos::create_mirror_view(wide);
  for (int i = 0; i < t.n; ++i)
    for (int a = 0; a < 3; ++a) trh(i, a) = t.x[static_cast<std::size_t>(i) * 3 + a];
  for (int j = 0; j < s.n; ++j)
    for (int a = 0; a < 3; ++a) wh(j, a, 1) = s.x[static_cast<std::size_t>(j) * 3 + a];
  Kokkos::deep_copy(tr, trh);
  Kokkos::deep_copy(wide, wh);
  Kokkos::View<const double**, Kokkos::LayoutStride, typename Space::memory_space> sv =
      Kokkos::subview(wide, Kokkos::ALL, Kokkos::ALL, 1);
  CHECK(to_rows(hullpoint::radius_candidates(Space(), tr, sv, 0.2, false)) == brute_force(t, s, 0.2, false));
}

TEMPLATE_LIST_TEST_CASE("radius_candidates rejects bad input", "[kernels][candidate_search]", Backends) {
  using Space = TestType;
  const Cloud c = lattice(4, 2);
  auto x = hullpoint::test::to_device_2d<Space>(c.x, c.n, 2);
  for (double radius : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
    REQUIRE_THROWS_WITH(hullpoint::radius_candidates(Space(), x, x, radius, true), Catch::Contains("radius must be positive"));

  std::vector<double> bad = c.x;
  bad[2 * 5 + 1] = std::numeric_limits<double>::quiet_NaN();
  auto xnan = hullpoint::test::to_device_2d<Space>(bad, c.n, 2);
  REQUIRE_THROWS_WITH(hullpoint::radius_candidates(Space(), xnan, x, 1.0, false),
                      Catch::Contains("targets_x particle 5") && Catch::Contains("non-finite"));
  bad[2 * 5 + 1] = 0.0;
  bad[2 * 9] = -std::numeric_limits<double>::infinity();
  auto xinf = hullpoint::test::to_device_2d<Space>(bad, c.n, 2);
  REQUIRE_THROWS_WITH(hullpoint::radius_candidates(Space(), x, xinf, 1.0, false),
                      Catch::Contains("sources_x particle 9") && Catch::Contains("-inf"));

  auto x3 = hullpoint::test::to_device_2d<Space>(std::vector<double>(9, 0.0), 3, 3);
  REQUIRE_THROWS_WITH(hullpoint::radius_candidates(Space(), x, x3, 1.0, false),
                      Catch::Contains("targets_x has 2") && Catch::Contains("sources_x has 3"));
  auto x4 = hullpoint::test::to_device_2d<Space>(std::vector<double>(8, 0.0), 2, 4);
  REQUIRE_THROWS_WITH(hullpoint::radius_candidates(Space(), x4, x4, 1.0, true), Catch::Contains("expected 2 or 3"));
}

namespace {

Rows reference_dual_walk(const Rows& ts, const Rows& st) {
  Rows out(ts.size());
  for (std::size_t i = 0; i < ts.size(); ++i) {
    std::set<int> c(ts[i].begin(), ts[i].end());
    for (int v : ts[i])
      for (int s : st[v]) c.insert(ts[s].begin(), ts[s].end());
    out[i].assign(c.begin(), c.end());
  }
  return out;
}

Rows reference_collocated_walk(const Rows& nl) {
  Rows out(nl.size());
  for (std::size_t i = 0; i < nl.size(); ++i) {
    std::set<int> c(nl[i].begin(), nl[i].end());
    for (int j : nl[i]) c.insert(nl[j].begin(), nl[j].end());
    c.erase(static_cast<int>(i));
    out[i].assign(c.begin(), c.end());
  }
  return out;
}

Rows random_rows(int n, int bound, int max_count, std::mt19937_64& rng) {
  Rows rows(n);
  for (auto& r : rows) {
    const int k = bound == 0 ? 0 : static_cast<int>(rng() % (max_count + 1));
    for (int q = 0; q < k; ++q) r.push_back(static_cast<int>(rng() % bound));  // repeats on purpose
  }
  return rows;
}

// Staggered square lattice: corners (m+1)^2 as targets, cell centres m^2 as
// sources; each corner's previous neighbors are its adjacent cells and each
// cell's its four corners.
void staggered_lists(int m, Rows& corner_to_cell, Rows& cell_to_corner) {
  corner_to_cell.assign((m + 1) * (m + 1), {});
  cell_to_corner.assign(m * m, {});
  for (int cy = 0; cy < m; ++cy)
    for (int cx = 0; cx < m; ++cx) {
      const int cell = cx + m * cy;
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          const int corner = (cx + dx) + (m + 1) * (cy + dy);
          cell_to_corner[cell].push_back(corner);
          corner_to_cell[corner].push_back(cell);
        }
    }
  for (auto& r : corner_to_cell) std::sort(r.begin(), r.end());
  for (auto& r : cell_to_corner) std::sort(r.begin(), r.end());
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("neighbors_of_neighbors on a staggered lattice", "[kernels][candidate_evolution]", Backends) {
  using Space = TestType;
  const int m = 8;
  Rows corner_to_cell, cell_to_corner;
  staggered_lists(m, corner_to_cell, cell_to_corner);
  const auto ts = to_list<Space>(corner_to_cell);
  const auto st = to_list<Space>(cell_to_corner);

  const Rows corners = to_rows(hullpoint::neighbors_of_neighbors(Space(), ts, st));
  const Rows cells = to_rows(hullpoint::neighbors_of_neighbors(Space(), st, ts));
  CHECK(corners == reference_dual_walk(corner_to_cell, cell_to_corner));
  CHECK(cells == reference_dual_walk(cell_to_corner, corner_to_cell));
  // Closed forms away from the edges: a corner reaches the 4 x 4 cells
  // around it, a cell the 4 x 4 corners around it.
  CHECK(corners[4 + (m + 1) * 4].size() == 16u);
  CHECK(cells[3 + m * 3].size() == 16u);
  // Scratch smaller than the rows: the exact slow path gives the same sets.
  CHECK(to_rows(hullpoint::neighbors_of_neighbors<3>(Space(), ts, st)) == corners);
}

TEMPLATE_LIST_TEST_CASE("neighbors_of_neighbors on random lists", "[kernels][candidate_evolution]", Backends) {
  using Space = TestType;
  std::mt19937_64 rng(99);
  for (int trial = 0; trial < 6; ++trial) {
    const int nt = trial == 0 ? 0 : 1 + static_cast<int>(rng() % 300);
    const int ns = trial == 0 ? 0 : 1 + static_cast<int>(rng() % 300);
    const Rows ts_rows = random_rows(nt, ns, 9, rng);
    const Rows st_rows = random_rows(ns, nt, 9, rng);
    const auto ts = to_list<Space>(ts_rows);
    const auto st = to_list<Space>(st_rows);
    const Rows expected = reference_dual_walk(ts_rows, st_rows);
    INFO("trial " << trial << ": " << nt << " targets, " << ns << " sources");
    CHECK(to_rows(hullpoint::neighbors_of_neighbors(Space(), ts, st)) == expected);
    CHECK(to_rows(hullpoint::neighbors_of_neighbors<8>(Space(), ts, st)) == expected);

    const Rows nl_rows = random_rows(nt, nt, 12, rng);
    const auto nl = to_list<Space>(nl_rows);
    const Rows expected_collocated = reference_collocated_walk(nl_rows);
    CHECK(to_rows(hullpoint::neighbors_of_neighbors(Space(), nl)) == expected_collocated);
    CHECK(to_rows(hullpoint::neighbors_of_neighbors<5>(Space(), nl)) == expected_collocated);
  }
}

// Inserts visits into a UniqueIndexSet<Capacity> on the execution space and
// returns its size, overflow flag and sorted content.
template <int Capacity, class Space>
std::vector<int> unique_on_device(const std::vector<int>& visits, int& size, bool& overflow) {
  const auto in = hullpoint::test::to_device<Space>(visits, "hullpoint::test::visits");
  Kokkos::View<int*, typename Space::memory_space> out("hullpoint::test::set", Capacity + 2);
  const int n = static_cast<int>(visits.size());
  Kokkos::parallel_for(
      "hullpoint::test::unique_index_set", Kokkos::RangePolicy<Space>(0, 1), KOKKOS_LAMBDA(int) {
        hullpoint::detail::UniqueIndexSet<Capacity> set;
        for (int k = 0; k < n; ++k) set.insert(in(k));
        set.sort();
        out(0) = set.size;
        out(1) = set.overflow ? 1 : 0;
        for (int k = 0; k < set.size; ++k) out(2 + k) = set.data[k];
      });
  const auto h_out = hullpoint::test::to_host(out);
  size = h_out(0);
  overflow = h_out(1) != 0;
  return std::vector<int>(h_out.data() + 2, h_out.data() + 2 + size);
}

TEMPLATE_LIST_TEST_CASE("UniqueIndexSet: each index once, sorted on request, overflow only past the capacity",
                        "[kernels][candidate_evolution]", Backends) {
  using Space = TestType;
  // Strided indices (lattice layers 1024 and 2^20 apart) and runs of
  // consecutive ones, each inserted three times in scrambled order: the
  // table's probing sees collisions and must neither drop nor repeat one.
  std::vector<int> distinct;
  for (int k = 0; k < 80; ++k) distinct.push_back(1024 * k);
  for (int k = 0; k < 80; ++k) distinct.push_back((k + 1) << 20);
  for (int k = 0; k < 80; ++k) distinct.push_back(5000 + k);
  std::vector<int> visits;
  for (int rep = 0; rep < 3; ++rep) visits.insert(visits.end(), distinct.begin(), distinct.end());
  std::mt19937_64 rng(5);
  std::shuffle(visits.begin(), visits.end(), rng);
  int size = 0;
  bool overflow = true;
  const std::vector<int> held = unique_on_device<256, Space>(visits, size, overflow);
  CHECK_FALSE(overflow);
  std::sort(distinct.begin(), distinct.end());
  CHECK(held == distinct);

  std::vector<int> repeats;  // repeats of held indices never overflow
  for (int rep = 0; rep < 4; ++rep)
    for (int k = 0; k < 8; ++k) repeats.push_back(4096 * k);
  unique_on_device<8, Space>(repeats, size, overflow);
  CHECK_FALSE(overflow);
  CHECK(size == 8);
  repeats.push_back(7);
  unique_on_device<8, Space>(repeats, size, overflow);
  CHECK(overflow);
  CHECK(size == 8);
}

TEMPLATE_LIST_TEST_CASE("neighbors_of_neighbors with strided indices", "[kernels][candidate_evolution]", Backends) {
  using Space = TestType;
  // Both sets numbered so that neighbours lie 512 and 1024 apart, the
  // strides of a lattice's layers: the walk's hash sets must keep them apart.
  const int stride = 512, side = 24, n = stride * side;
  std::mt19937_64 rng(17);
  Rows ts_rows(n), st_rows(n);
  for (int i = 0; i < n; ++i)
    for (int k = -2; k <= 2; ++k) {
      const int a = i + k * stride, b = i + 2 * k * stride + static_cast<int>(rng() % 3);
      if (a >= 0 && a < n) ts_rows[i].push_back(a);
      if (b >= 0 && b < n) st_rows[i].push_back(b);
    }
  for (auto& r : st_rows) {
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
  }
  const auto ts = to_list<Space>(ts_rows);
  const auto st = to_list<Space>(st_rows);
  CHECK(to_rows(hullpoint::neighbors_of_neighbors(Space(), ts, st)) == reference_dual_walk(ts_rows, st_rows));
  CHECK(to_rows(hullpoint::neighbors_of_neighbors(Space(), ts)) == reference_collocated_walk(ts_rows));
}

TEMPLATE_LIST_TEST_CASE("neighbors_of_neighbors past the walk's second-level capacity", "[kernels][candidate_evolution]",
                        Backends) {
  using Space = TestType;
  // Target i reaches sources i..i+9 (mod 12); source v reaches targets
  // 10 v .. 10 v + 9. So every target has 100 distinct second-level targets,
  // more than the walk collects before it falls back to the plain walk.
  const int ns = 12, nt = 10 * ns;
  Rows ts_rows(nt), st_rows(ns);
  for (int i = 0; i < nt; ++i)
    for (int k = 0; k < 10; ++k) ts_rows[i].push_back((i + k) % ns);
  for (int v = 0; v < ns; ++v)
    for (int k = 0; k < 10; ++k) st_rows[v].push_back(10 * v + k);
  for (auto& r : ts_rows) std::sort(r.begin(), r.end());
  std::set<int> second;
  for (int v : ts_rows[0]) second.insert(st_rows[v].begin(), st_rows[v].end());
  REQUIRE(static_cast<int>(second.size()) >
          hullpoint::detail::DualNeighborWalk<typename Space::memory_space>::second_capacity);

  const auto ts = to_list<Space>(ts_rows);
  const auto st = to_list<Space>(st_rows);
  const Rows expected = reference_dual_walk(ts_rows, st_rows);
  CHECK(to_rows(hullpoint::neighbors_of_neighbors(Space(), ts, st)) == expected);
  CHECK(to_rows(hullpoint::neighbors_of_neighbors<4>(Space(), ts, st)) == expected);
  // Every source is reached: the rows are the whole source set.
  CHECK(expected[0].size() == static_cast<std::size_t>(ns));
}

TEMPLATE_LIST_TEST_CASE("neighbors_of_neighbors on a collocated lattice", "[kernels][candidate_evolution]", Backends) {
  using Space = TestType;
  // Square lattice with the 8 surrounding points as neighbors: the walk
  // reaches the 5 x 5 block around an interior point, less the point.
  const int m = 9;
  Rows rows(m * m);
  for (int y = 0; y < m; ++y)
    for (int x = 0; x < m; ++x)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if ((dx || dy) && x + dx >= 0 && x + dx < m && y + dy >= 0 && y + dy < m)
            rows[x + m * y].push_back(x + dx + m * (y + dy));
  const Rows c = to_rows(hullpoint::neighbors_of_neighbors(Space(), to_list<Space>(rows)));
  CHECK(c == reference_collocated_walk(rows));
  CHECK(c[4 + m * 4].size() == 24u);
}

TEMPLATE_LIST_TEST_CASE("neighbors_of_neighbors rejects out-of-range indices", "[kernels][candidate_evolution]",
                        Backends) {
  using Space = TestType;
  const auto ts = to_list<Space>(Rows{{0, 1}, {2}});
  const auto st = to_list<Space>(Rows{{0}, {1}});  // 2 sources, but ts names source 2
  REQUIRE_THROWS_WITH(hullpoint::neighbors_of_neighbors(Space(), ts, st),
                      Catch::Contains("target_to_source holds index 2"));
  REQUIRE_THROWS_WITH(hullpoint::neighbors_of_neighbors(Space(), to_list<Space>(Rows{{1}, {-1}})),
                      Catch::Contains("holds index -1"));
}

TEMPLATE_LIST_TEST_CASE("merge_candidates is the row-wise sorted union", "[kernels][candidate_evolution]", Backends) {
  using Space = TestType;
  std::mt19937_64 rng(3);
  auto sorted_unique = [](Rows rows) {
    for (auto& r : rows) {
      std::set<int> s(r.begin(), r.end());
      r.assign(s.begin(), s.end());
    }
    return rows;
  };
  const Rows a = sorted_unique(random_rows(200, 50, 12, rng));
  const Rows b = sorted_unique(random_rows(200, 50, 12, rng));
  Rows expected(200);
  for (int i = 0; i < 200; ++i) {
    std::set<int> s(a[i].begin(), a[i].end());
    s.insert(b[i].begin(), b[i].end());
    expected[i].assign(s.begin(), s.end());
  }
  CHECK(to_rows(hullpoint::merge_candidates(Space(), to_list<Space>(a), to_list<Space>(b))) == expected);
  REQUIRE_THROWS_WITH(hullpoint::merge_candidates(Space(), to_list<Space>(Rows{{1, 2}, {3, 3}}), to_list<Space>(Rows(2))),
                      Catch::Contains("row 1 of the first list"));
  REQUIRE_THROWS_WITH(hullpoint::merge_candidates(Space(), to_list<Space>(Rows(3)), to_list<Space>(Rows(2))),
                      Catch::Contains("3 and 2 particles"));
}
