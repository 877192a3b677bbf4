#pragma once
// Shared pieces of the MLS tests: host point sets (random clouds, jittered
// and distorted staggered lattices), brute-force neighbour lists, runners
// that call the kernels on a backend and bring the results back, and the
// augmented-form least-squares oracle (M2-M3) solved with Eigen.
#include <hullpoint/kernels/mls_divergence.hpp>
#include <hullpoint/kernels/mls_gradient.hpp>

#include <backends.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

namespace hullpoint::test::mls {

// Row-major host table: n rows of k values (positions, fields, results).
struct Rows {
  int n = 0, k = 0;
  std::vector<double> v;
  Rows() = default;
  Rows(int n_, int k_, double fill = 0.0) : n(n_), k(k_), v(static_cast<std::size_t>(n_) * k_, fill) {}
  double& operator()(int i, int c) { return v[static_cast<std::size_t>(i) * k + c]; }
  double operator()(int i, int c) const { return v[static_cast<std::size_t>(i) * k + c]; }
  void push(const std::vector<double>& row) {
    if (n == 0) k = static_cast<int>(row.size());
    v.insert(v.end(), row.begin(), row.end());
    ++n;
  }
};

using Lists = std::vector<std::vector<int>>;

inline double dist2(const Rows& a, int i, const Rows& b, int j) {
  double s = 0.0;
  for (int c = 0; c < a.k; ++c) s += (a(i, c) - b(j, c)) * (a(i, c) - b(j, c));
  return s;
}

// The k nearest sources of each target (ties by index), brute force.
inline Lists knn(const Rows& targets, const Rows& sources, int k, bool skip_same_index = false) {
  Lists out(targets.n);
  std::vector<int> order(sources.n);
  for (int i = 0; i < targets.n; ++i) {
    std::iota(order.begin(), order.end(), 0);
    std::vector<double> d(sources.n);
    for (int j = 0; j < sources.n; ++j) d[j] = dist2(targets, i, sources, j);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return d[a] < d[b]; });
    for (int j : order) {
      if (static_cast<int>(out[i].size()) == k) break;
      if (skip_same_index && j == i) continue;
      out[i].push_back(j);
    }
  }
  return out;
}

// Uniform random points in [lo, hi]^dim.
inline Rows random_cloud(int n, int dim, unsigned seed, double lo = 0.0, double hi = 1.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  Rows r(n, dim);
  for (auto& x : r.v) x = u(rng);
  return r;
}

// Staggered lattice on [0,1]^dim shifted by `origin`: velocity points at the
// (N+1)^dim nodes, stress points at the N^dim cell centres, both mapped by a
// smooth distortion (amplitude `distortion`, zero on the boundary) and then
// jittered by up to `jitter` cell sizes. Stress points list their 2^dim
// corner nodes; velocity points list their (up to 2^dim) adjacent cells.
struct Staggered {
  Rows vel, stress;
  Lists stress_to_vel, vel_to_stress;
  std::vector<int> interior_vel;  // nodes with all 2^dim cells
  double h = 0.0;
};

