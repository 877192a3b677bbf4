#pragma once
// On-hull selection (N7) for 3-D inverted points: incremental hull in
// fixed-size arrays, no recursion, no heap.
//
// Same scheme as hull_2d.hpp: canonical order (largest |y| first), the
// security-radius stop once the hull holds a ball of radius c_min about the
// origin, and a final tolerance test of the points that were inside by less
// than tol. Triangular faces with edge adjacency; a new point's visible faces
// are found by a flood fill from its most visible face, their horizon edges
// get one new face each. A coplanar set reduces to the 2-D routine in its
// plane (through i) or is boundary throughout (plane away from i).

#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/kernels/detail/hull_2d.hpp>
#include <hullpoint/kernels/detail/hull_outcome.hpp>

namespace hullpoint::detail::hull {

template <int Cap>
struct Polyhedron {
  static constexpr int max_faces = 2 * Cap;
  // Face f: vertices fv[f][0..2] counter-clockwise seen from outside; fa[f][k]
  // the face across the edge fv[f][k] -> fv[f][k+1]; outward unit normal fm,
  // offset fc.
  int fv[max_faces][3];
  int fa[max_faces][3];
  double fm[max_faces][3];
  double fc[max_faces];
  double fd[max_faces];   // distance of the point being inserted, valid where fdk == its stamp
  int fdk[max_faces];
  int fvis[max_faces];    // == stamp: visible from the point being inserted
  int freelist[max_faces];
  int stack[max_faces];
  int nslots;
  int nfree;
  // Horizon bookkeeping per point: the new face whose horizon edge starts there.
  int hz_face[Cap];
  int hz_stamp[Cap];
  int hz_u[Cap], hz_v[Cap], hz_g[Cap];
  bool vertex[Cap];
  bool pending[Cap];
  // The coplanar fallback.
  Polygon<Cap> polygon;
  double y2[Cap][2];
  double yn2[Cap];
  double t[Cap];
};

template <int Cap>
KOKKOS_INLINE_FUNCTION int allocate_face(Polyhedron<Cap>& H) {
  int f;
  if (H.nfree > 0) f = H.freelist[--H.nfree];
  else if (H.nslots < Polyhedron<Cap>::max_faces) f = H.nslots++;
  else return -1;
  H.fvis[f] = -1;
  H.fdk[f] = -1;
  return f;
}

template <int Cap>
KOKKOS_INLINE_FUNCTION bool set_face(Polyhedron<Cap>& H, const double (*y)[3], int f, int a, int b, int c) {
  H.fv[f][0] = a; H.fv[f][1] = b; H.fv[f][2] = c;
  double u[3], v[3];
  for (int k = 0; k < 3; ++k) {
    u[k] = y[b][k] - y[a][k];
    v[k] = y[c][k] - y[a][k];
  }
  const double n0 = u[1] * v[2] - u[2] * v[1], n1 = u[2] * v[0] - u[0] * v[2], n2 = u[0] * v[1] - u[1] * v[0];
  const double len2 = n0 * n0 + n1 * n1 + n2 * n2;
  if (!(len2 > 0.0)) return false;
  const double inv = 1.0 / math::sqrt(len2);
  H.fm[f][0] = n0 * inv; H.fm[f][1] = n1 * inv; H.fm[f][2] = n2 * inv;
  H.fc[f] = H.fm[f][0] * y[a][0] + H.fm[f][1] * y[a][1] + H.fm[f][2] * y[a][2];
  return true;
}

// Distance of q from the line through o along the unit vector e.
KOKKOS_INLINE_FUNCTION double line_distance(const double* o, const double* e, const double* q) {
  double w[3], s = 0.0;
  for (int a = 0; a < 3; ++a) {
    w[a] = q[a] - o[a];
    s += w[a] * e[a];
  }
  double d2 = 0.0;
  for (int a = 0; a < 3; ++a) d2 += (w[a] - s * e[a]) * (w[a] - s * e[a]);
  return math::sqrt(d2);
}

template <int Cap>
KOKKOS_INLINE_FUNCTION double face_distance(const Polyhedron<Cap>& H, int f, const double* q) {
  return H.fm[f][0] * q[0] + H.fm[f][1] * q[1] + H.fm[f][2] * q[2] - H.fc[f];
}

// Index k of the edge u -> v in face g, -1 if absent.
template <int Cap>
KOKKOS_INLINE_FUNCTION int find_edge(const Polyhedron<Cap>& H, int g, int u, int v) {
  for (int k = 0; k < 3; ++k)
    if (H.fv[g][k] == u && H.fv[g][(k + 1) % 3] == v) return k;
  return -1;
}

// Reduce a coplanar set to 2-D: in-plane coordinates (e1, e2) of every point.
template <int Cap>
KOKKOS_INLINE_FUNCTION Outcome select_in_plane(const double (*y)[3], const int* order, int n, double tol,
                                               const double* e1, const double* e2, Polyhedron<Cap>& H,
                                               bool* on_hull) {
  for (int k = 0; k < n; ++k) {
    const int p = order[k];
    H.y2[p][0] = e1[0] * y[p][0] + e1[1] * y[p][1] + e1[2] * y[p][2];
    H.y2[p][1] = e2[0] * y[p][0] + e2[1] * y[p][1] + e2[2] * y[p][2];
    H.yn2[p] = math::sqrt(H.y2[p][0] * H.y2[p][0] + H.y2[p][1] * H.y2[p][1]);
  }
  // The 2-D routine wants its largest |y| first: the order is by |y| in 3-D,
  // and the in-plane norms agree up to the (tolerance-sized) offset, so
  // only the security-radius stop could suffer; give it a sorted copy.
  int sorted[Cap];
  for (int k = 0; k < n; ++k) {
    const int p = order[k];
    int u = k;
    while (u > 0 && H.yn2[sorted[u - 1]] < H.yn2[p]) {
      sorted[u] = sorted[u - 1];
      --u;
    }
    sorted[u] = p;
  }
  Outcome out = select_2d(H.y2, H.yn2, sorted, n, tol, H.polygon, on_hull);
  out.surface = out.degenerate = true;
  return out;
}

template <int Cap>
KOKKOS_INLINE_FUNCTION Outcome select_3d(const double (*y)[3], const double* ynorm, const int* order, int n,
                                         double tol, Polyhedron<Cap>& H, bool* on_hull) {
  Outcome out{false, false, false};
  for (int k = 0; k < n; ++k) {
    const int p = order[k];
    on_hull[p] = false;
    H.vertex[p] = false;
    H.pending[p] = false;
    H.hz_stamp[p] = -1;
  }
  const double eps = merge_eps * ynorm[order[0]];
  const double flat = math::max(tol, eps);

  // Initial simplex: first point, farthest from it, farthest from that line,
  // farthest from that plane; each step may find the set lower-dimensional.
  const int a0 = order[0];
  int a1 = a0;
  double best = -1.0;
  for (int k = 1; k < n; ++k) {
    const int p = order[k];
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a) d2 += (y[p][a] - y[a0][a]) * (y[p][a] - y[a0][a]);
    if (d2 > best) { best = d2; a1 = p; }
  }
  const double len01 = math::sqrt(math::max(best, 0.0));
  if (!(len01 > flat)) {
    for (int k = 0; k < n; ++k) on_hull[order[k]] = true;
    out.surface = out.degenerate = true;
    return out;
  }
  double e1[3];
  for (int a = 0; a < 3; ++a) e1[a] = (y[a1][a] - y[a0][a]) / len01;
  int a2 = a0;
  double dline = -1.0;
  for (int k = 1; k < n; ++k) {
    const double d = line_distance(y[a0], e1, y[order[k]]);
    if (d > dline) { dline = d; a2 = order[k]; }
  }
  const double origin[3] = {0.0, 0.0, 0.0};
  if (!(dline > flat)) {
    out.surface = out.degenerate = true;
    if (line_distance(y[a0], e1, origin) <= flat) {  // a line through i: its 1-D hull
      for (int k = 0; k < n; ++k) {
        const int p = order[k];
        H.t[p] = e1[0] * y[p][0] + e1[1] * y[p][1] + e1[2] * y[p][2];
      }
      select_1d(H.t, order, n, tol, on_hull);
    } else {
      for (int k = 0; k < n; ++k) on_hull[order[k]] = true;
    }
    return out;
  }
  double nrm[3];
  {
    double u[3], v[3];
    for (int a = 0; a < 3; ++a) { u[a] = y[a1][a] - y[a0][a]; v[a] = y[a2][a] - y[a0][a]; }
    nrm[0] = u[1] * v[2] - u[2] * v[1];
    nrm[1] = u[2] * v[0] - u[0] * v[2];
    nrm[2] = u[0] * v[1] - u[1] * v[0];
    const double len = math::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
    for (int a = 0; a < 3; ++a) nrm[a] /= len;
  }
  int a3 = a0;
  double dplane = -1.0;
  for (int k = 1; k < n; ++k) {
    const int p = order[k];
    const double d = math::abs(nrm[0] * (y[p][0] - y[a0][0]) + nrm[1] * (y[p][1] - y[a0][1]) + nrm[2] * (y[p][2] - y[a0][2]));
    if (d > dplane) { dplane = d; a3 = p; }
  }
  if (!(dplane > flat)) {
    const double origin_off = math::abs(nrm[0] * y[a0][0] + nrm[1] * y[a0][1] + nrm[2] * y[a0][2]);
    if (origin_off <= flat) {  // a plane through i: the 2-D hull in it
      const double e2[3] = {nrm[1] * e1[2] - nrm[2] * e1[1], nrm[2] * e1[0] - nrm[0] * e1[2],
                            nrm[0] * e1[1] - nrm[1] * e1[0]};
      return select_in_plane(y, order, n, tol, e1, e2, H, on_hull);
    }
    for (int k = 0; k < n; ++k) on_hull[order[k]] = true;
    out.surface = out.degenerate = true;
    return out;
  }

