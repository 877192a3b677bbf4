#pragma once
// The per-target selection of METHOD 2.9, one thread per target: gather the
// candidates, scale (N2-N5), invert (N6), hull (N7), augment boundary
// targets (N8-N11) and mirror across symmetry planes, rank fallback (2.6).
// The result is a bit mask over the target's candidate list plus a status
// word; interior_hull_output.hpp turns the masks into the CSR list.

#include <hullpoint/core/mat.hpp>
#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/core/particle_flags.hpp>
#include <hullpoint/core/views.hpp>
#include <hullpoint/kernels/detail/anisotropic_scaling.hpp>
#include <hullpoint/kernels/detail/boundary_shielding.hpp>
#include <hullpoint/kernels/detail/hull_2d.hpp>
#include <hullpoint/kernels/detail/hull_3d.hpp>
#include <hullpoint/kernels/detail/hull_point_set.hpp>
#include <hullpoint/kernels/detail/rank_fallback.hpp>
#include <hullpoint/kernels/interior_hull_params.hpp>

#include <cstdint>

namespace hullpoint::detail::hull {

template <int Dim, int Cap>
struct HullEngine;
template <int Cap>
struct HullEngine<2, Cap> {
  Polygon<Cap> storage;
  KOKKOS_INLINE_FUNCTION Outcome select(PointSet<2, Cap>& S, double tol, bool* on_hull) {
    return select_2d(S.y, S.ynorm, S.order, S.nrep, tol, storage, on_hull);
  }
};
template <int Cap>
struct HullEngine<3, Cap> {
  Polyhedron<Cap> storage;
  KOKKOS_INLINE_FUNCTION Outcome select(PointSet<3, Cap>& S, double tol, bool* on_hull) {
    return select_3d(S.y, S.ynorm, S.order, S.nrep, tol, storage, on_hull);
  }
};

// Everything one thread keeps, uninitialised on purpose: each part is
// written before it is read.
template <int Dim, int MaxC, int Cap>
struct Workspace {
  double x[MaxC][Dim];  // x_j - x_i of the finite candidates
  int pos[MaxC];        // position in the target's candidate list
  int src[MaxC];        // source index
  int hp[MaxC];         // point in the hull set; -1 when coincident with i
  int group[MaxC];      // duplicate group (its representative hull point); -1 when excluded
  double r[MaxC];       // |xi| (normalised)
  bool use[MaxC];       // finite and not coincident with i
  bool sel[MaxC];
  bool keep[MaxC];      // the selection before the rank fallback
  int by_distance[MaxC];
  bool on_hull[Cap];
  PointSet<Dim, Cap> set;
  HullEngine<Dim, Cap> engine;
};

template <int Dim>
KOKKOS_INLINE_FUNCTION void apply_frame(const Mat<Dim>& M, double scale, const double* x, double* xi) {
  for (int k = 0; k < Dim; ++k) {
    double s = 0.0;
    for (int a = 0; a < Dim; ++a) s += M(k, a) * x[a];
    xi[k] = scale * s;
  }
}

template <int Dim>
KOKKOS_INLINE_FUNCTION double norm_of(const double* v) {
  double s = 0.0;
  for (int a = 0; a < Dim; ++a) s += v[a] * v[a];
  return math::sqrt(s);
}

// rel = x_j - x_i from row j of a position View; false when a coordinate
// is not finite.
template <int Dim, class X>
KOKKOS_INLINE_FUNCTION bool finite_offset(const X& x, int j, const double* xi, double* rel) {
  bool finite = true;
  for (int a = 0; a < Dim; ++a) {
    rel[a] = x(j, a) - xi[a];
    finite = finite && math::isfinite(rel[a]);
  }
  return finite;
}

template <int Dim, int MaxC, int Cap, class TargetX, class SourceX, class Mem>
struct SelectInteriorHull {
  static constexpr int words = (MaxC + 63) / 64;
  using MaskView = Kokkos::View<std::uint64_t**, Kokkos::LayoutRight, Mem>;

  TargetX targets_x;
  SourceX sources_x;
  NeighborList<Mem> candidates;
  NeighborList<Mem> previous;
  NeighborList<Mem> shielding;
  FlagView<Mem> target_flags;
  VectorView<Mem> outward_normals;
  std::uint32_t symmetry_planes;
  InteriorHullParams params;
  bool collocated;
  bool has_previous, has_flags, has_shielding, has_normals;
  MaskView mask;
  Kokkos::View<std::uint32_t*, Mem> status;

