#pragma once
// The Qhull oracle of the hull fuzz targets: the Interior Hull rule (N7) on
// a candidate set in general position equals the vertex set of Qhull's hull
// of the inverted points y = xi / |xi|^p (tests/unit/test_interior_hull_oracle.cpp
// does the same on fixed clouds), and the surface flag equals "the origin is
// not inside that hull".
//
// General position is decided conservatively, in the scaled coordinates xi
// divided by the largest |xi| (so the farthest candidate is at 1):
//   - at least dim + 1 candidates, all finite;
//   - every |xi_j| >= 1e-3 and every |xi_j - xi_k| >= 1e-3 (no near-coincident
//     or near-duplicate points, far above eps_c = 1e-8);
//   - inverted points, divided by max |y|, pairwise >= 1e-6 apart;
//   - Qhull succeeds, and every inverted point that is not a Qhull vertex lies
//     inside every facet plane by more than 1e-7 max|y| (the kernel's on-facet
//     tolerance is 1e-9 max|y|, so no point is near the tolerance band and
//     Qhull's own merging cannot have dropped a vertex).
// The origin test is decided only when the origin is inside every facet by
// more than 1e-7, or outside one by more than 1e-7.

#include "../unit/interior_hull_test_support.hpp"

#include <hullpoint/kernels/interior_hull_params.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

