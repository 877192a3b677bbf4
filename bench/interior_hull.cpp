// Interior-hull selection on jittered collocated lattices (candidates within
// 2.1 spacings: ~12 in 2-D, ~32 in 3-D) against two Qhull baselines:
//   qhull_per_particle: libqhull_r's hull of the same inverted candidate
//     set of every particle, one qh_new_qhull call each (the bare N7 rule);
//   qhull_delaunay: one Delaunay triangulation of the whole cloud, with the
//     neighbor lists taken from its edges (P1: the isotropic answer).
// interior_hull runs with the default parameters (isotropic first step,
// surface test, boundary augmentation, rank check) on Kokkos::Serial
// (threads:1) and on the default execution space (threads:all).
// Counter `agreement`: fraction of particles whose set equals the
// reference: for interior_hull and qhull_delaunay, hullpoint default vs the
// Delaunay neighbors over particles at least 3 spacings inside the block;
// for qhull_per_particle, Qhull's hull vertices vs hullpoint's bare rule
// (no augmentation, no rank fallback) over every particle.
#include "hull_lattice.hpp"

#include <hullpoint/kernels/interior_hull.hpp>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <vector>

namespace {

using hullpoint::bench::Lattice;
using hullpoint::bench::lattice;
using hullpoint::bench::Lists;
using hullpoint::bench::side_of;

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

template <class Space>
hullpoint::NeighborList<typename Space::memory_space> device_list(const Lists& lists) {
  using Mem = typename Space::memory_space;
  std::vector<int> off(1, 0), idx;
  for (const auto& l : lists) {
    idx.insert(idx.end(), l.begin(), l.end());
    off.push_back(static_cast<int>(idx.size()));
  }
  Kokkos::View<int*, Mem> d_off("hullpoint::bench::offsets", off.size()), d_idx("hullpoint::bench::indices", idx.size());
  auto h_off = Kokkos::create_mirror_view(d_off);
  auto h_idx = Kokkos::create_mirror_view(d_idx);
  for (std::size_t k = 0; k < off.size(); ++k) h_off(k) = off[k];
  for (std::size_t k = 0; k < idx.size(); ++k) h_idx(k) = idx[k];
  Kokkos::deep_copy(d_off, h_off);
  Kokkos::deep_copy(d_idx, h_idx);
  return hullpoint::build_neighbor_list(Space(), static_cast<int>(lists.size()), CsrCount<Mem>{d_off},
                                        CsrFill<Mem>{d_off, d_idx}, "hullpoint::bench::candidates");
}

template <class Space>
hullpoint::VectorView<typename Space::memory_space> device_points(const Lattice& L) {
  hullpoint::VectorView<typename Space::memory_space> x("hullpoint::bench::x", L.size(), L.dim);
  auto h = Kokkos::create_mirror_view(x);
  for (int p = 0; p < L.size(); ++p)
    for (int a = 0; a < L.dim; ++a) h(p, a) = L.x[static_cast<std::size_t>(p) * L.dim + a];
  Kokkos::deep_copy(x, h);
  return x;
}

template <class Mem>
Lists host_lists(const hullpoint::NeighborList<Mem>& list) {
  auto off = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.offsets);
  auto idx = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.indices);
  Lists out(list.size());
  for (int i = 0; i < list.size(); ++i)
    for (int k = off(i); k < off(i + 1); ++k) out[i].push_back(idx(k));
  return out;
}

template <class Space>
Lists hullpoint_select(const Lattice& L, const hullpoint::InteriorHullParams& params) {
  auto x = device_points<Space>(L);
  auto cand = device_list<Space>(L.candidates);
  hullpoint::NeighborList<typename Space::memory_space> out;
  hullpoint::select_interior_hull(Space(), x, x, cand, params, out);
  return host_lists(out);
}

hullpoint::InteriorHullParams bare_params() {
  hullpoint::InteriorHullParams p;
  p.shield_boundary = false;
  p.rank = hullpoint::RankRequirement::none;
  return p;
}

// ---- Qhull baselines -------------------------------------------------------