  KOKKOS_INLINE_FUNCTION void operator()(int i) const {
    Workspace<Dim, MaxC, Cap> w;
    int n = 0;
    const std::uint32_t st = select(i, w, n);
    std::uint64_t bits[words];
    for (int k = 0; k < words; ++k) bits[k] = 0;
    if (!(st & neighbor_status::overflow)) {
      for (int s = 0; s < n; ++s)
        if (w.sel[s]) bits[w.pos[s] >> 6] |= std::uint64_t(1) << (w.pos[s] & 63);
    }
    for (int k = 0; k < words; ++k) mask(i, k) = bits[k];
    status(i) = st;
  }

  // Runs one hull pass over the current point set and maps it to the candidates.
  KOKKOS_INLINE_FUNCTION Outcome hull_pass(Workspace<Dim, MaxC, Cap>& w, int n, bool points_added) const {
    if (points_added) canonicalize(w.set, params.coincident_tolerance, params.power);
    const double tol = params.tolerance * w.set.ynorm[w.set.order[0]];
    const Outcome out = w.engine.select(w.set, tol, w.on_hull);
    for (int s = 0; s < n; ++s) w.sel[s] = w.use[s] && (out.failed || w.on_hull[w.set.rep[w.hp[s]]]);
    return out;
  }