namespace hullpoint::fuzz {

constexpr double oracle_separation = 1e-3;
constexpr double oracle_inverted_separation = 1e-6;
constexpr double oracle_facet_margin = 1e-7;

struct HullOracle {
  bool usable = false;
  const char* why = "";        // the first general-position test that failed
  std::vector<int> vertices;   // rows of xi whose images are hull vertices, ascending
  int origin_inside = -1;      // 1 inside, 0 outside (by the margin), -1 undecided
};

inline HullOracle hull_oracle(int dim, const std::vector<double>& xi, double power) {
  HullOracle o;
  const int m = static_cast<int>(xi.size()) / dim;
  auto row = [&](const std::vector<double>& v, int k) { return v.data() + static_cast<std::size_t>(k) * dim; };
  auto dist = [&](const double* a, const double* b) {
    double s = 0.0;
    for (int c = 0; c < dim; ++c) s += (a[c] - b[c]) * (a[c] - b[c]);
    return std::sqrt(s);
  };
  if (m < dim + 1) return o.why = "too few candidates", o;
  for (double v : xi)
    if (!std::isfinite(v)) return o.why = "non-finite", o;
  const double zero[3] = {0, 0, 0};
  double rmax = 0.0;
  for (int k = 0; k < m; ++k) rmax = std::max(rmax, dist(row(xi, k), zero));
  if (!(rmax > 0.0) || !std::isfinite(rmax)) return o.why = "no extent", o;
  std::vector<double> q(xi.size()), y(xi.size());
  for (std::size_t k = 0; k < xi.size(); ++k) q[k] = xi[k] / rmax;
  for (int k = 0; k < m; ++k) {
    if (dist(row(q, k), zero) < oracle_separation) return o.why = "candidate near the target", o;
    for (int l = 0; l < k; ++l)
      if (dist(row(q, k), row(q, l)) < oracle_separation) return o.why = "near-duplicate candidates", o;
  }
  double ymax = 0.0;
  for (int k = 0; k < m; ++k) {
    const double r = dist(row(q, k), zero), s = std::pow(r, -power);
    for (int c = 0; c < dim; ++c) y[static_cast<std::size_t>(k) * dim + c] = s * q[static_cast<std::size_t>(k) * dim + c];
    ymax = std::max(ymax, s * r);
  }
  for (double& v : y) v /= ymax;
  for (int k = 0; k < m; ++k)
    for (int l = 0; l < k; ++l)
      if (dist(row(y, k), row(y, l)) < oracle_inverted_separation) return o.why = "near-duplicate images", o;

  test::hull::Qhull qh(dim, y, "qhull Qt");
  if (!qh.ok()) return o.why = "qhull failed", o;
  qhT* qh_ = qh.get();
  std::vector<char> is_vertex(static_cast<std::size_t>(m), 0);
  {
    qhT* qh = qh_;  // the FORALL macros name it qh
    vertexT* vertex;
    FORALLvertices {
      const int id = qh_pointid(qh, vertex->point);
      if (id >= 0 && id < m) is_vertex[static_cast<std::size_t>(id)] = 1;
    }
    facetT* facet;
    double origin_max = -1e300;
    std::vector<double> deepest(static_cast<std::size_t>(m), -1e300);
    FORALLfacets {
      origin_max = std::max(origin_max, facet->offset);
      for (int k = 0; k < m; ++k) {
        double d = facet->offset;
        for (int c = 0; c < dim; ++c) d += facet->normal[c] * y[static_cast<std::size_t>(k) * dim + c];
        deepest[static_cast<std::size_t>(k)] = std::max(deepest[static_cast<std::size_t>(k)], d);
      }
    }
    for (int k = 0; k < m; ++k)
      if (!is_vertex[static_cast<std::size_t>(k)] && deepest[static_cast<std::size_t>(k)] >= -oracle_facet_margin)
        return o.why = "a non-vertex within the margin of a facet", o;
    o.origin_inside = origin_max < -oracle_facet_margin ? 1 : origin_max > oracle_facet_margin ? 0 : -1;
  }
  for (int k = 0; k < m; ++k)
    if (is_vertex[static_cast<std::size_t>(k)]) o.vertices.push_back(k);
  o.usable = true;
  return o;
}

// xi = diag(1/f) R^T x of (N2-N5), computed independently with Eigen: the
// anisotropy tensor of the previous offsets, its principal scales s_k, the
// blended divisors f_k with the floor eps_f s_mean; isotropic (xi = x) with
// fewer than dim previous neighbours or s_mean = 0, as the kernel documents.
inline std::vector<double> blended_coordinates(int dim, const std::vector<double>& x, const std::vector<double>& prev,
                                               double blend, BlendMean mean, double floor) {
  const int np = static_cast<int>(prev.size()) / dim;
  if (np < dim) return x;
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  for (int k = 0; k < np; ++k)
    for (int a = 0; a < dim; ++a)
      for (int b = 0; b < dim; ++b)
        A(a, b) += prev[static_cast<std::size_t>(k) * dim + a] * prev[static_cast<std::size_t>(k) * dim + b] / np;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A.topLeftCorner(dim, dim));
  const Eigen::VectorXd s = es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  const double smean = s.mean();
  if (!(smean > 0.0) || !std::isfinite(smean)) return x;
  Eigen::VectorXd f(dim);
  for (int k = 0; k < dim; ++k) {
    if (mean == BlendMean::geometric) f(k) = s(k) > 0.0 ? std::pow(s(k), blend) * std::pow(smean, 1.0 - blend) : 0.0;
    else if (mean == BlendMean::harmonic) f(k) = s(k) > 0.0 ? 1.0 / (blend / s(k) + (1.0 - blend) / smean) : 0.0;
    else f(k) = blend * s(k) + (1.0 - blend) * smean;
    f(k) = std::max(f(k), floor * smean);
  }
  const Eigen::MatrixXd M = f.cwiseInverse().asDiagonal() * es.eigenvectors().transpose();
  std::vector<double> out(x.size());
  for (std::size_t k = 0; k + dim <= x.size(); k += dim) {
    Eigen::VectorXd v(dim);
    for (int a = 0; a < dim; ++a) v(a) = x[k + a];
    const Eigen::VectorXd w = M * v;
    for (int a = 0; a < dim; ++a) out[k + a] = w(a);
  }
  return out;
}

}  // namespace hullpoint::fuzz
