// The on-hull engine of select_interior_hull on its own, and the
// alternative METHOD 2 allows for enclosed particles, Voronoi-cell clipping
// (voronoi_clip_2d.hpp), on identical input: the canonical candidate sets of
// interior_hull's lattices (isotropic, normalised, sorted, merged and
// inverted as the kernel prepares them, outside the timing), for the
// particles at least 3 spacings inside, on one thread.
//   hull_engine/<d>/inverted_hull: select_2d / select_3d;
//   hull_engine/2d/voronoi_clip: the clipping, with counter `agreement`, the
//     fraction of particles whose selection equals the hull engine's.
// The two rates are the measurement issue 4 asks the choice of algorithm to
// rest on; the engine's rate over interior_hull/<d>/threads:1 is the share of
// the kernel's time that any engine could change (plot_bench.py prints both).
#include "hull_lattice.hpp"
#include "voronoi_clip_2d.hpp"

#include <hullpoint/kernels/detail/hull_2d.hpp>
#include <hullpoint/kernels/detail/hull_3d.hpp>
#include <hullpoint/kernels/detail/hull_point_set.hpp>
#include <hullpoint/kernels/interior_hull_params.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <type_traits>
#include <vector>

namespace {

namespace hull = hullpoint::detail::hull;
constexpr int Cap = 96;  // select_interior_hull's default MaxHullPoints

// Flattened point sets: set q's points start at start[q], and its hull
// order (nrep[q] local indices) at order[order_start[q]].
template <int Dim>
struct CandidateSets {
  std::vector<int> start, order_start, nrep;
  std::vector<double> xi, y, r, ynorm, tol;
  std::vector<int> order;
  int count() const { return static_cast<int>(start.size()); }
  const double (*xi_of(int q) const)[Dim] { return reinterpret_cast<const double(*)[Dim]>(&xi[Dim * start[q]]); }
  const double (*y_of(int q) const)[Dim] { return reinterpret_cast<const double(*)[Dim]>(&y[Dim * start[q]]); }
};

template <int Dim>
CandidateSets<Dim> make_sets(const hullpoint::bench::Lattice& L) {
  const hullpoint::InteriorHullParams params;
  CandidateSets<Dim> S;
  auto P = std::make_unique<hull::PointSet<Dim, Cap>>();
  for (int i = 0; i < L.size(); ++i) {
    if (!L.deep[i] || static_cast<int>(L.candidates[i].size()) > Cap) continue;
    P->n = 0;
    double r2max = 0.0;
    for (int j : L.candidates[i]) {
      double v[Dim], d2 = 0.0;
      for (int a = 0; a < Dim; ++a) {
        v[a] = L.x[static_cast<std::size_t>(j) * Dim + a] - L.x[static_cast<std::size_t>(i) * Dim + a];
        d2 += v[a] * v[a];
      }
      if (!(d2 > 0.0)) continue;  // the kernel excludes a candidate at x_i
      hull::push_point(*P, v, P->n);
      r2max = std::max(r2max, d2);
    }
    const double scale = 1.0 / std::sqrt(r2max);  // the farthest candidate at 1, as the kernel normalises
    for (int t = 0; t < P->n; ++t) {
      for (int a = 0; a < Dim; ++a) P->xi[t][a] *= scale;
      P->r[t] *= scale;
    }
    hull::canonicalize(*P, params.coincident_tolerance, params.power);
    S.start.push_back(static_cast<int>(S.r.size()));
    S.order_start.push_back(static_cast<int>(S.order.size()));
    S.nrep.push_back(P->nrep);
    for (int t = 0; t < P->n; ++t) {
      for (int a = 0; a < Dim; ++a) {
        S.xi.push_back(P->xi[t][a]);
        S.y.push_back(P->y[t][a]);
      }
      S.r.push_back(P->r[t]);
      S.ynorm.push_back(P->ynorm[t]);
    }
    S.order.insert(S.order.end(), P->order, P->order + P->nrep);
    S.tol.push_back(params.tolerance * P->ynorm[P->order[0]]);
  }
  return S;
}

template <int Dim>
const CandidateSets<Dim>& candidate_sets() {
  static std::map<long, std::unique_ptr<CandidateSets<Dim>>> cache;
  auto& slot = cache[hullpoint::bench::side_of(Dim)];
  if (!slot) slot = std::make_unique<CandidateSets<Dim>>(make_sets<Dim>(hullpoint::bench::lattice(Dim)));
  return *slot;
}

// The kernel's engine for Dim, on set q.
template <int Dim>
struct Engine {
  std::conditional_t<Dim == 2, hull::Polygon<Cap>, hull::Polyhedron<Cap>> storage;
  hull::Outcome operator()(const CandidateSets<Dim>& S, int q, bool* on_hull) {
    const double* ynorm = &S.ynorm[S.start[q]];
    const int* order = &S.order[S.order_start[q]];
    if constexpr (Dim == 2) return hull::select_2d(S.y_of(q), ynorm, order, S.nrep[q], S.tol[q], storage, on_hull);
    else return hull::select_3d(S.y_of(q), ynorm, order, S.nrep[q], S.tol[q], storage, on_hull);
  }
};
struct Clip {
  hullpoint::bench::ClipCell<Cap> storage;
  hull::Outcome operator()(const CandidateSets<2>& S, int q, bool* on_hull) {
    return hullpoint::bench::voronoi_clip_2d(S.xi_of(q), &S.r[S.start[q]], &S.order[S.order_start[q]], S.nrep[q],
                                             S.tol[q], storage, on_hull);
  }
};

// The selection of set q as a bit list over its hull order.
template <int Dim, class E>
std::vector<bool> selection(E& engine, const CandidateSets<Dim>& S, int q) {
  bool on_hull[Cap];
  engine(S, q, on_hull);
  std::vector<bool> out(S.nrep[q]);
  for (int k = 0; k < S.nrep[q]; ++k) out[k] = on_hull[S.order[S.order_start[q] + k]];
  return out;
}

template <int Dim, class E>
void run_engine(benchmark::State& state) {
  const CandidateSets<Dim>& S = candidate_sets<Dim>();
  auto engine = std::make_unique<E>();
  bool on_hull[Cap];
  long selected = 0;
  for (auto _ : state) {
    hullpoint::bench::time_iteration(state, [&] {
      selected = 0;
      for (int q = 0; q < S.count(); ++q) {
        engine->operator()(S, q, on_hull);
        for (int k = 0; k < S.nrep[q]; ++k) selected += on_hull[S.order[S.order_start[q] + k]] ? 1 : 0;
      }
    });
  }
  hullpoint::bench::set_rates(state, static_cast<double>(S.count()));
  state.counters["selected_per_particle"] = static_cast<double>(selected) / std::max(S.count(), 1);
  if constexpr (std::is_same<E, Clip>::value) {
    auto reference = std::make_unique<Engine<2>>();
    long same = 0;
    for (int q = 0; q < S.count(); ++q) same += selection<2>(*engine, S, q) == selection<2>(*reference, S, q) ? 1 : 0;
    state.counters["agreement"] = static_cast<double>(same) / std::max(S.count(), 1);
  }
}

}  // namespace

BENCHMARK(run_engine<2, Engine<2>>)->Name("hull_engine/2d/inverted_hull")->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(run_engine<3, Engine<3>>)->Name("hull_engine/3d/inverted_hull")->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(run_engine<2, Clip>)->Name("hull_engine/2d/voronoi_clip")->UseManualTime()->Unit(benchmark::kMillisecond);