inline Staggered staggered(int dim, int N, double jitter, double distortion, unsigned seed,
                           std::vector<double> origin = {}) {
  origin.resize(dim, 0.0);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Staggered s;
  s.h = 1.0 / N;
  const double pi = 3.14159265358979323846;
  auto place = [&](std::vector<double> p) {
    double bump = distortion;
    for (int a = 0; a < dim; ++a) bump *= std::sin(pi * p[a]);
    for (int a = 0; a < dim; ++a) p[a] += bump * (a == 0 ? 1.0 : -0.5) + jitter * s.h * u(rng) + origin[a];
    return p;
  };
  const int nn = N + 1;
  auto node_id = [&](const std::vector<int>& m) {
    int id = 0;
    for (int a = dim - 1; a >= 0; --a) id = id * nn + m[a];
    return id;
  };
  auto cell_id = [&](const std::vector<int>& m) {
    int id = 0;
    for (int a = dim - 1; a >= 0; --a) id = id * N + m[a];
    return id;
  };
  int total_nodes = 1, total_cells = 1;
  for (int a = 0; a < dim; ++a) {
    total_nodes *= nn;
    total_cells *= N;
  }
  std::vector<int> m(dim);
  for (int id = 0; id < total_nodes; ++id) {
    int t = id;
    std::vector<double> p(dim);
    for (int a = 0; a < dim; ++a) {
      m[a] = t % nn;
      t /= nn;
      p[a] = m[a] * s.h;
    }
    s.vel.push(place(p));
    s.vel_to_stress.emplace_back();
    bool interior = true;
    for (int corner = 0; corner < (1 << dim); ++corner) {
      std::vector<int> c(dim);
      bool ok = true;
      for (int a = 0; a < dim; ++a) {
        c[a] = m[a] - 1 + ((corner >> a) & 1);
        ok = ok && c[a] >= 0 && c[a] < N;
      }
      if (ok) s.vel_to_stress.back().push_back(cell_id(c));
      interior = interior && ok;
    }
    if (interior) s.interior_vel.push_back(id);
  }
  for (int id = 0; id < total_cells; ++id) {
    int t = id;
    std::vector<double> p(dim);
    for (int a = 0; a < dim; ++a) {
      m[a] = t % N;
      t /= N;
      p[a] = (m[a] + 0.5) * s.h;
    }
    s.stress.push(place(p));
    s.stress_to_vel.emplace_back();
    for (int corner = 0; corner < (1 << dim); ++corner) {
      std::vector<int> c(dim);
      for (int a = 0; a < dim; ++a) c[a] = m[a] + ((corner >> a) & 1);
      s.stress_to_vel.back().push_back(node_id(c));
    }
  }
  return s;
}

// ---- device transfer -----------------------------------------------------

template <class Space>
using DeviceRows = Kokkos::View<double**, Kokkos::LayoutLeft, typename Space::memory_space>;
template <class Space>
using DeviceStatus = Kokkos::View<std::uint32_t*, typename Space::memory_space>;

template <class Space>
DeviceRows<Space> upload(const Rows& r) {
  DeviceRows<Space> d(Kokkos::view_alloc(std::string("hullpoint::test::rows")), r.n, r.k);
  auto h = Kokkos::create_mirror_view(d);
  for (int i = 0; i < r.n; ++i)
    for (int c = 0; c < r.k; ++c) h(i, c) = r(i, c);
  Kokkos::deep_copy(d, h);
  return d;
}

template <class View>
Rows download(const View& d) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), d);
  Rows r(static_cast<int>(h.extent(0)), static_cast<int>(h.extent(1)));
  for (int i = 0; i < r.n; ++i)
    for (int c = 0; c < r.k; ++c) r(i, c) = h(i, c);
  return r;
}

template <class View>
std::vector<std::uint32_t> download_status(const View& d) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), d);
  return std::vector<std::uint32_t>(h.data(), h.data() + h.extent(0));
}

template <class Space>
hullpoint::NeighborList<typename Space::memory_space> make_list(const Lists& lists) {
  std::vector<int> off(lists.size() + 1, 0), flat;
  for (std::size_t i = 0; i < lists.size(); ++i) {
    off[i + 1] = off[i] + static_cast<int>(lists[i].size());
    flat.insert(flat.end(), lists[i].begin(), lists[i].end());
  }
  if (flat.empty()) flat.push_back(0);  // a View of extent 0 is fine, but keep data() valid
  auto d_off = hullpoint::test::to_device<Space>(off, "hullpoint::test::offsets");
  auto d_flat = hullpoint::test::to_device<Space>(flat, "hullpoint::test::flat");
  return hullpoint::build_neighbor_list(
      Space(), static_cast<int>(lists.size()), KOKKOS_LAMBDA(int i) { return d_off(i + 1) - d_off(i); },
      KOKKOS_LAMBDA(int i, hullpoint::NeighborSlot slot) {
        for (int k = 0; k < slot.count; ++k) slot[k] = d_flat(d_off(i) + k);
      });
}

