#pragma once
// The body of fuzz_hull_2d and fuzz_hull_3d: select_interior_hull<MaxC> on
// Kokkos::DefaultHostExecutionSpace for one to six targets, each with a
// generated candidate set (candidate_sets.hpp), in up to five calls:
//   oracle, isotropic   pure rule (N7): no augmentation, no rank fallback;
//                       general-position sets are compared with Qhull
//   oracle, blended     the same with previous lists and a random blend
//   random              random parameters and optional inputs (previous
//                       lists, boundary flags, shielding, normals, symmetry planes)
//   permuted            the random call with every list shuffled: the result
//                       must be identical (it depends on positions only)
//   scaled              the random call with every coordinate times 2^k where
//                       all squared offsets stay in [1e-300, 1e300]: identical
//                       (uniform scaling invariance, P3, exact in binary)
// Every call checks each target's status word and selection (check_selection).

#include "byte_reader.hpp"
#include "candidate_sets.hpp"
#include "fuzz_check.hpp"
#include "fuzz_counters.hpp"
#include "fuzz_kokkos.hpp"
#include "hull_oracle.hpp"

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/core/particle_flags.hpp>
#include <hullpoint/kernels/interior_hull.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace hullpoint::fuzz {

namespace hull_fuzz {

using test::hull::Cloud;
using test::hull::HostInputs;
using test::hull::Lists;
using test::hull::Result;
namespace st = neighbor_status;

constexpr std::uint32_t known_bits = st::too_few | st::degenerate | st::fallback_used | st::overflow |
                                     st::not_finite | st::surface;

// One fuzz input decoded: the targets, the sources and the candidate lists.
// In collocated mode `targets` holds every point (targets first, then all
// candidates) and the kernel gets the same View twice.
struct Case {
  int dim = 2;
  int n_sets = 0;
  std::vector<CandidateSet> sets;
  Cloud targets, sources;
  Lists candidates;
  std::vector<std::vector<int>> set_rows;  // per set: the candidate rows (in `candidates` numbering) of its points
  std::vector<char> listed_twice;          // per target row: some index appears twice in its list
  bool collocated = false;