  // Tetrahedron, each face oriented away from the opposite vertex.
  H.nslots = 0;
  H.nfree = 0;
  {
    const int tv[4] = {a0, a1, a2, a3};
    const int tf[4][4] = {{0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 3, 1}, {1, 2, 3, 0}};
    int faces[4];
    for (int q = 0; q < 4; ++q) {
      int a = tv[tf[q][0]], b = tv[tf[q][1]], c = tv[tf[q][2]];
      const int opp = tv[tf[q][3]];
      double s = 0.0;
      {
        double u[3], v[3], w[3];
        for (int k = 0; k < 3; ++k) { u[k] = y[b][k] - y[a][k]; v[k] = y[c][k] - y[a][k]; w[k] = y[opp][k] - y[a][k]; }
        s = (u[1] * v[2] - u[2] * v[1]) * w[0] + (u[2] * v[0] - u[0] * v[2]) * w[1] + (u[0] * v[1] - u[1] * v[0]) * w[2];
      }
      if (s > 0.0) { const int tmp = b; b = c; c = tmp; }
      faces[q] = allocate_face(H);
      if (!set_face(H, y, faces[q], a, b, c)) {
        out.failed = true;
        return out;
      }
    }
    for (int q = 0; q < 4; ++q)
      for (int k = 0; k < 3; ++k) {
        const int f = faces[q], u = H.fv[f][k], v = H.fv[f][(k + 1) % 3];
        H.fa[f][k] = -1;
        for (int r = 0; r < 4; ++r)
          if (r != q && find_edge(H, faces[r], v, u) >= 0) H.fa[f][k] = faces[r];
        // Each face is oriented by its own triple product; on a nearly flat
        // simplex round-off can flip one, and the faces no longer close up.
        if (H.fa[f][k] < 0) {
          out.failed = true;
          return out;
        }
      }
    for (int q = 0; q < 4; ++q) H.vertex[tv[q]] = true;
  }
  double cmin = 1e300;
  for (int f = 0; f < H.nslots; ++f) cmin = math::min(cmin, H.fc[f]);

