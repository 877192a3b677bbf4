#pragma once
// Shared pieces of the interior-hull tests: host-side point clouds, brute
// force candidate lists, device NeighborLists from host CSR, a runner that
// brings the selection back to the host, and Qhull oracles (libqhull_r).

#include <hullpoint/kernels/interior_hull.hpp>

#include <backends.hpp>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <set>
#include <vector>

namespace hullpoint::test::hull {

using Lists = std::vector<std::vector<int>>;

// Points as rows of `dim` doubles.
struct Cloud {
  int dim = 2;
  std::vector<double> x;
  int size() const { return static_cast<int>(x.size()) / dim; }
  void add(std::initializer_list<double> p) { x.insert(x.end(), p.begin(), p.end()); }
  void add(const double* p) { x.insert(x.end(), p, p + dim); }
  const double* operator[](int i) const { return x.data() + static_cast<std::size_t>(i) * dim; }
};

inline double dist2(const double* a, const double* b, int dim) {
  double s = 0.0;
  for (int k = 0; k < dim; ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return s;
}

// Every source within `radius` of each target (excluding the target itself
// when the two sets are the same), in ascending index order.
inline Lists radius_candidates(const Cloud& targets, const Cloud& sources, double radius, bool same_set) {
  Lists out(targets.size());
  for (int i = 0; i < targets.size(); ++i)
    for (int j = 0; j < sources.size(); ++j) {
      if (same_set && i == j) continue;
      if (dist2(targets[i], sources[j], targets.dim) <= radius * radius) out[i].push_back(j);
    }
  return out;
}

template <class Mem>
struct CsrCount {
  Kokkos::View<int*, Mem> offsets;
  KOKKOS_INLINE_FUNCTION int operator()(int i) const { return offsets(i + 1) - offsets(i); }
};
template <class Mem>
struct CsrFill {
  Kokkos::View<int*, Mem> offsets, indices;
  KOKKOS_INLINE_FUNCTION void operator()(int i, hullpoint::NeighborSlot slot) const {
    for (int k = 0; k < slot.count; ++k) slot[k] = indices(offsets(i) + k);
  }
};

// Device NeighborList holding exactly these lists (order kept).
template <class Space>
hullpoint::NeighborList<typename Space::memory_space> make_list(const Lists& lists) {
  using Mem = typename Space::memory_space;
  std::vector<int> off(1, 0), idx;
  for (const auto& l : lists) {
    idx.insert(idx.end(), l.begin(), l.end());
    off.push_back(static_cast<int>(idx.size()));
  }
  if (idx.empty()) idx.push_back(0);  // a View of extent 0 is fine, but keep to_device simple
  auto d_off = hullpoint::test::to_device<Space>(off, "hullpoint::test::offsets");
  auto d_idx = hullpoint::test::to_device<Space>(idx, "hullpoint::test::indices");
  return hullpoint::build_neighbor_list(Space(), static_cast<int>(lists.size()), CsrCount<Mem>{d_off},
                                        CsrFill<Mem>{d_off, d_idx}, "hullpoint::test::list");
}

struct Result {
  Lists neighbors;
  std::vector<std::uint32_t> status;
};

template <class Mem>
Result to_host_result(const hullpoint::NeighborList<Mem>& list) {
  auto off = hullpoint::test::to_host(list.offsets);
  auto idx = hullpoint::test::to_host(list.indices);
  auto st = hullpoint::test::to_host(list.status);
  Result r;
  const int n = list.size();
  r.neighbors.resize(n);
  r.status.resize(n);
  for (int i = 0; i < n; ++i) {
    for (int k = off(i); k < off(i + 1); ++k) r.neighbors[i].push_back(idx(k));
    r.status[i] = st(i);
  }
  return r;
}

// Host-side description of the optional inputs.
struct HostInputs {
  Lists previous;
  std::vector<std::uint32_t> flags;
  Lists shielding;
  std::vector<double> normals;  // rows of dim
  std::uint32_t planes = 0;
};

template <class Space, int MaxC = 64, int MaxH = MaxC + MaxC / 2>
Result run_hull(const Cloud& targets, const Cloud* sources, const Lists& candidates,
                const hullpoint::InteriorHullParams& params, const HostInputs& in = HostInputs{}) {
  using Mem = typename Space::memory_space;
  auto tx = hullpoint::test::to_device_2d<Space>(targets.x, targets.size(), targets.dim, "hullpoint::test::targets");
  auto sx = sources ? hullpoint::test::to_device_2d<Space>(sources->x, sources->size(), sources->dim,
                                                          "hullpoint::test::sources")
                    : tx;
  hullpoint::InteriorHullInputs<Mem> inputs;
  if (!in.previous.empty()) inputs.previous = make_list<Space>(in.previous);
  if (!in.shielding.empty()) inputs.shielding = make_list<Space>(in.shielding);
  if (!in.flags.empty()) inputs.target_flags = hullpoint::test::to_device<Space>(in.flags, "hullpoint::test::flags");
  if (!in.normals.empty())
    inputs.outward_normals = hullpoint::test::to_device_2d<Space>(in.normals, targets.size(), targets.dim,
                                                                 "hullpoint::test::normals");
  inputs.symmetry_planes = in.planes;
  hullpoint::NeighborList<Mem> out;
  hullpoint::select_interior_hull<MaxC, MaxH>(Space(), tx, sx, make_list<Space>(candidates), params, inputs, out);
  return to_host_result(out);
}

// ---- Qhull oracles ---------------------------------------------------------

class Qhull {
 public:
  Qhull(int dim, std::vector<double> pts, const char* options) : pts_(std::move(pts)) {
    qh_zero(&qh_, stderr);
    std::vector<char> opts(options, options + std::char_traits<char>::length(options) + 1);
    exitcode_ = qh_new_qhull(&qh_, dim, static_cast<int>(pts_.size()) / dim, pts_.data(), False, opts.data(), nullptr,
                             stderr);
  }
  ~Qhull() {
    qh_freeqhull(&qh_, !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(&qh_, &curlong, &totlong);
  }
  Qhull(const Qhull&) = delete;
  Qhull& operator=(const Qhull&) = delete;
  bool ok() const { return exitcode_ == 0; }
  qhT* get() { return &qh_; }

 private:
  std::vector<double> pts_;
  qhT qh_;
  int exitcode_ = 0;
};

// Delaunay neighbors of point `center` among `pts` (rows of dim).
inline std::vector<int> delaunay_neighbors(int dim, const std::vector<double>& pts, int center) {
  Qhull q(dim, pts, "qhull d Qt Qbb Qz");
  std::set<int> nb;
  if (!q.ok()) return {-1};
  qhT* qh = q.get();
  facetT* facet;
  vertexT *vertex, **vertexp;
  FORALLfacets {
    if (facet->upperdelaunay) continue;
    bool has = false;
    FOREACHvertex_(facet->vertices) has = has || qh_pointid(qh, vertex->point) == center;
    if (!has) continue;
    FOREACHvertex_(facet->vertices) {
      const int id = qh_pointid(qh, vertex->point);
      if (id != center) nb.insert(id);
    }
  }
  return std::vector<int>(nb.begin(), nb.end());
}

// Convex hull vertices of `pts`, and whether the origin is strictly inside
// (by more than `margin` from every facet).
inline std::vector<int> hull_vertices(int dim, const std::vector<double>& pts, double margin, bool& origin_inside) {
  Qhull q(dim, pts, "qhull Qt");
  origin_inside = false;
  if (!q.ok()) return {-1};
  qhT* qh = q.get();
  std::set<int> v;
  vertexT* vertex;
  FORALLvertices v.insert(qh_pointid(qh, vertex->point));
  facetT* facet;
  origin_inside = true;
  FORALLfacets origin_inside = origin_inside && facet->offset < -margin;  // normal.x + offset <= 0 inside
  return std::vector<int>(v.begin(), v.end());
}

inline std::vector<int> sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace hullpoint::test::hull