  int rows() const { return targets.size(); }
  const Cloud& source_cloud() const { return collocated ? targets : sources; }
  const double* source(int j) const { return source_cloud()[j]; }
  std::string describe(int i) const {
    std::ostringstream s;
    s << (collocated ? "collocated " : "") << "target row " << i << " of " << rows();
    if (i < n_sets) s << ": " << sets[static_cast<std::size_t>(i)].describe();
    s << "; list:";
    for (int j : candidates[static_cast<std::size_t>(i)]) s << " " << j;
    return s.str();
  }
};

inline bool finite_row(const double* x, int dim) {
  for (int a = 0; a < dim; ++a)
    if (!std::isfinite(x[a])) return false;
  return true;
}

template <class T>
void shuffle(std::vector<T>& v, Rng& r) {
  for (std::size_t k = v.size(); k > 1; --k) std::swap(v[k - 1], v[static_cast<std::size_t>(r.below(static_cast<int>(k)))]);
}

inline Case make_case(int dim, ByteReader& in, int max_count) {
  Case c;
  c.dim = dim;
  c.n_sets = 1 + in.pick(6);
  c.collocated = in.chance(32);
  Rng& r = in.rng();
  for (int t = 0; t < c.n_sets; ++t) c.sets.push_back(make_candidate_set(dim, in, max_count));
  c.targets.dim = c.sources.dim = dim;
  for (const auto& s : c.sets) c.targets.add(s.target);
  int base = c.collocated ? c.n_sets : 0;
  Cloud& src = c.collocated ? c.targets : c.sources;
  for (const auto& s : c.sets) {
    std::vector<int> rows;
    for (int k = 0; k < s.size(); ++k) {
      rows.push_back(base + k);
      src.add(s[k]);
    }
    base += s.size();
    c.set_rows.push_back(rows);
  }
  c.candidates.assign(static_cast<std::size_t>(c.rows()), {});
  c.listed_twice.assign(static_cast<std::size_t>(c.rows()), 0);
  for (int t = 0; t < c.n_sets; ++t) {
    auto& list = c.candidates[static_cast<std::size_t>(t)];
    list = c.set_rows[static_cast<std::size_t>(t)];
    if (c.collocated && in.chance(128)) list.push_back(t);  // the target itself: never selected
    if (!list.empty() && in.chance(16)) {                  // an index listed twice
      const int extra = r.between(1, 3);
      for (int e = 0; e < extra; ++e) list.push_back(list[static_cast<std::size_t>(r.below(static_cast<int>(list.size())))]);
      c.listed_twice[static_cast<std::size_t>(t)] = 1;
    }
    if (in.flag()) shuffle(list, r);
  }
  return c;
}

// --- calls ------------------------------------------------------------------

template <int MaxC>
Result run(const Case& c, const InteriorHullParams& p, const HostInputs& inputs, const Lists& candidates,
           double scale = 1.0) {
  using Space = Kokkos::DefaultHostExecutionSpace;
  if (scale == 1.0)
    return test::hull::run_hull<Space, MaxC>(c.targets, c.collocated ? nullptr : &c.sources, candidates, p, inputs);
  Cloud t = c.targets, s = c.sources;
  for (double& v : t.x) v *= scale;
  for (double& v : s.x) v *= scale;
  return test::hull::run_hull<Space, MaxC>(t, c.collocated ? nullptr : &s, candidates, p, inputs);
}

// Exactly at the target: such a candidate is coincident whatever the frame.
inline bool same_point(const double* a, const double* b, int dim) {
  for (int k = 0; k < dim; ++k)
    if (a[k] != b[k]) return false;
  return true;
}

// The invariants of one call, for every target row.
// `label()` names the call in failure messages (built only then).
template <int MaxC, class Label>
void check_selection(const Case& c, const Label& label, const InteriorHullParams& p, const HostInputs& inputs,
                     const Lists& candidates, const Result& res) {
  const int dim = c.dim;
  HULLPOINT_FUZZ_CHECK(static_cast<int>(res.status.size()) == c.rows() &&
                           static_cast<int>(res.neighbors.size()) == c.rows(),
                       label() << ": " << res.status.size() << " status words for " << c.rows() << " targets");
  for (int i = 0; i < c.rows(); ++i) {
    const std::uint32_t s = res.status[static_cast<std::size_t>(i)];
    const auto& sel = res.neighbors[static_cast<std::size_t>(i)];
    const auto& list = candidates[static_cast<std::size_t>(i)];
    const double* xi = c.targets[i];
    auto where = [&] {
      std::ostringstream o;
      o << label() << ", status " << st::describe(s) << ", selected";
      for (int j : sel) o << " " << j;
      o << "; " << c.describe(i);
      return o.str();
    };
    HULLPOINT_FUZZ_CHECK((s & ~known_bits) == 0u, "unknown status bits " << s << "; " << where());
    for (std::size_t k = 0; k < sel.size(); ++k) {
      const int j = sel[k];
      HULLPOINT_FUZZ_CHECK(k == 0 || sel[k - 1] < j, "selection not strictly ascending; " << where());
      HULLPOINT_FUZZ_CHECK(std::find(list.begin(), list.end(), j) != list.end(),
                           "selected " << j << ", not a candidate; " << where());
      HULLPOINT_FUZZ_CHECK(!(c.collocated && j == i), "selected the target itself; " << where());
      HULLPOINT_FUZZ_CHECK(finite_row(c.source(j), dim), "selected " << j << " with a non-finite position; " << where());
      HULLPOINT_FUZZ_CHECK(!same_point(c.source(j), xi, dim), "selected " << j << ", which coincides with the target; "
                                                                            << where());
    }
    // Non-finite target: that status alone, nothing selected.
    if (!finite_row(xi, dim)) {
      HULLPOINT_FUZZ_CHECK(s == st::not_finite && sel.empty(), "non-finite target; " << where());
      continue;
    }
    int finite = 0, entries = 0;
    bool bad_candidate = false, at_target = false;
    for (int j : list) {
      if (c.collocated && j == i) continue;
      ++entries;
      if (finite_row(c.source(j), dim)) {
        ++finite;
        at_target = at_target || same_point(c.source(j), xi, dim);
      } else {
        bad_candidate = true;
      }
    }
    bool bad_previous = false;
    if (!inputs.previous.empty())
      for (int j : inputs.previous[static_cast<std::size_t>(i)])
        if (!(c.collocated && j == i) && !finite_row(c.source(j), dim)) bad_previous = true;
    bool bad_shield = false, has_shield = false;
    if (!inputs.shielding.empty())
      for (int b : inputs.shielding[static_cast<std::size_t>(i)]) {
        if (b == i) continue;
        has_shield = true;
        if (!finite_row(c.targets[b], dim)) bad_shield = true;
      }
    const bool overflow = (s & st::overflow) != 0;
    if (finite > MaxC)
      HULLPOINT_FUZZ_CHECK(overflow, finite << " finite candidates > MaxCandidates " << MaxC << "; " << where());
    if (overflow) {
      HULLPOINT_FUZZ_CHECK(sel.empty(), "overflow with a selection; " << where());
      // Within MaxCandidates only mirror images and shielding points can overflow the hull.
      if (finite <= MaxC)
        HULLPOINT_FUZZ_CHECK(inputs.planes != 0u || has_shield,
                             "overflow with " << finite << " <= " << MaxC << " candidates and no augmentation; "
                                              << where());
    } else {
      if (bad_previous)
        HULLPOINT_FUZZ_CHECK((s & st::not_finite) != 0u, "a non-finite previous neighbour is not flagged; " << where());
      if (at_target)
        HULLPOINT_FUZZ_CHECK((s & st::degenerate) != 0u, "a candidate at the target is not flagged degenerate; "
                                                             << where());
      if (entries == 0)
        HULLPOINT_FUZZ_CHECK(s == (st::too_few | st::surface | (bad_previous ? st::not_finite : 0u)) && sel.empty(),
                             "no candidates must give too_few|surface; " << where());
    }
    if (bad_candidate)  // the candidate scan runs to the end even past MaxCandidates
      HULLPOINT_FUZZ_CHECK((s & st::not_finite) != 0u, "a non-finite candidate is not flagged; " << where());
    if (s & st::not_finite)
      HULLPOINT_FUZZ_CHECK(bad_candidate || bad_previous || bad_shield,
                           "not_finite without a non-finite input; " << where());
    // Members of a duplicate group are selected together (METHOD 2.8).
    if (!overflow)
      for (std::size_t a = 0; a < list.size(); ++a)
        for (std::size_t b = 0; b < a; ++b) {
          const int ja = list[a], jb = list[b];
          if (ja == jb || (c.collocated && (ja == i || jb == i))) continue;
          if (!finite_row(c.source(ja), dim) || !same_point(c.source(ja), c.source(jb), dim)) continue;
          const bool sa = std::binary_search(sel.begin(), sel.end(), ja);
          const bool sb = std::binary_search(sel.begin(), sel.end(), jb);
          HULLPOINT_FUZZ_CHECK(sa == sb, "duplicates " << ja << " and " << jb << " selected apart; " << where());
        }
  }
  (void)p;
}


template <class Label>
void check_identical(const Case& c, const Label& what, const Result& a, const Result& b) {
  for (int i = 0; i < c.rows(); ++i) {
    const auto& na = a.neighbors[static_cast<std::size_t>(i)];
    const auto& nb = b.neighbors[static_cast<std::size_t>(i)];
    const std::uint32_t sa = a.status[static_cast<std::size_t>(i)], sb = b.status[static_cast<std::size_t>(i)];
    if (na == nb && sa == sb) continue;
    std::ostringstream o;
    o << what() << " changed the result: status " << st::describe(sa) << " vs " << st::describe(sb) << ", selected";
    for (int j : na) o << " " << j;
    o << " vs";
    for (int j : nb) o << " " << j;
    o << "; " << c.describe(i);
    HULLPOINT_FUZZ_CHECK(false, o.str());
  }
}

inline std::string describe(const InteriorHullParams& p, const HostInputs& h) {
  std::ostringstream o;
  o.precision(17);
  o << "params {blend " << p.blend << " mean " << static_cast<int>(p.blend_mean) << " power " << p.power
    << " tolerance " << p.tolerance << " ghost " << p.ghost_distance_factor << (p.ghost_distance_literal ? " literal" : "")
    << " shield " << p.shield_boundary << " add_ghost " << p.add_ghost << " eps_c " << p.coincident_tolerance
    << " floor " << p.scale_floor << " symmetry_factor " << p.symmetry_distance_factor << " rank "
    << static_cast<int>(p.rank) << " max_condition " << p.max_condition << " affine_flags " << p.affine_target_flags
    << " affine_max_condition " << p.affine_target_max_condition << " on_plane_only " << p.rank_images_on_plane_only
    << "} inputs {previous " << !h.previous.empty() << " flags " << !h.flags.empty() << " shielding "
    << !h.shielding.empty() << " normals " << !h.normals.empty() << " planes " << h.planes << "}";
  return o.str();
}

// --- random parameters and inputs ---------------------------------------------

inline double pick_of(ByteReader& in, std::initializer_list<double> v) {
  return *(v.begin() + in.pick(static_cast<int>(v.size())));
}

inline InteriorHullParams random_params(ByteReader& in) {
  InteriorHullParams p;
  p.blend = in.flag() ? pick_of(in, {0.0, 0.75, 1.0}) : in.unit();
  p.blend_mean = static_cast<BlendMean>(in.pick(3));
  p.power = in.flag() ? 2.0 : pick_of(in, {1.5, 3.0, 1.05, 6.0, 1.0 + in.real(0.01, 4.0)});
  p.tolerance = in.flag() ? 1e-9 : pick_of(in, {0.0, 1e-12, 1e-6, 1e-3, 0.1});
  p.ghost_distance_factor = in.flag() ? 1.0 : pick_of(in, {0.25, 4.0, 1e-6, 1e6});
  p.ghost_distance_literal = in.chance(24);
  p.shield_boundary = in.byte() >= 64;
  p.add_ghost = in.byte() >= 64;
  p.coincident_tolerance = in.flag() ? 1e-8 : pick_of(in, {0.0, 1e-12, 1e-4, 0.5});
  p.scale_floor = in.flag() ? 1e-3 : pick_of(in, {1.0, 1e-12, 0.5});
  p.symmetry_distance_factor = in.flag() ? 2.0 : pick_of(in, {0.0, 0.5, 1e3});
  p.rank = static_cast<RankRequirement>(in.pick(3));
  // Not 1 (an exactly isotropic stencil sits on that threshold) nor >= 1/eps
  // (the decision is round-off): both make the rank check depend on the
  // order of its sums, which the permutation check would report.
  p.max_condition = in.flag() ? 1e8 : pick_of(in, {1.5, 10.0, 1e4, 1e12});
  p.affine_target_flags = in.flag() ? 0u : static_cast<std::uint32_t>(in.byte() & 0x1F);
  p.affine_target_max_condition = pick_of(in, {1e4, 1.5, 1e12});
  p.rank_images_on_plane_only = in.flag();
  return p;
}

inline std::vector<int> previous_list(const Case& c, int i, ByteReader& in) {
  std::vector<int> list;
  for (int j : c.candidates[static_cast<std::size_t>(i)])
    if (!(c.collocated && j == i)) list.push_back(j);
  Rng& r = in.rng();
  if (in.flag()) {  // the nearest k: what a previous step would have selected, roughly
    const double* xi = c.targets[i];
    std::stable_sort(list.begin(), list.end(), [&](int a, int b) {
      return test::hull::dist2(c.source(a), xi, c.dim) < test::hull::dist2(c.source(b), xi, c.dim);
    });
  } else {
    shuffle(list, r);
  }
  const int n = static_cast<int>(list.size());
  list.resize(static_cast<std::size_t>(n == 0 ? 0 : r.between(std::min(n, c.dim), n)));
  return list;
}

inline HostInputs random_inputs(const Case& c, ByteReader& in) {
  HostInputs h;
  Rng& r = in.rng();
  const int n = c.rows();
  if (in.flag()) {
    h.previous.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) h.previous[static_cast<std::size_t>(i)] = previous_list(c, i, in);
    if (in.chance(32) && n > 0 && !c.collocated && c.sources.size() > 0)  // a previous neighbour outside the candidates
      h.previous[static_cast<std::size_t>(r.below(n))].push_back(r.below(c.sources.size()));
  }
  if (in.chance(64)) {
    h.flags.resize(static_cast<std::size_t>(n));
    for (auto& f : h.flags) f = r.chance(0.5) ? flags::boundary : static_cast<std::uint32_t>(r.below(32));
  }
  if (in.chance(64)) {
    h.shielding.resize(static_cast<std::size_t>(n));
    for (auto& l : h.shielding) {
      const int k = r.below(4);
      for (int e = 0; e < k; ++e) l.push_back(r.below(n));
    }
  }
  if (in.chance(64)) {
    for (int i = 0; i < n; ++i) {
      const int kind = r.below(4);
      double e[3];
      detail::unit_vector(r, c.dim, e);
      for (int a = 0; a < c.dim; ++a)
        h.normals.push_back(kind == 0 ? e[a] : kind == 1 ? 0.0 : kind == 2 ? std::numeric_limits<double>::quiet_NaN()
                                                                           : 1e200 * e[a]);
    }
  }
  if (in.chance(64)) h.planes = static_cast<std::uint32_t>(r.between(1, (1 << c.dim) - 1)) << 2;  // flags::symmetry(a)
  return h;
}