// ---- kernel runners ------------------------------------------------------

struct Result {
  Rows out;
  std::vector<std::uint32_t> status;
};

template <class G, class Space>
Result velocity_gradient(const Rows& sx, const Rows& su, const Rows& vx, const Rows& vu, const Lists& s2v,
                         const MlsParams& p) {
  DeviceRows<Space> L("hullpoint::test::L", sx.n, G::gradient_components);
  DeviceStatus<Space> st("hullpoint::test::status", sx.n);
  hullpoint::mls_velocity_gradient<G>(Space(), upload<Space>(sx), upload<Space>(su), upload<Space>(vx),
                                      upload<Space>(vu), make_list<Space>(s2v), p, L, st);
  return {download(L), download_status(st)};
}

template <class G, class Space>
Result stress_point_velocity(const Rows& sx, const Rows& vx, const Rows& vu, const Lists& s2v, const MlsParams& p) {
  DeviceRows<Space> u("hullpoint::test::u", sx.n, G::dim);
  DeviceStatus<Space> st("hullpoint::test::status", sx.n);
  hullpoint::mls_stress_point_velocity<G>(Space(), upload<Space>(sx), upload<Space>(vx), upload<Space>(vu),
                                          make_list<Space>(s2v), p, u, st);
  return {download(u), download_status(st)};
}

template <class G, class Space>
Result stress_divergence(const Rows& vx, const Rows& sx, const Rows& sigma, const Lists& v2s, const MlsParams& p) {
  DeviceRows<Space> div("hullpoint::test::div", vx.n, G::dim);
  DeviceStatus<Space> st("hullpoint::test::status", vx.n);
  hullpoint::mls_stress_divergence<G>(Space(), upload<Space>(vx), upload<Space>(sx), upload<Space>(sigma),
                                      make_list<Space>(v2s), p, div, st);
  return {download(div), download_status(st)};
}

template <class G, class Space>
Result interpolate(const Rows& vx, const Rows& sx, const Rows& fields, const Lists& v2s, const MlsParams& p) {
  DeviceRows<Space> val("hullpoint::test::values", vx.n, fields.k);
  DeviceStatus<Space> st("hullpoint::test::status", vx.n);
  hullpoint::mls_interpolate<G>(Space(), upload<Space>(vx), upload<Space>(sx), upload<Space>(fields),
                                make_list<Space>(v2s), p, val, st);
  return {download(val), download_status(st)};
}

template <class G, class Space>
Result gradient_collocated(const Rows& x, const Rows& u, const Lists& nb, const MlsParams& p, MlsCollocatedFit fit) {
  DeviceRows<Space> L("hullpoint::test::L", x.n, G::gradient_components);
  DeviceStatus<Space> st("hullpoint::test::status", x.n);
  hullpoint::mls_gradient_collocated<G>(Space(), upload<Space>(x), upload<Space>(u), make_list<Space>(nb), p, L, st,
                                        fit);
  return {download(L), download_status(st)};
}

// ---- fields ---------------------------------------------------------------

// f(x) = c0 + A x per component, random O(1) coefficients.
struct LinearField {
  int dim = 0, k = 0;
  std::vector<double> c0, A;  // A(comp, b) at comp * dim + b
  LinearField(int dim_, int k_, unsigned seed) : dim(dim_), k(k_), c0(k_), A(static_cast<std::size_t>(k_) * dim_) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (auto& v : c0) v = u(rng);
    for (auto& v : A) v = u(rng);
  }
  double grad(int comp, int b) const { return A[static_cast<std::size_t>(comp) * dim + b]; }
  double value(const Rows& x, int i, int comp) const {
    double s = c0[comp];
    for (int b = 0; b < dim; ++b) s += grad(comp, b) * x(i, b);
    return s;
  }
  Rows eval(const Rows& x) const {
    Rows r(x.n, k);
    for (int i = 0; i < x.n; ++i)
      for (int c = 0; c < k; ++c) r(i, c) = value(x, i, c);
    return r;
  }
  double max_grad() const {
    double m = 0.0;
    for (double v : A) m = std::max(m, std::abs(v));
    return m;
  }
};

