#pragma once
// The alternative METHOD 2 allows for enclosed particles, measured against
// the hull engine (hull_engine.cpp) and not used by the library: the
// Voronoi cell of the origin in the scaled coordinates, clipped by the
// bisector of each candidate, nearest first (Sutherland-Hodgman, one
// half-plane at a time).
//
// It answers (N7) with the hull's tolerance: with p = 2 a cell vertex v is
// the centre of a hull facet's circle, the facet's offset is 1/(2|v|), and
// the distance of y_j = x_j/|x_j|^2 from that facet is
// (v.x_j - |x_j|^2/2) / (|v| |x_j|^2). So the security stop
// 1/|x_j| < 1/(2 max|v|) - tol and the tests below are the hull's, term by
// term; a cell that keeps an edge of its starting box is not enclosed.

#include <hullpoint/kernels/detail/hull_outcome.hpp>

#include <algorithm>
#include <cmath>

namespace hullpoint::bench {

template <int Cap>
struct ClipCell {
  // Each clip adds at most one vertex: 4 + Cap at the end, one more within a clip.
  static constexpr int max_vertices = Cap + 6;
  // Vertex k, |v_k|, and the point whose bisector carries edge k -> k+1
  // (-1: the starting box); t* is the next polygon while one is clipped.
  double vx[max_vertices], vy[max_vertices], vr[max_vertices], s[max_vertices];
  int gen[max_vertices];
  double tx[max_vertices], ty[max_vertices];
  int tg[max_vertices];
  bool pending[Cap];  // within the tolerance of the cell at some time: final test
  bool edge[Cap];
  int m;
};

// x: scaled candidates (|x| <= 1), r = |x|, order: ascending r. on_hull as
// select_2d's; tol absolute in inverted space (tau / min r).
template <int Cap>
detail::hull::Outcome voronoi_clip_2d(const double (*x)[2], const double* r, const int* order, int n, double tol,
                                      ClipCell<Cap>& C, bool* on_hull) {
  detail::hull::Outcome out{false, false, false};
  for (int k = 0; k < n; ++k) {
    C.pending[order[k]] = false;
    C.edge[order[k]] = false;
    on_hull[order[k]] = false;
  }
  // The box [-1, 1]^2 holds the cell of any particle its candidates enclose
  // at normal spacings; a cell reaching it counts as not enclosed.
  const double bx[4] = {-1.0, 1.0, 1.0, -1.0}, by[4] = {-1.0, -1.0, 1.0, 1.0};
  C.m = 4;
  for (int k = 0; k < 4; ++k) {
    C.vx[k] = bx[k];
    C.vy[k] = by[k];
    C.vr[k] = std::sqrt(2.0);
    C.gen[k] = -1;
  }
  double rmax = std::sqrt(2.0);
  const double eps = detail::hull::merge_eps / r[order[0]];
  int processed = 0;
  for (int k = 0; k < n; ++k) {
    const int p = order[k];
    const double qx = x[p][0], qy = x[p][1], r2 = r[p] * r[p], h = 0.5 * r2;
    if (1.0 / r[p] < 0.5 / rmax - tol) break;  // this and every later bisector miss the cell
    processed = k + 1;
    double cut = -1e300;
    for (int v = 0; v < C.m; ++v) {
      C.s[v] = C.vx[v] * qx + C.vy[v] * qy - h;
      cut = std::max(cut, C.s[v] - eps * r2 * C.vr[v]);
    }
    if (!(cut > 0.0)) {
      double near = -1e300;
      for (int v = 0; v < C.m; ++v) near = std::max(near, C.s[v] + tol * r2 * C.vr[v]);
      if (near >= 0.0) C.pending[p] = true;
      continue;
    }
    int t = 0;
    for (int v = 0; v < C.m; ++v) {
      const int w = v + 1 == C.m ? 0 : v + 1;
      const bool in_v = C.s[v] <= 0.0, in_w = C.s[w] <= 0.0;
      if (in_v) {
        C.tx[t] = C.vx[v];
        C.ty[t] = C.vy[v];
        C.tg[t++] = C.gen[v];
      } else if (C.gen[v] >= 0) {
        C.pending[C.gen[v]] = true;  // its edge may be gone: test it at the end
      }
      if (in_v != in_w) {
        const double a = C.s[v] / (C.s[v] - C.s[w]);
        C.tx[t] = C.vx[v] + a * (C.vx[w] - C.vx[v]);
        C.ty[t] = C.vy[v] + a * (C.vy[w] - C.vy[v]);
        C.tg[t++] = in_v ? p : C.gen[v];
      }
    }
    C.m = t;
    rmax = 0.0;
    for (int v = 0; v < t; ++v) {  // a separate loop: sqrt latency stays out of the branchy one
      C.vx[v] = C.tx[v];
      C.vy[v] = C.ty[v];
      C.gen[v] = C.tg[v];
      C.vr[v] = std::sqrt(C.vx[v] * C.vx[v] + C.vy[v] * C.vy[v]);
      rmax = std::max(rmax, C.vr[v]);
    }
  }
  for (int v = 0; v < C.m; ++v) {
    if (C.gen[v] < 0) out.surface = true;
    else C.edge[C.gen[v]] = true;
  }
  for (int k = 0; k < processed; ++k) {
    const int p = order[k];
    if (C.edge[p]) {
      on_hull[p] = true;
    } else if (C.pending[p] && 1.0 / r[p] >= 0.5 / rmax - tol) {
      const double qx = x[p][0], qy = x[p][1], r2 = r[p] * r[p], h = 0.5 * r2;
      double near = -1e300;
      for (int v = 0; v < C.m; ++v) near = std::max(near, C.vx[v] * qx + C.vy[v] * qy - h + tol * r2 * C.vr[v]);
      on_hull[p] = near >= 0.0;
    }
  }
  return out;
}

}  // namespace hullpoint::bench