// An invalid parameter: the host call must throw hullpoint::Error naming it.
inline bool break_params(InteriorHullParams& p, int which) {
  switch (which) {
    case 0: p.power = 1.0; return true;
    case 1: p.blend = -0.5; return true;
    case 2: p.tolerance = 1.0; return true;
    case 3: p.ghost_distance_factor = std::numeric_limits<double>::quiet_NaN(); return true;
    case 4: p.coincident_tolerance = -1.0; return true;
    case 5: p.scale_floor = 0.0; return true;
    case 6: p.max_condition = 0.5; return true;
    default: p.power = std::numeric_limits<double>::infinity(); return true;
  }
}

// --- the oracle -------------------------------------------------------------------

template <int MaxC>
void oracle_pass(const Case& c, ByteReader& in, bool blended) {
  InteriorHullParams p;
  p.shield_boundary = false;
  p.rank = RankRequirement::none;
  p.power = in.flag() ? 2.0 : pick_of(in, {1.5, 3.0, 1.0 + in.real(0.2, 3.0)});
  HostInputs h;
  if (blended) {
    p.blend = in.flag() ? 0.75 : in.unit();
    p.blend_mean = static_cast<BlendMean>(in.pick(3));
    h.previous.resize(static_cast<std::size_t>(c.rows()));
    for (int i = 0; i < c.n_sets; ++i) h.previous[static_cast<std::size_t>(i)] = previous_list(c, i, in);
  }
  const Result res = run<MaxC>(c, p, h, c.candidates);
  check_selection<MaxC>(
      c, [&] { return std::string(blended ? "oracle call, blended" : "oracle call, isotropic"); }, p, h, c.candidates,
      res);
  for (int i = 0; i < c.n_sets; ++i) {
    const CandidateSet& s = c.sets[static_cast<std::size_t>(i)];
    if (!s.pristine || c.listed_twice[static_cast<std::size_t>(i)] || s.size() > MaxC) continue;
    const auto& list = c.candidates[static_cast<std::size_t>(i)];
    std::vector<int> ids;  // candidate rows, without the target itself
    std::vector<double> x, prev;
    for (int j : list) {
      if (c.collocated && j == i) continue;
      ids.push_back(j);
      for (int a = 0; a < c.dim; ++a) x.push_back(c.source(j)[a] - c.targets[i][a]);
    }
    if (blended)
      for (int j : h.previous[static_cast<std::size_t>(i)])
        for (int a = 0; a < c.dim; ++a) prev.push_back(c.source(j)[a] - c.targets[i][a]);
    const std::vector<double> xi =
        blended ? blended_coordinates(c.dim, x, prev, p.blend, p.blend_mean, p.scale_floor) : x;
    const HullOracle o = hull_oracle(c.dim, xi, p.power);
    if (!o.usable) {
      count("oracle-skipped");
      continue;
    }
    std::vector<int> expected;
    for (int v : o.vertices) expected.push_back(ids[static_cast<std::size_t>(v)]);
    std::sort(expected.begin(), expected.end());
    const std::uint32_t s_i = res.status[static_cast<std::size_t>(i)];
    const auto& got = res.neighbors[static_cast<std::size_t>(i)];
    auto where = [&] {
      std::ostringstream w;
      w << (blended ? "blended" : "isotropic") << " power " << p.power << " blend " << p.blend << " mean "
        << static_cast<int>(p.blend_mean) << ", status " << st::describe(s_i) << ", selected";
      for (int j : got) w << " " << j;
      w << ", Qhull";
      for (int j : expected) w << " " << j;
      w << "; " << c.describe(i);
      return w.str();
    };
    HULLPOINT_FUZZ_CHECK(got == expected, "selection differs from the Qhull hull of the inverted points; " << where());
    HULLPOINT_FUZZ_CHECK((s_i & ~st::surface) == 0u, "general-position set flagged; " << where());
    if (o.origin_inside >= 0)
      HULLPOINT_FUZZ_CHECK(((s_i & st::surface) != 0u) == (o.origin_inside == 0),
                           "surface flag disagrees with Qhull (origin " << (o.origin_inside ? "inside" : "outside")
                                                                        << "); " << where());
    count("oracle-checked");
    if (blended) count("oracle-checked-blended");
  }
}

