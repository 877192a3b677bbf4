// Invariances of the whole selection (P3, T-N4) and determinism (T-N8) on
// random clouds with boundaries, two passes each (isotropic first step,
// then blended with the first result as previous neighbours), collocated
// and dual: identical index sets and status words under rotation,
// translation and uniform scaling, under any relabelling and reordering of
// the inputs, and on every backend.
#include "interior_hull_test_support.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <numeric>
#include <random>

namespace {

using namespace hullpoint::test::hull;

Cloud uniform_cloud(int dim, int n, double side, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, side);
  Cloud c;
  c.dim = dim;
  for (int i = 0; i < n; ++i) {
    double p[3];
    for (int a = 0; a < dim; ++a) p[a] = u(rng);
    c.add(p);
  }
  return c;
}

struct Problem {
  Cloud targets, sources;
  bool collocated = true;
  Lists candidates;
};

Problem make_problem(int dim, bool collocated, unsigned seed) {
  Problem p;
  p.collocated = collocated;
  const int n = dim == 2 ? 450 : 350;
  const double side = dim == 2 ? 17.0 : 7.0, radius = dim == 2 ? 2.4 : 1.9;
  p.targets = uniform_cloud(dim, n, side, seed);
  p.sources = collocated ? p.targets : uniform_cloud(dim, n, side, seed + 1);
  p.candidates = radius_candidates(p.targets, p.sources, radius, collocated);
  return p;
}

// Both passes; the second uses the first's neighbours as previous lists.
template <class Space>
std::pair<Result, Result> two_passes(const Problem& p, const Lists* previous = nullptr) {
  hullpoint::InteriorHullParams params;
  const Cloud* src = p.collocated ? nullptr : &p.sources;
  Result first = run_hull<Space, 128>(p.targets, src, p.candidates, params);
  HostInputs in;
  in.previous = previous ? *previous : first.neighbors;
  Result second = run_hull<Space, 128>(p.targets, src, p.candidates, params, in);
  return {first, second};
}

Cloud transformed(const Cloud& c, const Eigen::Matrix3d& Q, double alpha, const Eigen::Vector3d& t) {
  Cloud out;
  out.dim = c.dim;
  for (int i = 0; i < c.size(); ++i) {
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for (int a = 0; a < c.dim; ++a) x(a) = c[i][a];
    const Eigen::Vector3d y = alpha * (Q * x) + t;
    out.add(y.data());
  }
  return out;
}

void check_same(const Result& a, const Result& b) {
  REQUIRE(a.neighbors.size() == b.neighbors.size());
  int differing = 0;
  for (std::size_t i = 0; i < a.neighbors.size(); ++i)
    if (a.neighbors[i] != b.neighbors[i] || a.status[i] != b.status[i]) {
      ++differing;
      INFO("particle " << i);
      CHECK(a.neighbors[i] == b.neighbors[i]);
      CHECK(a.status[i] == b.status[i]);
    }
  CHECK(differing == 0);
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("T-N4 rotation translation and uniform scaling leave the sets unchanged", "[kernel][interior_hull]", Backends) {
  using Space = TestType;
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int dim : {2, 3})
    for (bool collocated : {true, false}) {
      const Problem p = make_problem(dim, collocated, 400u + dim + (collocated ? 0u : 10u));
      const auto ref = two_passes<Space>(p);
      for (int t = 0; t < 3; ++t) {
        Eigen::Matrix3d Q = Eigen::Matrix3d::Identity();
        if (dim == 2) {
          const double th = 3.0 * u(rng);
          Q.topLeftCorner<2, 2>() << std::cos(th), -std::sin(th), std::sin(th), std::cos(th);
        } else {
          Eigen::Matrix3d g;
          for (int r = 0; r < 3; ++r)
            for (int s = 0; s < 3; ++s) g(r, s) = u(rng);
          Q = Eigen::HouseholderQR<Eigen::Matrix3d>(g).householderQ();
        }
        const double alpha = t == 0 ? 1.0 : (t == 1 ? 3.7 : 1.0 / 7.0);
        Eigen::Vector3d shift = Eigen::Vector3d::Zero();
        for (int a = 0; a < dim; ++a) shift(a) = 40.0 * u(rng);
        Problem q = p;
        q.targets = transformed(p.targets, Q, alpha, shift);
        q.sources = collocated ? q.targets : transformed(p.sources, Q, alpha, shift);
        INFO("dim " << dim << " collocated " << collocated << " transform " << t);
        const auto got = two_passes<Space>(q, &ref.first.neighbors);
        check_same(ref.first, got.first);
        check_same(ref.second, got.second);
      }
    }
}

TEMPLATE_LIST_TEST_CASE("T-N8 relabelling and reordering the inputs permutes the result and every backend agrees", "[kernel][interior_hull]", Backends) {
  using Space = TestType;
  for (int dim : {2, 3})
    for (bool collocated : {true, false}) {
      const Problem p = make_problem(dim, collocated, 500u + dim + (collocated ? 0u : 10u));
      const auto ref = two_passes<Space>(p);
#ifdef KOKKOS_ENABLE_SERIAL
      {  // the same answer on the serial backend
        const auto serial = two_passes<Kokkos::Serial>(p);
        check_same(ref.first, serial.first);
        check_same(ref.second, serial.second);
      }
#endif
      std::mt19937 rng(9u + dim);
      const int nt = p.targets.size(), ns = p.sources.size();
      std::vector<int> pt(nt), ps(ns);
      std::iota(pt.begin(), pt.end(), 0);
      std::shuffle(pt.begin(), pt.end(), rng);  // old target i -> new pt[i]
      if (collocated) ps = pt;
      else {
        std::iota(ps.begin(), ps.end(), 0);
        std::shuffle(ps.begin(), ps.end(), rng);
      }
      Problem q;
      q.collocated = collocated;
      q.targets.dim = q.sources.dim = dim;
      q.targets.x.resize(p.targets.x.size());
      q.sources.x.resize(p.sources.x.size());
      for (int i = 0; i < nt; ++i)
        for (int a = 0; a < dim; ++a) q.targets.x[pt[i] * dim + a] = p.targets[i][a];
      for (int j = 0; j < ns; ++j)
        for (int a = 0; a < dim; ++a) q.sources.x[ps[j] * dim + a] = p.sources[j][a];
      if (collocated) q.sources = q.targets;
      auto permute = [&](const Lists& lists) {
        Lists out(nt);
        for (int i = 0; i < nt; ++i) {
          for (int j : lists[i]) out[pt[i]].push_back(ps[j]);
          std::shuffle(out[pt[i]].begin(), out[pt[i]].end(), rng);
        }
        return out;
      };
      q.candidates = permute(p.candidates);
      const Lists prev = permute(ref.first.neighbors);
      const auto got = two_passes<Space>(q, &prev);
      for (int pass = 0; pass < 2; ++pass) {
        const Result& a = pass == 0 ? ref.first : ref.second;
        const Result& b = pass == 0 ? got.first : got.second;
        int differing = 0;
        for (int i = 0; i < nt; ++i) {
          std::vector<int> expected;
          for (int j : a.neighbors[i]) expected.push_back(ps[j]);
          if (sorted(expected) != b.neighbors[pt[i]] || a.status[i] != b.status[pt[i]]) {
            ++differing;
            INFO("dim " << dim << " collocated " << collocated << " pass " << pass << " particle " << i);
            CHECK(sorted(expected) == b.neighbors[pt[i]]);
            CHECK(a.status[i] == b.status[pt[i]]);
          }
        }
        CHECK(differing == 0);
      }
    }
}