  for (int k = 1; k < n; ++k) {
    const int p = order[k];
    if (p == a1 || p == a2 || p == a3) continue;
    if (ynorm[p] < cmin - tol) break;  // this and every later point lie deep inside
    // The first face p lies beyond; a full scan (p inside) also refreshes
    // cmin. Dead faces hold m = 0, c = +huge: never visible, never the minimum.
    const int stamp = k;
    int found = -1;
    double dmax = -1e300, cfull = 1e300;
    for (int f = 0; f < H.nslots; ++f) {
      const double d = face_distance(H, f, y[p]);
      H.fd[f] = d;
      H.fdk[f] = stamp;
      if (d > eps) {
        found = f;
        break;
      }
      dmax = math::max(dmax, d);
      cfull = math::min(cfull, H.fc[f]);
    }
    if (found < 0) {
      cmin = cfull;
      if (ynorm[p] < cmin - tol) break;
      if (dmax >= -tol) H.pending[p] = true;
      continue;
    }
    // Visible region: flood fill over adjacency from that face; distances
    // of faces the scan did not reach are computed on demand.
    int nstack = 0, nvis = 0;
    H.fvis[found] = stamp;
    H.stack[nstack++] = found;
    int nh = 0;
    while (nstack > 0) {
      const int f = H.stack[--nstack];
      H.freelist[H.nfree + nvis++] = f;  // staged; committed as free below
      for (int e = 0; e < 3; ++e) {
        const int g = H.fa[f][e];
        if (H.fvis[g] == stamp) continue;
        if (H.fdk[g] != stamp) {
          H.fd[g] = face_distance(H, g, y[p]);
          H.fdk[g] = stamp;
        }
        if (H.fd[g] > eps) {
          H.fvis[g] = stamp;
          H.stack[nstack++] = g;
        }
      }
    }
    // Horizon: edges of visible faces whose neighbor is not visible; each
    // horizon vertex starts exactly one of them on a proper cycle.
    for (int q = 0; q < nvis; ++q) {
      const int f = H.freelist[H.nfree + q];
      for (int e = 0; e < 3; ++e) {
        const int g = H.fa[f][e];
        if (H.fvis[g] == stamp) continue;
        const int u = H.fv[f][e];
        if (H.hz_stamp[u] == stamp || nh >= Cap) {
          out.failed = true;
          return out;
        }
        H.hz_stamp[u] = stamp;
        H.hz_u[nh] = u;
        H.hz_v[nh] = H.fv[f][(e + 1) % 3];
        H.hz_g[nh] = g;
        ++nh;
      }
    }
    if (nh < 3) {
      out.failed = true;
      return out;
    }
    // Vertices of the visible cap that are not on the horizon leave the hull.
    for (int q = 0; q < nvis; ++q) {
      const int f = H.freelist[H.nfree + q];
      H.fm[f][0] = H.fm[f][1] = H.fm[f][2] = 0.0;
      H.fc[f] = 1e300;
      for (int e = 0; e < 3; ++e) {
        const int w = H.fv[f][e];
        if (H.hz_stamp[w] != stamp && H.vertex[w]) {
          H.vertex[w] = false;
          H.pending[w] = true;
        }
      }
    }
    H.nfree += nvis;
    for (int h = 0; h < nh; ++h) {
      const int nf = allocate_face(H);
      if (nf < 0 || !set_face(H, y, nf, H.hz_u[h], H.hz_v[h], p)) {
        out.failed = true;
        return out;
      }
      const int g = H.hz_g[h];
      H.fa[nf][0] = g;
      const int eg = find_edge(H, g, H.hz_v[h], H.hz_u[h]);
      if (eg < 0) {
        out.failed = true;
        return out;
      }
      H.fa[g][eg] = nf;
      H.hz_face[H.hz_u[h]] = nf;
    }
    for (int h = 0; h < nh; ++h) {
      const int v = H.hz_v[h];
      if (H.hz_stamp[v] != stamp) {
        out.failed = true;
        return out;
      }
      const int nf = H.hz_face[H.hz_u[h]], w = H.hz_face[v];
      H.fa[nf][1] = w;  // edge v -> p
      H.fa[w][2] = nf;  // edge p -> v of the next face
    }
    H.vertex[p] = true;
  }

  cmin = 1e300;
  for (int f = 0; f < H.nslots; ++f) cmin = math::min(cmin, H.fc[f]);
  out.surface = cmin <= tol;
  for (int k = 0; k < n; ++k) {
    const int p = order[k];
    if (H.vertex[p]) {
      on_hull[p] = true;
    } else if (H.pending[p] && ynorm[p] >= cmin - tol) {
      for (int f = 0; f < H.nslots; ++f) {
        if (face_distance(H, f, y[p]) >= -tol) {
          on_hull[p] = true;
          break;
        }
      }
    }
  }
  return out;
}

}  // namespace hullpoint::detail::hull