// 2^k for the scaled call when every squared offset and coordinate stays in
// [1e-300, 1e300] (normal numbers, so scaling is exact); 0 when none fits.
inline double exact_scale(const Case& c, const HostInputs& h, ByteReader& in) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  auto take = [&](double v) {
    v = std::abs(v);
    if (!std::isfinite(v) || v == 0.0) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  };
  const int dim = c.dim;
  for (double v : c.targets.x) take(v);
  for (double v : c.sources.x) take(v);
  auto offsets = [&](const Lists& lists, bool of_targets) {
    for (std::size_t i = 0; i < lists.size(); ++i)
      for (int j : lists[i]) {
        const double* q = of_targets ? c.targets[j] : c.source(j);
        for (int a = 0; a < dim; ++a) take(q[a] - c.targets[static_cast<int>(i)][a]);
      }
  };
  offsets(c.candidates, false);
  offsets(h.previous, false);
  offsets(h.shielding, true);
  if (hi == 0.0 || hi > 1e150 || lo < 1e-150) return 0.0;  // the unscaled call must be in range too
  const int k = in.flag() ? (in.flag() ? 500 : -500) : in.integer(-400, 400);
  for (int kk = k; kk != 0; kk /= 2) {  // the largest |k| toward zero that fits
    const double s = std::ldexp(1.0, kk);
    if (hi * s <= 1e150 && lo * s >= 1e-150) return s;
  }
  return 0.0;
}

}  // namespace hull_fuzz

