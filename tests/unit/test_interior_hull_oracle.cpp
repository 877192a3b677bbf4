// Interior-hull selection against Qhull (libqhull_r) on random clouds:
// T-N1 isotropic selection = Delaunay neighbours for enclosed targets (P1),
// the surface flag = "origin not inside the candidates' hull", the pure
// hull rule (N7) for powers p = 1.5, 2, 3 against Qhull's hull of the
// inverted points, and the blended anisotropic scaling (N2-N5) against a
// Delaunay triangulation of the independently (Eigen) scaled points.
// Sets must agree exactly; the clouds are in general position.
#include "interior_hull_test_support.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <random>

namespace {

using namespace hullpoint::test::hull;
namespace status = hullpoint::neighbor_status;

// One target per cloud, each cloud's points its candidates. Every fifth
// cloud lies in a cone (i then sits on or outside its candidates' hull).
struct Batch {
  Cloud targets, sources;
  Lists candidates;
};

Batch random_batch(int dim, int nclouds, int mmin, int mmax, unsigned seed, double stretch = 1.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Batch b;
  b.targets.dim = b.sources.dim = dim;
  b.candidates.resize(nclouds);
  for (int c = 0; c < nclouds; ++c) {
    double centre[3];
    for (int a = 0; a < dim; ++a) centre[a] = 50.0 * u(rng);
    b.targets.add(centre);
    const int m = mmin + static_cast<int>(rng() % static_cast<unsigned>(mmax - mmin + 1));
    const bool cone = c % 5 == 4;
    // Random linear stretch of the cloud (anisotropic point distributions).
    Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
    if (stretch != 1.0) {
      Eigen::Matrix3d g;
      for (int r = 0; r < 3; ++r)
        for (int s = 0; s < 3; ++s) g(r, s) = u(rng);
      Eigen::Matrix3d q = Eigen::HouseholderQR<Eigen::Matrix3d>(g).householderQ();
      Eigen::Vector3d l(1.0, std::pow(stretch, 0.5 * (u(rng) + 1.0)), stretch);
      F = q * l.asDiagonal() * q.transpose();
    }
    for (int k = 0; k < m; ++k) {
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      double r2;
      do {
        for (int a = 0; a < dim; ++a) p(a) = u(rng);
        r2 = p.head(dim).squaredNorm();
      } while (r2 > 1.0 || r2 < 1e-4);
      if (cone) p(0) = std::abs(p(0)) + 0.05;
      Eigen::Vector3d q = F * p;
      double x[3];
      for (int a = 0; a < dim; ++a) x[a] = centre[a] + q(a);
      b.candidates[c].push_back(b.sources.size());
      b.sources.add(x);
    }
  }
  return b;
}

// Rows of the cloud's candidate offsets x_j - x_i.
std::vector<double> offsets(const Batch& b, int c) {
  std::vector<double> out;
  for (int j : b.candidates[c])
    for (int a = 0; a < b.targets.dim; ++a) out.push_back(b.sources[j][a] - b.targets[c][a]);
  return out;
}

// Qhull Delaunay neighbours of the origin among {0} U pts, as source indices.
std::vector<int> delaunay_of_origin(int dim, const std::vector<double>& pts, const std::vector<int>& ids) {
  std::vector<double> all(dim, 0.0);
  all.insert(all.end(), pts.begin(), pts.end());
  std::vector<int> out;
  for (int k : delaunay_neighbors(dim, all, 0)) out.push_back(k < 1 ? -1 : ids[k - 1]);
  return sorted(out);
}

template <class Space>
void check_delaunay(int dim, int nclouds, int mmin, int mmax, unsigned seed) {
  const Batch b = random_batch(dim, nclouds, mmin, mmax, seed);
  hullpoint::InteriorHullParams params;  // defaults; no previous lists: isotropic
  const Result r = run_hull<Space>(b.targets, &b.sources, b.candidates, params);
  int enclosed = 0, exposed = 0;
  for (int c = 0; c < nclouds; ++c) {
    const std::vector<double> x = offsets(b, c);
    bool inside = false;
    hull_vertices(dim, x, 1e-9, inside);
    INFO("cloud " << c << " with " << b.candidates[c].size() << " candidates, status "
                  << hullpoint::neighbor_status::describe(r.status[c]));
    CHECK(((r.status[c] & status::surface) != 0) == !inside);
    if (!inside) {
      ++exposed;
      continue;
    }
    ++enclosed;
    CHECK(r.neighbors[c] == delaunay_of_origin(dim, x, b.candidates[c]));
    CHECK(r.status[c] == status::ok);
  }
  CHECK(enclosed >= 1000);
  CHECK(exposed >= 100);
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("T-N1 isotropic selection equals Qhull Delaunay neighbours in 2D", "[kernel][interior_hull][qhull]", Backends) {
  check_delaunay<TestType>(2, 1300, 6, 40, 101u);
}

TEMPLATE_LIST_TEST_CASE("T-N1 isotropic selection equals Qhull Delaunay neighbours in 3D", "[kernel][interior_hull][qhull]", Backends) {
  check_delaunay<TestType>(3, 1300, 12, 64, 102u);
}

TEMPLATE_LIST_TEST_CASE("N7 hull rule equals Qhull hull vertices of the inverted points for p = 1.5 2 3", "[kernel][interior_hull][qhull]", Backends) {
  using Space = TestType;
  for (int dim : {2, 3}) {
    const Batch b = random_batch(dim, 400, dim == 2 ? 5 : 8, dim == 2 ? 30 : 60, 200u + dim);
    for (double p : {1.5, 2.0, 3.0}) {
      hullpoint::InteriorHullParams params;
      params.power = p;
      params.shield_boundary = false;  // the bare rule, enclosed or not
      params.rank = hullpoint::RankRequirement::none;
      const Result r = run_hull<Space>(b.targets, &b.sources, b.candidates, params);
      for (int c = 0; c < b.targets.size(); ++c) {
        std::vector<double> y = offsets(b, c);
        for (std::size_t k = 0; k < y.size(); k += dim) {
          double r2 = 0.0;
          for (int a = 0; a < dim; ++a) r2 += y[k + a] * y[k + a];
          for (int a = 0; a < dim; ++a) y[k + a] /= std::pow(r2, 0.5 * p);
        }
        bool inside = false;
        std::vector<int> expected;
        for (int v : hull_vertices(dim, y, 0.0, inside)) expected.push_back(b.candidates[c][v]);
        INFO("dim " << dim << " p " << p << " cloud " << c);
        CHECK(r.neighbors[c] == sorted(expected));
      }
    }
  }
}

TEMPLATE_LIST_TEST_CASE("N2-N5 blended scaling equals Qhull Delaunay of the scaled cloud", "[kernel][interior_hull][qhull]", Backends) {
  using Space = TestType;
  for (int dim : {2, 3}) {
    const Batch b = random_batch(dim, 400, dim == 2 ? 10 : 20, dim == 2 ? 30 : 60, 300u + dim, 0.15);
    // Previous neighbours: the candidates nearest to the target (between d and 12).
    std::mt19937 rng(7);
    HostInputs in;
    in.previous.resize(b.targets.size());
    for (int c = 0; c < b.targets.size(); ++c) {
      std::vector<int> cand = b.candidates[c];
      std::sort(cand.begin(), cand.end(), [&](int p, int q) {
        return dist2(b.sources[p], b.targets[c], dim) < dist2(b.sources[q], b.targets[c], dim);
      });
      const int k = std::min<int>(static_cast<int>(cand.size()), dim + static_cast<int>(rng() % 10));
      in.previous[c].assign(cand.begin(), cand.begin() + k);
    }
    struct Mode {
      double blend;
      hullpoint::BlendMean mean;
    };
    for (Mode mode : {Mode{0.75, hullpoint::BlendMean::arithmetic}, Mode{1.0, hullpoint::BlendMean::arithmetic},
                      Mode{0.75, hullpoint::BlendMean::geometric}, Mode{0.75, hullpoint::BlendMean::harmonic}}) {
      hullpoint::InteriorHullParams params;
      params.blend = mode.blend;
      params.blend_mean = mode.mean;
      const Result r = run_hull<Space>(b.targets, &b.sources, b.candidates, params, in);
      int enclosed = 0;
      for (int c = 0; c < b.targets.size(); ++c) {
        // The reference scaling, with Eigen.
        Eigen::MatrixXd A = Eigen::MatrixXd::Zero(dim, dim);
        for (int j : in.previous[c]) {
          Eigen::VectorXd x(dim);
          for (int a = 0; a < dim; ++a) x(a) = b.sources[j][a] - b.targets[c][a];
          A += x * x.transpose() / static_cast<double>(in.previous[c].size());
        }
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A);
        Eigen::VectorXd s = es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
        const double smean = s.mean();
        Eigen::VectorXd f(dim);
        for (int k = 0; k < dim; ++k) {
          const double bl = mode.blend;
          if (mode.mean == hullpoint::BlendMean::geometric) f(k) = std::pow(s(k), bl) * std::pow(smean, 1 - bl);
          else if (mode.mean == hullpoint::BlendMean::harmonic) f(k) = 1.0 / (bl / s(k) + (1 - bl) / smean);
          else f(k) = bl * s(k) + (1 - bl) * smean;
          f(k) = std::max(f(k), 1e-3 * smean);
        }
        const Eigen::MatrixXd M = f.cwiseInverse().asDiagonal() * es.eigenvectors().transpose();
        std::vector<double> xi;
        for (int j : b.candidates[c]) {
          Eigen::VectorXd x(dim);
          for (int a = 0; a < dim; ++a) x(a) = b.sources[j][a] - b.targets[c][a];
          const Eigen::VectorXd v = M * x;
          for (int a = 0; a < dim; ++a) xi.push_back(v(a));
        }
        bool inside = false;
        hull_vertices(dim, xi, 1e-9, inside);
        if (!inside) continue;
        ++enclosed;
        INFO("dim " << dim << " blend " << mode.blend << " mean " << static_cast<int>(mode.mean) << " cloud " << c);
        CHECK(r.neighbors[c] == delaunay_of_origin(dim, xi, b.candidates[c]));
      }
      CHECK(enclosed >= 250);
    }
  }
}