// ---- oracle ---------------------------------------------------------------

// Test-side copy of the weights in physical distances (METHOD.md 4.4).
inline double oracle_weight(MlsWeight w, double kappa, double r, double rmax) {
  switch (w) {
    case MlsWeight::uniform: return 1.0;
    case MlsWeight::inverse_square: return 1.0 / (r * r);
    case MlsWeight::kernel: {
      const double q = r / (kappa * rmax);
      if (q < 0.5) return 1.0 - 6.0 * q * q + 6.0 * q * q * q;
      if (q < 1.0) return 2.0 * (1.0 - q) * (1.0 - q) * (1.0 - q);
      return 0.0;
    }
  }
  return 0.0;
}

struct OracleFit {
  std::vector<double> c;               // intercepts
  std::vector<std::vector<double>> g;  // g[comp][b]
};

// Augmented normal equations (M2-M3) relative to x_i, or the fit through the
// own value (M7-M9) when `own`, solved by Eigen's full-pivot LU. Positions
// are divided by the largest neighbour distance so that the 1 and x columns
// are comparable (METHOD.md 4.5); otherwise the oracle's own round-off would
// be kappa(M) ~ 1/h^2 times larger than the kernels'.
inline OracleFit oracle_fit(const Rows& tx, int i, const Rows& sx, const std::vector<int>& nb, const Rows& f,
                            MlsWeight weight, double kappa, const std::vector<double>* own = nullptr) {
  // Bounded sizes keep Eigen off the heap (and nvcc quiet about host calls).
  using M = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 4, 4>;
  using B = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 4, 8>;
  const int dim = tx.k;
  const int off = own ? 0 : 1;
  const int np = dim + off;
  double rmax = 0.0;
  for (int j : nb) rmax = std::max(rmax, std::sqrt(dist2(tx, i, sx, j)));
  if (f.k > 8) throw std::invalid_argument("oracle_fit: at most 8 field components");
  M A = M::Zero(np, np);
  B b = B::Zero(np, f.k);
  for (int j : nb) {
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 4, 1> P(np);
    if (!own) P(0) = 1.0;
    for (int a = 0; a < dim; ++a) P(off + a) = (sx(j, a) - tx(i, a)) / rmax;
    const double w = oracle_weight(weight, kappa, std::sqrt(dist2(tx, i, sx, j)), rmax);
    A += w * P * P.transpose();
    for (int c = 0; c < f.k; ++c) b.col(c) += w * P * (f(j, c) - (own ? (*own)[c] : 0.0));
  }
  const B sol = A.fullPivLu().solve(b);
  OracleFit out;
  out.c.resize(f.k);
  out.g.assign(f.k, std::vector<double>(dim));
  for (int c = 0; c < f.k; ++c) {
    out.c[c] = own ? (*own)[c] : sol(0, c);
    for (int a = 0; a < dim; ++a) out.g[c][a] = sol(off + a, c) / rmax;
  }
  return out;
}

inline bool all_finite(const Rows& r) {
  for (double v : r.v)
    if (!std::isfinite(v)) return false;
  return true;
}

inline const char* weight_name(MlsWeight w) {
  switch (w) {
    case MlsWeight::uniform: return "W0";
    case MlsWeight::inverse_square: return "W1";
    case MlsWeight::kernel: return "W2";
  }
  return "?";
}

inline MlsParams with_weight(MlsWeight w) {
  MlsParams p;
  p.weight = w;
  return p;
}

constexpr MlsWeight all_weights[] = {MlsWeight::uniform, MlsWeight::inverse_square, MlsWeight::kernel};

}  // namespace hullpoint::test::mls