// Hull vertices of the inverted candidates of particle p (Kelvin inversion).
void qhull_one(qhT* qh, const Lattice& L, int p, std::vector<double>& buf, std::vector<int>& out) {
  const int dim = L.dim;
  const auto& cand = L.candidates[p];
  buf.resize(cand.size() * dim);
  for (std::size_t k = 0; k < cand.size(); ++k) {
    double r2 = 0.0, d[3];
    for (int a = 0; a < dim; ++a) {
      d[a] = L.x[static_cast<std::size_t>(cand[k]) * dim + a] - L.x[static_cast<std::size_t>(p) * dim + a];
      r2 += d[a] * d[a];
    }
    for (int a = 0; a < dim; ++a) buf[k * dim + a] = d[a] / r2;
  }
  out.clear();
  char options[] = "qhull";
  qh_zero(qh, stderr);
  if (qh_new_qhull(qh, dim, static_cast<int>(cand.size()), buf.data(), False, options, nullptr, stderr) == 0) {
    vertexT* vertex;
    FORALLvertices out.push_back(cand[qh_pointid(qh, vertex->point)]);
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  std::sort(out.begin(), out.end());
}

Lists qhull_per_particle_all(const Lattice& L) {
  qhT qh_qh;
  std::vector<double> buf;
  Lists out(L.size());
  for (int p = 0; p < L.size(); ++p) qhull_one(&qh_qh, L, p, buf, out[p]);
  return out;
}

Lists qhull_delaunay_all(const Lattice& L) {
  qhT qh_qh;
  qhT* qh = &qh_qh;
  std::vector<double> pts(L.x);
  char options[] = "qhull d Qt Qbb Qz";
  Lists out(L.size());
  qh_zero(qh, stderr);
  if (qh_new_qhull(qh, L.dim, L.size(), pts.data(), False, options, nullptr, stderr) == 0) {
    facetT* facet;
    vertexT *vertex, **vertexp;
    int ids[4];
    FORALLfacets {
      if (facet->upperdelaunay) continue;
      int m = 0;
      FOREACHvertex_(facet->vertices) if (m < 4) ids[m++] = qh_pointid(qh, vertex->point);
      for (int a = 0; a < m; ++a)
        for (int b = 0; b < m; ++b)
          if (a != b) out[ids[a]].push_back(ids[b]);
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  for (auto& l : out) {
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
  }
  return out;
}

// Reference sets, computed once per dimension and size.
struct References {
  Lists delaunay, per_particle, bare;
};
const References& references(int dim) {
  static std::map<std::pair<int, long>, std::unique_ptr<References>> cache;
  auto& slot = cache[{dim, side_of(dim)}];
  if (!slot) {
    const Lattice& L = lattice(dim);
    slot = std::make_unique<References>();
    slot->delaunay = qhull_delaunay_all(L);
    slot->per_particle = qhull_per_particle_all(L);
    slot->bare = hullpoint_select<Kokkos::DefaultHostExecutionSpace>(L, bare_params());
  }
  return *slot;
}

double agreement(const Lists& a, const Lists& b, const std::vector<bool>* only) {
  long same = 0, total = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (only && !(*only)[i]) continue;
    ++total;
    same += a[i] == b[i] ? 1 : 0;
  }
  return total ? static_cast<double>(same) / total : 0.0;
}

template <class Space, int Dim>
void interior_hull(benchmark::State& state) {
  const Lattice& L = lattice(Dim);
  auto x = device_points<Space>(L);
  auto cand = device_list<Space>(L.candidates);
  const hullpoint::InteriorHullParams params;
  hullpoint::NeighborList<typename Space::memory_space> out;
  for (auto _ : state) {
    hullpoint::bench::time_iteration(state, [&] { hullpoint::select_interior_hull(Space(), x, x, cand, params, out); });
  }
  hullpoint::bench::set_rates(state, static_cast<double>(L.size()));
  state.counters["agreement"] = agreement(host_lists(out), references(Dim).delaunay, &L.deep);
  state.counters["threads"] = Space().concurrency();
}

template <int Dim>
void qhull_per_particle(benchmark::State& state) {
  const Lattice& L = lattice(Dim);
  Lists out(L.size());
  qhT qh_qh;
  std::vector<double> buf;
  for (auto _ : state) {
    hullpoint::bench::time_iteration(state, [&] {
      for (int p = 0; p < L.size(); ++p) qhull_one(&qh_qh, L, p, buf, out[p]);
    });
  }
  hullpoint::bench::set_rates(state, static_cast<double>(L.size()));
  state.counters["agreement"] = agreement(out, references(Dim).bare, nullptr);
}

template <int Dim>
void qhull_delaunay(benchmark::State& state) {
  const Lattice& L = lattice(Dim);
  Lists out;
  for (auto _ : state) {
    hullpoint::bench::time_iteration(state, [&] { out = qhull_delaunay_all(L); });
  }
  hullpoint::bench::set_rates(state, static_cast<double>(L.size()));
  state.counters["agreement"] = agreement(
      hullpoint_select<Kokkos::DefaultHostExecutionSpace>(L, hullpoint::InteriorHullParams{}), out, &L.deep);
}

}  // namespace

#ifdef KOKKOS_ENABLE_SERIAL
BENCHMARK(interior_hull<Kokkos::Serial, 2>)->Name("interior_hull/2d/threads:1")->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(interior_hull<Kokkos::Serial, 3>)->Name("interior_hull/3d/threads:1")->UseManualTime()->Unit(benchmark::kMillisecond);
#endif
BENCHMARK(interior_hull<Kokkos::DefaultExecutionSpace, 2>)->Name("interior_hull/2d/threads:all")->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(interior_hull<Kokkos::DefaultExecutionSpace, 3>)->Name("interior_hull/3d/threads:all")->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(qhull_per_particle<2>)->Name("qhull_per_particle/2d")->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(qhull_per_particle<3>)->Name("qhull_per_particle/3d")->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(qhull_delaunay<2>)->Name("qhull_delaunay/2d")->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(qhull_delaunay<3>)->Name("qhull_delaunay/3d")->UseManualTime()->Unit(benchmark::kMillisecond);