  KOKKOS_INLINE_FUNCTION std::uint32_t select(int i, Workspace<Dim, MaxC, Cap>& w, int& n) const {
    using namespace neighbor_status;
    std::uint32_t st = ok;
    double xi[Dim];
    for (int a = 0; a < Dim; ++a) xi[a] = targets_x(i, a);
    n = 0;
    for (int a = 0; a < Dim; ++a)
      if (!math::isfinite(xi[a])) return not_finite;

    // Candidates: finite offsets, never i itself. Past MaxC the scan goes
    // on for non-finite entries, so the status does not depend on list order.
    const int c0 = candidates.offsets(i), c1 = candidates.offsets(i + 1);
    bool overflowed = false;
    for (int k = 0; k < c1 - c0; ++k) {
      const int j = candidates.indices(c0 + k);
      if (collocated && j == i) continue;
      double rel[Dim];
      if (!finite_offset<Dim>(sources_x, j, xi, rel)) {
        st |= not_finite;
        continue;
      }
      if (n == MaxC) {
        overflowed = true;
        continue;
      }
      for (int a = 0; a < Dim; ++a) w.x[n][a] = rel[a];
      w.pos[n] = k;
      w.src[n] = j;
      ++n;
    }
    if (overflowed) return st | overflow;

    // Scaled frame from the previous neighbors (N2-N4).
    ScaledFrame<Dim> frame = isotropic_frame<Dim>();
    if (has_previous) {
      // Summed in ascending source index, so that the round-off of A does
      // not depend on the list's order; a selection's own output is sorted
      // already and takes the single pass.
      const int p0 = previous.offsets(i), p1 = previous.offsets(i + 1);
      bool ascending = true;
      for (int k = p0 + 1; k < p1; ++k) ascending = ascending && previous.indices(k - 1) <= previous.indices(k);
      Mat<Dim> A = Mat<Dim>::zero();
      int count = 0;
      int k = p0, last = -1;
      for (;;) {
        int j = -1, times = 1;
        if (ascending) {
          if (k == p1) break;
          j = previous.indices(k++);
        } else {  // the next larger index and its multiplicity
          times = 0;
          for (int q = p0; q < p1; ++q) {
            const int c = previous.indices(q);
            if (c > last && (times == 0 || c < j)) {
              j = c;
              times = 1;
            } else if (times > 0 && c == j) {
              ++times;
            }
          }
          if (times == 0) break;
          last = j;
        }
        if (collocated && j == i) continue;
        Vec<Dim> rel;
        if (!finite_offset<Dim>(sources_x, j, xi, rel.v)) {
          st |= not_finite;
          continue;
        }
        for (int t = 0; t < times; ++t) add_outer(A, 1.0, rel, rel);
        count += times;
      }
      frame = blended_frame<Dim>(A, count, params.blend, params.blend_mean, params.scale_floor);
    }

    // Scaled coordinates (N5), normalised so that the farthest candidate is
    // at 1; candidates coincident with i (METHOD 2.8) are excluded. The set
    // holds xi and |xi|^2 at slot s first, then is compacted.
    double r2max = 0.0;
    for (int s = 0; s < n; ++s) {
      double* v = w.set.xi[s];
      if (frame.scaled) apply_frame<Dim>(frame.M, 1.0, w.x[s], v);
      else
        for (int a = 0; a < Dim; ++a) v[a] = w.x[s][a];
      double r2 = 0.0;
      for (int a = 0; a < Dim; ++a) r2 += v[a] * v[a];
      w.set.r[s] = r2;
      r2max = math::max(r2max, r2);
    }
    if (!(r2max > 0.0) || !math::isfinite(r2max)) {  // no candidates, or all at x_i
      if (n > 0) st |= degenerate;
      for (int s = 0; s < n; ++s) w.sel[s] = false;
      return st | too_few | surface;
    }
    const double scale = 1.0 / math::sqrt(r2max), scale2 = scale * scale;
    const double eps_c = params.coincident_tolerance;
    double nearest2 = 1e300;  // x-space distance^2 of the nearest non-coincident candidate
    int m = 0;
    for (int s = 0; s < n; ++s) {
      const double r2 = w.set.r[s] * scale2;
      w.use[s] = r2 > 0.0 && r2 >= eps_c * eps_c;  // x_i itself cannot be inverted, even with eps_c = 0
      w.hp[s] = -1;
      w.r[s] = 0.0;
      if (!w.use[s]) {
        st |= degenerate;
        continue;
      }
      for (int a = 0; a < Dim; ++a) w.set.xi[m][a] = scale * w.set.xi[s][a];
      w.set.r[m] = math::sqrt(r2);
      w.set.source[m] = s;
      w.r[s] = w.set.r[m];
      w.hp[s] = m++;
      double x2 = 0.0;
      for (int a = 0; a < Dim; ++a) x2 += w.x[s][a] * w.x[s][a];
      nearest2 = math::min(nearest2, x2);
    }
    w.set.n = m;
    const double nearest = math::sqrt(nearest2);
    canonicalize(w.set, eps_c, params.power);
    if (w.set.has_duplicates) st |= degenerate;

    bool surface_found = false;
    if (w.set.nrep < Dim + 1) {  // too few to enclose anything: N(i) = C(i)
      for (int s = 0; s < n; ++s) w.sel[s] = w.use[s];
      for (int s = 0; s < n; ++s) w.group[s] = w.use[s] ? w.set.rep[w.hp[s]] : -1;
      st |= too_few | surface;
      dedupe_indices(w, n);
      return st;
    }

    // Mirror images across the symmetry planes near i, inside the candidate ball.
    const int n_real = w.set.n;
    const double ell = frame.has_tensor && frame.lambda_max > 0.0 ? math::sqrt(frame.lambda_max) : nearest;
    const int active =
        symmetry_planes ? active_planes<Dim>(symmetry_planes, xi, params.symmetry_distance_factor * ell) : 0;
    if (active) {
      for (int g = 1; g < (1 << Dim); ++g) {
        if (g & ~active) continue;
        for (int s = 0; s < n; ++s) {
          if (!w.use[s]) continue;
          double m[Dim], v[Dim];
          mirror_offset<Dim>(w.x[s], xi, g, m);
          apply_frame<Dim>(frame.M, scale, m, v);
          const double r = norm_of<Dim>(v);
          if (r > 1.0 + 1e-12 || r < eps_c || !(r > 0.0)) continue;
          if (!push_point(w.set, v, -1)) return st | overflow;
        }
      }
    }
    const int n_pass_a = w.set.n;

    Outcome out = hull_pass(w, n, w.set.n > n_real);
    bool failed = out.failed;
    if (out.degenerate || out.failed) st |= degenerate;
    surface_found = out.surface;
    if (surface_found) st |= surface;

    // Boundary augmentation (N8-N11): shielding points and a ghost take part
    // in the hull and are never selected.
    const bool flagged = has_flags && (target_flags(i) & flags::boundary);
    if (params.shield_boundary && (flagged || surface_found) && !failed) {
      if (has_shielding) {
        bool full = false;  // as for the candidates: the scan goes on for non-finite entries
        for (int k = shielding.offsets(i); k < shielding.offsets(i + 1); ++k) {
          const int b = shielding.indices(k);
          if (b == i) continue;
          double rel[Dim], v[Dim];
          if (!finite_offset<Dim>(targets_x, b, xi, rel)) {
            st |= not_finite;
            continue;
          }
          apply_frame<Dim>(frame.M, scale, rel, v);
          const double r = norm_of<Dim>(v);
          if (r < eps_c || !(r > 0.0) || full) continue;
          full = !push_point(w.set, v, -1);
        }
        if (full) return st | overflow;
      }
      double nrm[Dim];
      bool have_normal = false;
      if (has_normals) {
        for (int a = 0; a < Dim; ++a) nrm[a] = outward_normals(i, a);
        have_normal = normalize_normal<Dim>(nrm);
      }
      if (!have_normal) {
        int nd = 0;  // the candidate slots in canonical order (the set as the first pass sorted it)
        for (int t = 0; t < n_pass_a; ++t)
          if (w.set.source[w.set.sorted[t]] >= 0) w.by_distance[nd++] = w.set.source[w.set.sorted[t]];
        have_normal = normal_from_candidates<Dim>(w.x, w.use, w.by_distance, nd, nrm);
      }
      if (have_normal && params.add_ghost) {
        const double dg = ghost_distance(params.ghost_distance_factor, params.ghost_distance_literal,
                                         frame.has_tensor, frame.lambda_max, nearest);
        double g0[Dim];
        for (int a = 0; a < Dim; ++a) g0[a] = dg * nrm[a];
        for (int g = 0; g < (1 << Dim); ++g) {  // the ghost and its mirror images
          if (g & ~active) continue;
          double m[Dim], v[Dim];
          if (g == 0) {
            for (int a = 0; a < Dim; ++a) m[a] = g0[a];
          } else {
            mirror_offset<Dim>(g0, xi, g, m);
          }
          apply_frame<Dim>(frame.M, scale, m, v);
          const double r = norm_of<Dim>(v);
          if (r < eps_c || !(r > 0.0)) continue;
          if (!push_point(w.set, v, -1)) return st | overflow;
        }
      }
      if (w.set.n > n_pass_a) {
        out = hull_pass(w, n, true);
        if (out.degenerate || out.failed) st |= degenerate;
      }
    }

    // Rank check and fallback (METHOD 2.6): nearest remaining candidates first.
    // Targets flagged affine_target_flags need dim + 1 affinely independent
    // neighbours and a better-conditioned set (InteriorHullParams).
    const bool affine_target = has_flags && (target_flags(i) & params.affine_target_flags);
    const RankRequirement rank = affine_target ? RankRequirement::affine : params.rank;
    const double max_condition = affine_target ? params.affine_target_max_condition : params.max_condition;
    if (rank != RankRequirement::none) {
      for (int s = 0; s < n; ++s) w.group[s] = w.use[s] ? w.set.rep[w.hp[s]] : -1;
      int nd = 0;
      for (int t = 0; t < w.set.n; ++t) {
        const int p = w.set.sorted[t];
        if (w.set.source[p] >= 0) w.by_distance[nd++] = w.set.source[p];
      }
      bool enough = false;
      // With rank_images_on_plane_only the images count only for a target on
      // the plane, as the dual stepper mirrors only those (symmetry_mirrors.hpp).
      const int rank_planes = params.rank_images_on_plane_only
                                  ? active_planes<Dim>(symmetry_planes, xi, params.tolerance * ell) & active
                                  : active;
      const int added = rank_fallback<Dim>(w.x, w.by_distance, nd, w.r, w.group, w.sel, n, rank_planes, xi, rank,
                                           max_condition, params.tolerance, w.keep, enough);
      if (added > 0) st |= fallback_used;
      if (!enough) st |= too_few;
    }
    dedupe_indices(w, n);
    return st;
  }

  // A source listed twice for one target is selected once.
  KOKKOS_INLINE_FUNCTION void dedupe_indices(Workspace<Dim, MaxC, Cap>& w, int n) const {
    if (!w.set.has_duplicates) return;
    for (int s = 1; s < n; ++s) {
      if (!w.sel[s]) continue;
      for (int q = 0; q < s; ++q)
        if (w.sel[q] && w.src[q] == w.src[s]) {
          w.sel[s] = false;
          break;
        }
    }
  }
};

}  // namespace hullpoint::detail::hull
