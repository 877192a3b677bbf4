// Interior-hull selection on lattices with exact answers (METHOD 2.10):
// T-N2 staggered lattices, T-N3 collocated lattices (on-facet points with
// tau > 0), T-N5 homogeneous deformation, T-N6 boundary patches, T-N7 the
// surface flag, plus symmetry mirror images.
#include "interior_hull_test_support.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <algorithm>
#include <cmath>
#include <limits>

namespace {

using namespace hullpoint::test::hull;
namespace status = hullpoint::neighbor_status;

// Indices of the points of `c` at the given positions (exact match within 1e-9).
std::vector<int> find_points(const Cloud& c, const std::vector<std::vector<double>>& pts) {
  std::vector<int> out;
  for (const auto& p : pts) {
    int found = -1;
    for (int j = 0; j < c.size(); ++j)
      if (dist2(c[j], p.data(), c.dim) < 1e-18) found = j;
    REQUIRE(found >= 0);
    out.push_back(found);
  }
  return sorted(out);
}

int find_point(const Cloud& c, std::vector<double> p) { return find_points(c, {p})[0]; }

// Staggered square lattice: stress points at integer corners, velocity
// points at cell centres, both in [-m, m]^dim (centres inside).
struct Staggered {
  Cloud stress, velocity;
};
Staggered staggered(int dim, int m) {
  Staggered s;
  s.stress.dim = s.velocity.dim = dim;
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j)
      for (int k = (dim == 3 ? -m : 0); k <= (dim == 3 ? m : 0); ++k) {
        const double p[3] = {double(i), double(j), double(k)};
        s.stress.add(p);
        if (i < m && j < m && (dim == 2 || k < m)) {
          const double q[3] = {i + 0.5, j + 0.5, k + 0.5};
          s.velocity.add(q);
        }
      }
  return s;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("T-N2 staggered lattices select the 4 and 8 cell neighbours", "[kernel][interior_hull]", Backends) {
  using Space = TestType;
  hullpoint::InteriorHullParams params;  // defaults; first step: isotropic
  {
    auto s = staggered(2, 5);
    const int is = find_point(s.stress, {0.0, 0.0});
    const int iv = find_point(s.velocity, {0.5, 0.5});
    // Stress point: the 4 diagonal velocity points.
    auto rs = run_hull<Space>(s.stress, &s.velocity, radius_candidates(s.stress, s.velocity, 3.0, false), params);
    CHECK(rs.neighbors[is] == find_points(s.velocity, {{-0.5, -0.5}, {-0.5, 0.5}, {0.5, -0.5}, {0.5, 0.5}}));
    CHECK(rs.status[is] == status::ok);
    // Velocity point: the 4 corners of its cell.
    auto rv = run_hull<Space>(s.velocity, &s.stress, radius_candidates(s.velocity, s.stress, 3.0, false), params);
    CHECK(rv.neighbors[iv] == find_points(s.stress, {{0, 0}, {1, 0}, {0, 1}, {1, 1}}));
    CHECK(rv.status[iv] == status::ok);
  }
  {
    auto s = staggered(3, 3);
    const int is = find_point(s.stress, {0.0, 0.0, 0.0});
    auto rs = run_hull<Space>(s.stress, &s.velocity, radius_candidates(s.stress, s.velocity, 2.0, false), params);
    std::vector<std::vector<double>> corners;
    for (double a : {-0.5, 0.5})
      for (double b : {-0.5, 0.5})
        for (double c : {-0.5, 0.5}) corners.push_back({a, b, c});
    CHECK(rs.neighbors[is] == find_points(s.velocity, corners));
    CHECK(rs.status[is] == status::ok);
  }
}

TEMPLATE_LIST_TEST_CASE("T-N3 collocated lattices keep on-facet points: square 8 hexagonal 6 cubic 26", "[kernel][interior_hull]", Backends) {
  using Space = TestType;
  hullpoint::InteriorHullParams params;
  {
    Cloud c;
    for (int i = -4; i <= 4; ++i)
      for (int j = -4; j <= 4; ++j) c.add({double(i), double(j)});
    const int i0 = find_point(c, {0, 0});
    auto r = run_hull<Space>(c, nullptr, radius_candidates(c, c, 3.0, true), params);
    CHECK(r.neighbors[i0] == find_points(c, {{-1, -1}, {-1, 0}, {-1, 1}, {0, -1}, {0, 1}, {1, -1}, {1, 0}, {1, 1}}));
    CHECK(r.status[i0] == status::ok);
  }
  {
    Cloud c;
    for (int i = -5; i <= 5; ++i)
      for (int j = -5; j <= 5; ++j) c.add({i + 0.5 * j, j * std::sqrt(3.0) / 2});
    const int i0 = find_point(c, {0, 0});
    auto r = run_hull<Space>(c, nullptr, radius_candidates(c, c, 2.5, true), params);
    REQUIRE(r.neighbors[i0].size() == 6);
    for (int j : r.neighbors[i0]) CHECK(std::abs(dist2(c[j], c[i0], 2) - 1.0) < 1e-12);
    CHECK(r.status[i0] == status::ok);
  }
  {
    Cloud c;
    c.dim = 3;
    for (int i = -3; i <= 3; ++i)
      for (int j = -3; j <= 3; ++j)
        for (int k = -3; k <= 3; ++k) c.add({double(i), double(j), double(k)});
    const int i0 = find_point(c, {0, 0, 0});
    auto r = run_hull<Space>(c, nullptr, radius_candidates(c, c, 2.0, true), params);
    REQUIRE(r.neighbors[i0].size() == 26);
    for (int j : r.neighbors[i0]) CHECK(dist2(c[j], c[i0], 3) <= 3.0 + 1e-12);
    CHECK(r.status[i0] == status::ok);
  }
}

namespace {

// The staggered lattice deformed by F (row-major 2x2), the target the
// stress point at the origin, its previous neighbours the 4 undeformed cell
// neighbours carried affinely, candidates every velocity point within
// `radius` undeformed spacings (carried affinely as well).
struct Deformed {
  Cloud target, velocity;
  Lists candidates, previous;
};
Deformed deformed_lattice(const std::array<double, 4>& F, double radius = 4.0) {
  auto s = staggered(2, 12);
  Deformed d;
  d.target.add({0.0, 0.0});
  d.velocity.dim = 2;
  d.candidates.resize(1);
  d.previous.resize(1);
  for (int j = 0; j < s.velocity.size(); ++j) {
    const double* p = s.velocity[j];
    d.velocity.add({F[0] * p[0] + F[1] * p[1], F[2] * p[0] + F[3] * p[1]});
    if (p[0] * p[0] + p[1] * p[1] <= radius * radius) d.candidates[0].push_back(j);
    if (std::abs(p[0]) == 0.5 && std::abs(p[1]) == 0.5) d.previous[0].push_back(j);
  }
  return d;
}

template <class Space>
std::vector<int> deformed_selection(const Deformed& d, double blend, bool isotropic) {
  hullpoint::InteriorHullParams params;
  params.blend = blend;
  HostInputs in;
  if (!isotropic) in.previous = d.previous;
  const Result r = run_hull<Space, 256>(d.target, &d.velocity, d.candidates, params, in);
  INFO("status " << hullpoint::neighbor_status::describe(r.status[0]));
  CHECK((r.status[0] & ~status::surface) == status::ok);
  return r.neighbors[0];
}

double mean_distance(const Deformed& d, const std::vector<int>& nb) {
  double s = 0.0;
  for (int j : nb) s += std::sqrt(dist2(d.velocity[j], d.target[0], 2));
  return s / static_cast<double>(nb.size());
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("T-N5 compression counts isotropic blend and full normalisation", "[kernel][interior_hull]", Backends) {
  using Space = TestType;
  // METHOD 2.10 reference: lambda = 0.5, 0.25, 0.1 -> isotropic 8, 12, 16;
  // blend 4, 4, 8; full 4, 4, 4. The reference candidate set is not stated;
  // candidates within 4 undeformed spacings reproduce the table exactly.
  const double lambdas[3] = {0.5, 0.25, 0.1};
  const std::size_t iso[3] = {8, 12, 16}, blend[3] = {4, 4, 8}, full[3] = {4, 4, 4};
  for (int k = 0; k < 3; ++k) {
    const Deformed d = deformed_lattice({1.0, 0.0, 0.0, lambdas[k]}, 4.0);
    INFO("lambda " << lambdas[k]);
    CHECK(deformed_selection<Space>(d, 0.75, true).size() == iso[k]);
    CHECK(deformed_selection<Space>(d, 0.75, false).size() == blend[k]);
    const auto f = deformed_selection<Space>(d, 1.0, false);
    CHECK(f.size() == full[k]);
    CHECK(f == sorted(d.previous[0]));  // (P4): full normalisation keeps the set
  }
  // With an unbounded candidate set the isotropic count is the exact
  // Delaunay degree: the bisectors of O and the column points (0.5, y_m),
  // y_m = lambda (m + 1/2), cross the y axis at f(y) = 1/(8y) + y/2; the
  // quadrant's column contributes m = 0 .. argmin_m f(y_m), i.e. 2, 3, 6
  // points -> 8, 12, 24. The blend and full counts do not change.
  const std::size_t iso_unbounded[3] = {8, 12, 24};
  for (int k = 0; k < 3; ++k) {
    const Deformed d = deformed_lattice({1.0, 0.0, 0.0, lambdas[k]}, 8.0);
    INFO("lambda " << lambdas[k] << ", candidates within 8 spacings");
    CHECK(deformed_selection<Space>(d, 0.75, true).size() == iso_unbounded[k]);
    CHECK(deformed_selection<Space>(d, 0.75, false).size() == blend[k]);
    CHECK(deformed_selection<Space>(d, 1.0, false).size() == full[k]);
  }
}

TEMPLATE_LIST_TEST_CASE("T-N5 shear mean neighbour distance blend and full normalisation", "[kernel][interior_hull]", Backends) {
  using Space = TestType;
  // METHOD 2.10 reference (2 decimals): gamma = 1, 3 -> blend 0.81, 1.23;
  // full 0.81, 1.59, full exactly [sqrt((1+g)^2+1) + sqrt((1-g)^2+1)]/4.
  const double gammas[2] = {1.0, 3.0}, blend[2] = {0.81, 1.23};
  for (int k = 0; k < 2; ++k) {
    const double g = gammas[k];
    const Deformed d = deformed_lattice({1.0, g, 0.0, 1.0});
    INFO("gamma " << g);
    const auto f = deformed_selection<Space>(d, 1.0, false);
    CHECK(f == sorted(d.previous[0]));
    CHECK(std::abs(mean_distance(d, f) - (std::sqrt((1 + g) * (1 + g) + 1) + std::sqrt((1 - g) * (1 - g) + 1)) / 4) <
          1e-12);
    const auto b = deformed_selection<Space>(d, 0.75, false);
    CHECK(std::abs(mean_distance(d, b) - blend[k]) < 0.005);
  }
}

TEMPLATE_LIST_TEST_CASE("P4 full normalisation never switches neighbours under random deformations", "[kernel][interior_hull]", Backends) {
  using Space = TestType;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int t = 0; t < 20; ++t) {
    std::array<double, 4> F{1.0 + 0.8 * u(rng), 2.0 * u(rng), 2.0 * u(rng), 1.0 + 0.8 * u(rng)};
    if (std::abs(F[0] * F[3] - F[1] * F[2]) < 0.05) continue;
    const Deformed d = deformed_lattice(F);
    INFO("F " << F[0] << " " << F[1] << " " << F[2] << " " << F[3]);
    CHECK(deformed_selection<Space>(d, 1.0, false) == sorted(d.previous[0]));
  }
}

namespace {

// T-N6 (a): stress point at the origin on the flat boundary y = 0 of a
// staggered half-plane; 10 x 5 velocity points below it; shielding: the
// boundary stress points within 2.5 spacings.
struct HalfPlane {
  Cloud stress, velocity;
  Lists candidates, shielding, previous;
};
HalfPlane half_plane() {
  HalfPlane h;
  h.velocity.dim = 2;
  h.stress.add({0.0, 0.0});
  for (int k : {-2, -1, 1, 2}) h.stress.add({double(k), 0.0});
  h.candidates.resize(h.stress.size());
  h.shielding.resize(h.stress.size());
  h.previous.resize(h.stress.size());
  for (int m = 0; m < 5; ++m)
    for (int k = -5; k < 5; ++k) {
      if (m == 0 && (k == -1 || k == 0)) h.previous[0].push_back(h.velocity.size());
      h.candidates[0].push_back(h.velocity.size());
      h.velocity.add({k + 0.5, -(m + 0.5)});
    }
  h.shielding[0] = {1, 2, 3, 4};
  return h;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("T-N6 flat half-plane: augmentation leaves the 2 adjacent velocity points", "[kernel][interior_hull]", Backends) {
  using Space = TestType;
  const HalfPlane h = half_plane();
  const auto adjacent = find_points(h.velocity, {{-0.5, -0.5}, {0.5, -0.5}});
  hullpoint::InteriorHullParams bare;
  bare.shield_boundary = false;
  bare.rank = hullpoint::RankRequirement::none;
  {  // without augmentation: the whole first row, and the surface flag
    const Result r = run_hull<Space>(h.stress, &h.velocity, h.candidates, bare);
    std::vector<int> row;
    for (int k = 0; k < 10; ++k) row.push_back(k);
    CHECK(r.neighbors[0] == row);
    CHECK(r.status[0] == status::surface);
  }
  // With augmentation, triggered by the surface test or by the flag, with
  // the normal from (N10) or given, for d_g = 0.25, 0.5, 1 spacings
  // (previous neighbours give sqrt(lambda_max) = 0.5).
  for (double beta : {0.5, 1.0, 2.0})
    for (int variant = 0; variant < 3; ++variant) {
      hullpoint::InteriorHullParams params;
      params.ghost_distance_factor = beta;
      HostInputs in;
      in.shielding = h.shielding;
      in.previous = h.previous;
      if (variant >= 1) in.flags = {hullpoint::flags::boundary, 0, 0, 0, 0};
      if (variant == 2) in.normals = {0, 1, 0, 1, 0, 1, 0, 1, 0, 1};
      const Result r = run_hull<Space>(h.stress, &h.velocity, h.candidates, params, in);
      INFO("beta " << beta << " variant " << variant << " status " << hullpoint::neighbor_status::describe(r.status[0]));
      CHECK(r.neighbors[0] == adjacent);
      CHECK(r.status[0] == status::surface);
    }
  // Without previous lists the ghost sits at beta times the nearest candidate distance (0.707).
  for (double dg : {0.25, 0.5, 1.0}) {
    hullpoint::InteriorHullParams params;
    params.ghost_distance_factor = dg / std::sqrt(0.5);
    HostInputs in;
    in.shielding = h.shielding;
    const Result r = run_hull<Space>(h.stress, &h.velocity, h.candidates, params, in);
    INFO("d_g " << dg);
    CHECK(r.neighbors[0] == adjacent);
  }
}

TEMPLATE_LIST_TEST_CASE("T-N6 convex corner: shielding keeps far corners the ghost leaves one then the rank fallback", "[kernel][interior_hull]", Backends) {
  using Space = TestType;
  // Stress point at the corner (0, 0) of a quarter plane; 6 x 6 velocity
  // points (k + 0.5, m + 0.5); boundary stress points within 2.5 spacings shield.
  Cloud stress, velocity;
  stress.add({0.0, 0.0});
  for (int k : {1, 2}) {
    stress.add({double(k), 0.0});
    stress.add({0.0, double(k)});
  }
  Lists candidates(stress.size()), shielding(stress.size());
  for (int k = 0; k < 6; ++k)
    for (int m = 0; m < 6; ++m) {
      candidates[0].push_back(velocity.size());
      velocity.add({k + 0.5, m + 0.5});
    }
  shielding[0] = {1, 2, 3, 4};
  const int near = find_point(velocity, {0.5, 0.5});
  {  // shielding alone (no ghost): the far corner points stay
    hullpoint::InteriorHullParams params;
    params.add_ghost = false;
    params.rank = hullpoint::RankRequirement::none;
    HostInputs in;
    in.shielding = shielding;
    const auto nb = run_hull<Space>(stress, &velocity, candidates, params, in).neighbors[0];
    for (int j : find_points(velocity, {{0.5, 0.5}, {5.5, 0.5}, {0.5, 5.5}, {5.5, 5.5}}))
      CHECK(std::find(nb.begin(), nb.end(), j) != nb.end());
  }
  for (double dg : {0.25, 0.5, 1.0}) {
    INFO("d_g " << dg);
    hullpoint::InteriorHullParams params;
    params.ghost_distance_factor = dg / std::sqrt(0.5);
    HostInputs in;
    in.shielding = shielding;
    params.rank = hullpoint::RankRequirement::none;  // the ghost leaves only (0.5, 0.5)
    Result r = run_hull<Space>(stress, &velocity, candidates, params, in);
    CHECK(r.neighbors[0] == std::vector<int>{near});
    CHECK(r.status[0] == status::surface);
    // Rank fallback: the next distance shell, (1.5, 0.5) and (0.5, 1.5) together.
    for (auto req : {hullpoint::RankRequirement::linear, hullpoint::RankRequirement::affine}) {
      params.rank = req;
      r = run_hull<Space>(stress, &velocity, candidates, params, in);
      CHECK(r.neighbors[0] == find_points(velocity, {{0.5, 0.5}, {1.5, 0.5}, {0.5, 1.5}}));
      CHECK(r.status[0] == (status::surface | status::fallback_used));
    }
  }
}

TEMPLATE_LIST_TEST_CASE("T-N6 jittered curved half-plane: augmentation leaves the 2 adjacent velocity points", "[kernel][interior_hull]", Backends) {
  using Space = TestType;
  // The staggered half-plane bent onto a circle of radius 12 (convex
  // boundary), velocity points jittered by up to 0.05 spacings.
  const double R = 12.0;
  auto bend = [&](double x, double y) {
    return std::vector<double>{(R + y) * std::sin(x / R), (R + y) * std::cos(x / R) - R};
  };
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  Cloud stress, velocity;
  stress.add(bend(0, 0).data());
  for (int k : {-2, -1, 1, 2}) stress.add(bend(k, 0).data());
  Lists candidates(stress.size()), shielding(stress.size());
  shielding[0] = {1, 2, 3, 4};
  for (int m = 0; m < 5; ++m)
    for (int k = -5; k < 5; ++k) {
      auto p = bend(k + 0.5 + u(rng), -(m + 0.5) + u(rng));
      candidates[0].push_back(velocity.size());
      velocity.add(p.data());
    }
  const std::vector<int> adjacent{4, 5};  // first row, x = -0.5 and 0.5 before bending
  double nearest = 1e300;
  for (int j = 0; j < velocity.size(); ++j) nearest = std::min(nearest, std::sqrt(dist2(velocity[j], stress[0], 2)));
  hullpoint::InteriorHullParams bare;
  bare.shield_boundary = false;
  bare.rank = hullpoint::RankRequirement::none;
  const auto without = run_hull<Space>(stress, &velocity, candidates, bare).neighbors[0];
  INFO("without augmentation: " << without.size() << " neighbours");
  CHECK(without.size() >= 5);
  for (double dg : {0.25, 0.5, 1.0}) {
    INFO("d_g " << dg);
    hullpoint::InteriorHullParams params;
    params.ghost_distance_factor = dg / nearest;
    HostInputs in;
    in.shielding = shielding;
    const Result r = run_hull<Space>(stress, &velocity, candidates, params, in);
    CHECK(r.neighbors[0] == adjacent);
    CHECK(r.status[0] == status::surface);
  }
}

TEMPLATE_LIST_TEST_CASE("T-N7 surface flag marks the outer layer of lattice blocks", "[kernel][interior_hull]", Backends) {
  using Space = TestType;
  hullpoint::InteriorHullParams params;
  for (int dim : {2, 3}) {
    // Collocated block.
    Cloud c;
    c.dim = dim;
    const int m = dim == 2 ? 8 : 5;
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j)
        for (int k = 0; k < (dim == 3 ? m : 1); ++k) {
          const double q[3] = {double(i), double(j), double(k)};
          c.add(q);  // the first dim coordinates
        }
    const Result r = run_hull<Space>(c, nullptr, radius_candidates(c, c, dim == 2 ? 2.5 : 1.8, true), params);
    for (int p = 0; p < c.size(); ++p) {
      bool outer = false;
      for (int a = 0; a < dim; ++a) outer = outer || c[p][a] == 0 || c[p][a] == m - 1;
      INFO("dim " << dim << " point " << c[p][0] << " " << c[p][1]);
      CHECK(((r.status[p] & status::surface) != 0) == outer);
    }
    // Staggered block: the stress points of the outer layer are exposed; no velocity point is.
    auto s = staggered(dim, dim == 2 ? 4 : 2);
    const double edge = dim == 2 ? 4 : 2;
    const Result rs = run_hull<Space>(s.stress, &s.velocity, radius_candidates(s.stress, s.velocity, 3.0, false), params);
    for (int p = 0; p < s.stress.size(); ++p) {
      bool outer = false;
      for (int a = 0; a < dim; ++a) outer = outer || std::abs(s.stress[p][a]) == edge;
      CHECK(((rs.status[p] & status::surface) != 0) == outer);
    }
    const Result rv = run_hull<Space>(s.velocity, &s.stress, radius_candidates(s.velocity, s.stress, 3.0, false), params);
    for (int p = 0; p < s.velocity.size(); ++p) CHECK((rv.status[p] & status::surface) == 0);
  }
}

TEMPLATE_LIST_TEST_CASE("Symmetry mirror images enclose targets on the planes", "[kernel][interior_hull]", Backends) {
  using Space = TestType;
  // Staggered quarter plane x, y >= 0 with symmetry planes x = 0 and y = 0.
  Cloud stress, velocity;
  for (int i = 0; i <= 6; ++i)
    for (int j = 0; j <= 6; ++j) {
      stress.add({double(i), double(j)});
      if (i < 6 && j < 6) velocity.add({i + 0.5, j + 0.5});
    }
  const auto cand = radius_candidates(stress, velocity, 3.0, false);
  hullpoint::InteriorHullParams params;
  HostInputs in;
  in.planes = hullpoint::flags::symmetry_x | hullpoint::flags::symmetry_y;
  const Result r = run_hull<Space>(stress, &velocity, cand, params, in);
  // The corner: its one real cell neighbour, enclosed by the images: no fallback.
  const int corner = find_point(stress, {0, 0});
  CHECK(r.neighbors[corner] == find_points(velocity, {{0.5, 0.5}}));
  CHECK(r.status[corner] == status::ok);
  // On the plane x = 0: the two real cell neighbours.
  const int edge = find_point(stress, {0, 3});
  CHECK(r.neighbors[edge] == find_points(velocity, {{0.5, 2.5}, {0.5, 3.5}}));
  CHECK(r.status[edge] == status::ok);
  // Interior stress points are unaffected.
  const int inner = find_point(stress, {3, 3});
  CHECK(r.neighbors[inner] == find_points(velocity, {{2.5, 2.5}, {2.5, 3.5}, {3.5, 2.5}, {3.5, 3.5}}));
}


namespace {

// kappa of the centred, W1-weighted moment matrix of the affine fit (M4)
// over the selected sources of target 0, computed here independently.
double affine_condition(const Cloud& target, const Cloud& sources, const std::vector<int>& selected) {
  double W = 0.0, m[2] = {0.0, 0.0}, C[2][2] = {{0.0, 0.0}, {0.0, 0.0}};
  std::vector<std::array<double, 3>> d;  // offset and weight
  for (int j : selected) {
    const double x = sources[j][0] - target[0][0], y = sources[j][1] - target[0][1];
    d.push_back({x, y, 1.0 / (x * x + y * y)});
    W += d.back()[2];
    m[0] += d.back()[2] * x;
    m[1] += d.back()[2] * y;
  }
  for (const auto& e : d) {
    const double v[2] = {e[0] - m[0] / W, e[1] - m[1] / W};
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) C[a][b] += e[2] * v[a] * v[b];
  }
  const double tr = C[0][0] + C[1][1], det = C[0][0] * C[1][1] - C[0][1] * C[1][0];
  const double disc = std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
  const double lo = 0.5 * tr - disc, hi = 0.5 * tr + disc;
  return lo > 0.0 ? hi / lo : std::numeric_limits<double>::infinity();
}

}  // namespace

// A free-surface target (InteriorHullParams::affine_target_flags) whose hull
// keeps a first layer that is nearly flat (depths 0.5 and 0.47): its affine
// fit would extrapolate the intercept through kappa ~ 5e3. The fallback adds
// the second layer until kappa <= affine_target_max_condition; an unflagged
// target keeps the one layer, which its linear fit can carry.
TEMPLATE_LIST_TEST_CASE("affine targets: a nearly flat first layer gets the second layer", "[kernel][interior_hull]", Backends) {
  using Space = TestType;
  Cloud target, sources;
  target.add({0.0, 0.0});
  for (double x : {-1.5, 1.5}) sources.add({x, -0.47});
  for (double x : {-0.5, 0.5}) sources.add({x, -0.5});
  for (double x : {-0.5, 0.5}) sources.add({x, -1.5});
  const std::vector<int> first_layer = {0, 1, 2, 3};
  const Lists candidates = {{0, 1, 2, 3, 4, 5}};
  REQUIRE(affine_condition(target, sources, first_layer) > 1e3);
  hullpoint::InteriorHullParams params;
  params.shield_boundary = false;
  params.affine_target_flags = hullpoint::flags::free_surface;
  REQUIRE(params.affine_target_max_condition <= 10.0);
  HostInputs in;
  in.flags = {hullpoint::flags::boundary | hullpoint::flags::free_surface};
  const Result r = run_hull<Space>(target, &sources, candidates, params, in);
  INFO("selected " << r.neighbors[0].size() << ", status " << hullpoint::neighbor_status::describe(r.status[0]));
  CHECK(r.neighbors[0] == std::vector<int>{0, 1, 2, 3, 4, 5});
  CHECK(affine_condition(target, sources, r.neighbors[0]) <= params.affine_target_max_condition);
  in.flags = {hullpoint::flags::boundary};
  const Result bare = run_hull<Space>(target, &sources, candidates, params, in);
  CHECK(bare.neighbors[0] == first_layer);
}
