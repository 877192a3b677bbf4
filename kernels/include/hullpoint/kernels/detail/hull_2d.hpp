#pragma once
// On-hull selection (N7) for 2-D inverted points, and the 1-D case a
// collinear set reduces to.
//
// Incremental (beneath-beyond) hull in the canonical order, largest |y|
// first: near candidates, the likely vertices, come first, so the hull soon
// contains a disc of radius c_min about the origin (the image of i), and
// every later point with |y| < c_min - tol is inside it by more than the
// tolerance: the loop stops there. That is the "security radius" of a
// Voronoi-cell construction, in hull form, and it holds for any power p.
// Points found inside by less than the tolerance are re-tested against the
// final hull; points deeper than the tolerance stay unselected, because
// growing a convex set only deepens its interior points.

#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/kernels/detail/hull_outcome.hpp>

namespace hullpoint::detail::hull {

// Extremes of a 1-D set within the tolerance.
KOKKOS_INLINE_FUNCTION void select_1d(const double* t, const int* order, int n, double tol, bool* on_hull) {
  double tmin = t[order[0]], tmax = tmin;
  for (int k = 1; k < n; ++k) {
    tmin = math::min(tmin, t[order[k]]);
    tmax = math::max(tmax, t[order[k]]);
  }
  for (int k = 0; k < n; ++k) {
    const int p = order[k];
    on_hull[p] = t[p] >= tmax - tol || t[p] <= tmin + tol;
  }
}

// Convex polygon over point indices, counter-clockwise. The edge keyed by u
// runs from u to nxt[u], with outward unit normal m[u] and offset c[u].
template <int Cap>
struct Polygon {
  int nxt[Cap], prv[Cap];
  double m[Cap][2];
  double c[Cap];
  bool vertex[Cap];
  bool pending[Cap];    // inside by less than the tolerance at some time: final test
  int start;
  int nv;
};

template <int Cap>
KOKKOS_INLINE_FUNCTION bool set_edge(Polygon<Cap>& P, const double (*y)[2], int u) {
  const int w = P.nxt[u];
  const double dx = y[w][0] - y[u][0], dy = y[w][1] - y[u][1];
  const double len2 = dx * dx + dy * dy;
  if (!(len2 > 0.0)) return false;
  const double inv = 1.0 / math::sqrt(len2);
  P.m[u][0] = dy * inv;
  P.m[u][1] = -dx * inv;
  P.c[u] = P.m[u][0] * y[u][0] + P.m[u][1] * y[u][1];
  return true;
}

template <int Cap>
KOKKOS_INLINE_FUNCTION double edge_distance(const Polygon<Cap>& P, int u, const double* q) {
  return P.m[u][0] * q[0] + P.m[u][1] * q[1] - P.c[u];
}

template <int Cap>
KOKKOS_INLINE_FUNCTION double max_edge_distance(const Polygon<Cap>& P, const double* q) {
  double best = -1e300;
  int u = P.start;
  for (int e = 0; e < P.nv; ++e, u = P.nxt[u]) best = math::max(best, P.m[u][0] * q[0] + P.m[u][1] * q[1] - P.c[u]);
  return best;
}

template <int Cap>
KOKKOS_INLINE_FUNCTION double min_edge_offset(const Polygon<Cap>& P) {
  double cmin = 1e300;
  int u = P.start;
  for (int e = 0; e < P.nv; ++e, u = P.nxt[u]) cmin = math::min(cmin, P.c[u]);
  return cmin;
}

// Marks on_hull[p] for the n points order[0..n) (order[0] has the largest
// |y|); tol is absolute (tau * max|y|).
template <int Cap>
KOKKOS_INLINE_FUNCTION Outcome select_2d(const double (*y)[2], const double* ynorm, const int* order, int n,
                                         double tol, Polygon<Cap>& P, bool* on_hull) {
  Outcome out{false, false, false};
  for (int k = 0; k < n; ++k) {
    on_hull[order[k]] = false;
    P.vertex[order[k]] = false;
    P.pending[order[k]] = false;
  }
  const double eps = merge_eps * ynorm[order[0]];
  const double flat = math::max(tol, eps);  // thinner than this counts as lower-dimensional

  // Initial triangle: the first point, the point farthest from it, the point
  // farthest from their line. Too thin a triangle means a collinear set.
  const int a0 = order[0];
  int a1 = a0;
  double best = -1.0;
  for (int k = 1; k < n; ++k) {
    const int p = order[k];
    const double dx = y[p][0] - y[a0][0], dy = y[p][1] - y[a0][1];
    const double d2 = dx * dx + dy * dy;
    if (d2 > best) { best = d2; a1 = p; }
  }
  const double len01 = math::sqrt(math::max(best, 0.0));
  if (!(len01 > flat)) {  // every point within tol of one point: all on the (point-like) hull
    for (int k = 0; k < n; ++k) on_hull[order[k]] = true;
    out.surface = out.degenerate = true;
    return out;
  }
  const double ex = (y[a1][0] - y[a0][0]) / len01, ey = (y[a1][1] - y[a0][1]) / len01;
  int a2 = a0;
  double dline = -1.0;
  for (int k = 1; k < n; ++k) {
    const int p = order[k];
    const double d = math::abs(ex * (y[p][1] - y[a0][1]) - ey * (y[p][0] - y[a0][0]));
    if (d > dline) { dline = d; a2 = p; }
  }
  if (!(dline > flat)) {
    out.surface = out.degenerate = true;
    const double origin_off = math::abs(ex * (0.0 - y[a0][1]) - ey * (0.0 - y[a0][0]));
    if (origin_off <= flat) {
      // The candidates span a line through i: the hull in that subspace.
      double t[Cap];
      for (int k = 0; k < n; ++k) t[order[k]] = ex * y[order[k]][0] + ey * y[order[k]][1];
      select_1d(t, order, n, tol, on_hull);
    } else {
      // A segment away from the origin: all of it is boundary.
      for (int k = 0; k < n; ++k) on_hull[order[k]] = true;
    }
    return out;
  }
  const double orient = (y[a1][0] - y[a0][0]) * (y[a2][1] - y[a0][1]) - (y[a1][1] - y[a0][1]) * (y[a2][0] - y[a0][0]);
  const int b1 = orient > 0.0 ? a1 : a2, b2 = orient > 0.0 ? a2 : a1;
  P.nxt[a0] = b1; P.nxt[b1] = b2; P.nxt[b2] = a0;
  P.prv[b1] = a0; P.prv[b2] = b1; P.prv[a0] = b2;
  P.start = a0;
  P.nv = 3;
  P.vertex[a0] = P.vertex[a1] = P.vertex[a2] = true;
  if (!set_edge(P, y, a0) || !set_edge(P, y, b1) || !set_edge(P, y, b2)) {
    out.failed = true;
    return out;
  }
  double cmin = min_edge_offset(P);  // only grows as the hull grows

  for (int k = 1; k < n; ++k) {
    const int p = order[k];
    if (p == a1 || p == a2) continue;
    if (ynorm[p] < cmin - tol) break;  // this and every later point lie deep inside
    // The first edge p lies beyond; a full scan (p inside) also refreshes cmin.
    int u = P.start, found = -1;
    double dmax = -1e300, cfull = 1e300;
    for (int e = 0; e < P.nv; ++e, u = P.nxt[u]) {
      const double d = edge_distance(P, u, y[p]);
      if (d > eps) {
        found = u;
        break;
      }
      dmax = math::max(dmax, d);
      cfull = math::min(cfull, P.c[u]);
    }
    if (found < 0) {
      cmin = cfull;
      if (ynorm[p] < cmin - tol) break;
      if (dmax >= -tol) P.pending[p] = true;
      continue;
    }
    // The visible edges form one chain through `found`: from vertex s to vertex e.
    int s = found, steps = 0;
    while (steps < P.nv && edge_distance(P, P.prv[s], y[p]) > eps) { s = P.prv[s]; ++steps; }
    int e = P.nxt[found];
    while (steps < P.nv && edge_distance(P, e, y[p]) > eps) { e = P.nxt[e]; ++steps; }
    if (steps >= P.nv || s == e) {
      out.failed = true;
      return out;
    }
    int removed = 0;
    for (int w = P.nxt[s]; w != e; w = P.nxt[w]) {
      P.vertex[w] = false;
      P.pending[w] = true;
      ++removed;
    }
    P.nxt[s] = p; P.prv[p] = s;
    P.nxt[p] = e; P.prv[e] = p;
    P.vertex[p] = true;
    P.nv += 1 - removed;
    P.start = p;
    if (!set_edge(P, y, s) || !set_edge(P, y, p)) {
      out.failed = true;
      return out;
    }
  }

  cmin = min_edge_offset(P);
  out.surface = cmin <= tol;
  for (int k = 0; k < n; ++k) {
    const int p = order[k];
    if (P.vertex[p]) on_hull[p] = true;
    else if (P.pending[p] && ynorm[p] >= cmin - tol) on_hull[p] = max_edge_distance(P, y[p]) >= -tol;
  }
  return out;
}

}  // namespace hullpoint::detail::hull