template <int Dim, int MaxC>
int fuzz_interior_hull(const std::uint8_t* data, std::size_t size) {
  using namespace hull_fuzz;
  ensure_kokkos();
  summary_at_exit();
  note_input(Dim == 2 ? "fuzz_hull_2d" : "fuzz_hull_3d");
  ByteReader in(data, size);
  const Case c = make_case(Dim, in, MaxC);
  count("sets", static_cast<std::uint64_t>(c.n_sets));

  bool any_pristine = false;
  for (const auto& s : c.sets) any_pristine = any_pristine || s.pristine;
  if (any_pristine) {
    oracle_pass<MaxC>(c, in, false);
    oracle_pass<MaxC>(c, in, true);
  }

  InteriorHullParams p = random_params(in);
  const HostInputs h = random_inputs(c, in);
  if (in.chance(4)) {
    InteriorHullParams bad = p;
    break_params(bad, in.pick(8));
    bool threw = false;
    try {
      run<MaxC>(c, bad, h, c.candidates);
    } catch (const Error& e) {
      threw = std::string(e.what()).find("select_interior_hull") != std::string::npos;
    }
    HULLPOINT_FUZZ_CHECK(threw, "invalid parameters were not rejected by a hullpoint::Error naming the call");
    count("invalid-params-rejected");
  }
  const Result res = run<MaxC>(c, p, h, c.candidates);
  check_selection<MaxC>(c, [&] { return "random call (" + describe(p, h) + ")"; }, p, h, c.candidates, res);

  // Shuffled lists: the same selection and status.
  Lists shuffled = c.candidates;
  HostInputs hs = h;
  for (auto& l : shuffled) shuffle(l, in.rng());
  for (auto& l : hs.previous) shuffle(l, in.rng());
  for (auto& l : hs.shielding) shuffle(l, in.rng());
  check_identical(c, [&] { return "shuffling the lists (" + describe(p, h) + ")"; }, res, run<MaxC>(c, p, hs, shuffled));

  // Exact in binary only where every operation is: not with the literal
  // ghost distance (beta lambda_max is not a length), nor with the geometric
  // blend (pow(s, b) of a scaled s rounds differently).
  const bool covariant = !p.ghost_distance_literal && (h.previous.empty() || p.blend_mean != BlendMean::geometric);
  if (covariant) {
    const double s = exact_scale(c, h, in);
    if (s != 0.0 && s != 1.0) {
      const Result scaled = run<MaxC>(c, p, h, c.candidates, s);
      check_identical(
          c, [&] { return "scaling every coordinate by 2^" + std::to_string(std::ilogb(s)) + " (" + describe(p, h) + ")"; },
          res, scaled);
      count("scale-checked");
    }
  }
  return 0;
}

}  // namespace hullpoint::fuzz
