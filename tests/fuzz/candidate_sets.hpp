#pragma once
// Structured candidate sets for the kernel fuzz targets: one target point
// and its candidates, drawn from a family picked by a recipe byte:
//   general      random cloud in a ball (sometimes one-sided, mildly stretched)
//   coincident   some or all candidates at the target, near it (1e-14 h), or at one other place
//   duplicates   exact copies of other candidates
//   collinear    on a line, through the target or beside it
//   coplanar     on a plane (3D), through the target or beside it; 2D: a line plus one point 1e-10 h off it
//   cospherical  on a circle/sphere about the target (the inverted set is then degenerate),
//                regular polygons and polyhedra, or a sphere through the target
//   lattice      square/hexagonal (2D), cubic/BCC/FCC (3D) with 0 or 1e-15..1e-9 jitter, optionally rotated
//   aspect       a cloud or lattice with one axis scaled by up to 1e8
//   huge, tiny   another family scaled to 1e150 / 1e-150 (or 2^+-500)
//   non_finite   NaN and +-Inf in some coordinates, sometimes the target's
// The count runs from 0 to max_count + 8, so capacity overflow is exercised.

#include "byte_reader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace hullpoint::fuzz {

enum class Family : int {
  general,
  coincident,
  duplicates,
  collinear,
  coplanar,
  cospherical,
  lattice,
  aspect,
  huge,
  tiny,
  non_finite,
  count
};

inline const char* family_name(Family f) {
  static const char* names[] = {"general", "coincident", "duplicates", "collinear",  "coplanar",  "cospherical",
                                "lattice", "aspect",     "huge",       "tiny",       "non_finite"};
  const int k = static_cast<int>(f);
  return k >= 0 && k < static_cast<int>(Family::count) ? names[k] : "?";
}

struct CandidateSet {
  int dim = 2;
  Family family = Family::general;
  std::string recipe;          // the family and its variant, for failure messages
  double target[3] = {0, 0, 0};
  std::vector<double> points;  // candidates, rows of dim
  bool pristine = false;       // an untouched general cloud: may go to the Qhull oracle

  int size() const { return static_cast<int>(points.size()) / dim; }
  const double* operator[](int k) const { return points.data() + static_cast<std::size_t>(k) * dim; }
  double* operator[](int k) { return points.data() + static_cast<std::size_t>(k) * dim; }

  std::string describe() const {
    std::ostringstream s;
    s.precision(17);
    s << recipe << ", target (";
    for (int a = 0; a < dim; ++a) s << (a ? ", " : "") << target[a];
    s << "), " << size() << " candidates:";
    for (int k = 0; k < size(); ++k) {
      s << " (";
      for (int a = 0; a < dim; ++a) s << (a ? ", " : "") << (*this)[k][a];
      s << ")";
    }
    return s.str();
  }
};

namespace detail {

// Random unit vector.
inline void unit_vector(Rng& r, int dim, double* e) {
  double n2 = 0.0;
  do {
    n2 = 0.0;
    for (int a = 0; a < dim; ++a) {
      e[a] = r.normal();
      n2 += e[a] * e[a];
    }
  } while (n2 < 1e-12);
  const double inv = 1.0 / std::sqrt(n2);
  for (int a = 0; a < dim; ++a) e[a] *= inv;
}

// A random rotation (rows of dim x dim), from Gram-Schmidt on normal vectors.
inline void random_rotation(Rng& r, int dim, double (&Q)[3][3]) {
  for (int k = 0; k < dim; ++k) {
    for (;;) {
      for (int a = 0; a < dim; ++a) Q[k][a] = r.normal();
      for (int l = 0; l < k; ++l) {
        double d = 0.0;
        for (int a = 0; a < dim; ++a) d += Q[k][a] * Q[l][a];
        for (int a = 0; a < dim; ++a) Q[k][a] -= d * Q[l][a];
      }
      double n2 = 0.0;
      for (int a = 0; a < dim; ++a) n2 += Q[k][a] * Q[k][a];
      if (n2 > 1e-6) {
        for (int a = 0; a < dim; ++a) Q[k][a] /= std::sqrt(n2);
        break;
      }
    }
  }
}

inline void rotate_rows(int dim, const double (&Q)[3][3], std::vector<double>& rows) {
  for (std::size_t k = 0; k + dim <= rows.size(); k += dim) {
    double v[3] = {0, 0, 0};
    for (int a = 0; a < dim; ++a)
      for (int b = 0; b < dim; ++b) v[a] += Q[a][b] * rows[k + b];
    for (int a = 0; a < dim; ++a) rows[k + a] = v[a];
  }
}

inline int choose_count(ByteReader& in, int dim, int max_count) {
  const int b = in.byte();
  if (b < 180) return in.integer(dim + 1, max_count);
  if (b < 220) return in.integer(0, dim + 1);
  return in.integer(std::max(0, max_count - 1), max_count + 8);
}

// Offsets of m points uniform in the ball of radius h with |x| >= 0.05 h;
// one-sided (x . e > 0.05 h) when `cone`.
inline std::vector<double> ball(Rng& r, int dim, int m, double h, bool cone) {
  std::vector<double> out;
  double e[3];
  unit_vector(r, dim, e);
  for (int k = 0; k < m; ++k) {
    double p[3], n2, along;
    do {
      n2 = 0.0;
      along = 0.0;
      for (int a = 0; a < dim; ++a) {
        p[a] = r.uniform(-1.0, 1.0);
        n2 += p[a] * p[a];
        along += p[a] * e[a];
      }
    } while (n2 > 1.0 || n2 < 0.0025 || (cone && along < 0.05));
    for (int a = 0; a < dim; ++a) out.push_back(h * p[a]);
  }
  return out;
}

// Lattice offsets about the target within `reach` lattice spacings h.
inline std::vector<double> lattice(Rng& r, int dim, double h, int max_points, std::string& recipe) {
  static const double hex[2][2] = {{1.0, 0.0}, {0.5, 0.86602540378443864676}};
  const int kind = r.below(dim == 2 ? 2 : 3);
  const int where = r.below(3);  // 0: at a node, 1: at a cell centre, 2: anywhere
  const double reach = std::vector<double>{1.01, 1.5, 2.01, 2.5, 3.01}[static_cast<std::size_t>(r.below(5))];
  const double jitter = std::vector<double>{0.0, 0.0, 1e-15, 1e-12, 1e-12, 1e-9}[static_cast<std::size_t>(r.below(6))];
  static const char* kinds2[] = {"square", "hexagonal"};
  static const char* kinds3[] = {"cubic", "bcc", "fcc"};
  static const char* wheres[] = {"node", "centre", "random"};
  recipe += std::string(" ") + (dim == 2 ? kinds2[kind] : kinds3[kind]) + " at " + wheres[where] +
            " reach " + std::to_string(reach) + " jitter " + std::to_string(jitter);
  double shift[3] = {0, 0, 0};
  for (int a = 0; a < dim; ++a) shift[a] = where == 1 ? 0.5 : where == 2 ? r.uniform(-0.5, 0.5) : 0.0;
  if (where == 1 && dim == 2 && kind == 1) {  // hexagonal: a triangle centre
    shift[0] = 0.5;
    shift[1] = 0.28867513459481288225;
  }
  // Basis offsets of the (non-primitive) cubic cells.
  std::vector<std::vector<double>> basis = {{0, 0, 0}};
  if (dim == 3 && kind == 1) basis.push_back({0.5, 0.5, 0.5});
  if (dim == 3 && kind == 2) {
    basis.push_back({0.5, 0.5, 0});
    basis.push_back({0.5, 0, 0.5});
    basis.push_back({0, 0.5, 0.5});
  }
  struct P {
    double d2;
    double x[3];
  };
  std::vector<P> pts;
  const int n = static_cast<int>(std::ceil(reach)) + 1;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = (dim == 3 ? -n : 0); k <= (dim == 3 ? n : 0); ++k)
        for (const auto& b : basis) {
          double x[3] = {0, 0, 0};
          if (dim == 2 && kind == 1) {
            x[0] = i * hex[0][0] + j * hex[1][0];
            x[1] = i * hex[0][1] + j * hex[1][1];
          } else {
            x[0] = i + b[0];
            x[1] = j + b[1];
            x[2] = k + b[2];
          }
          double d2 = 0.0;
          for (int a = 0; a < dim; ++a) {
            x[a] -= shift[a];
            d2 += x[a] * x[a];
          }
          if (d2 > reach * reach || d2 == 0.0) continue;
          P p{d2, {0, 0, 0}};
          for (int a = 0; a < dim; ++a) p.x[a] = h * x[a] + (jitter > 0.0 ? jitter * h * r.uniform(-1.0, 1.0) : 0.0);
          pts.push_back(p);
        }
  std::stable_sort(pts.begin(), pts.end(), [](const P& a, const P& b) { return a.d2 < b.d2; });
  if (static_cast<int>(pts.size()) > max_points) pts.resize(static_cast<std::size_t>(max_points));
  for (std::size_t k = pts.size(); k > 1; --k) std::swap(pts[k - 1], pts[static_cast<std::size_t>(r.below(static_cast<int>(k)))]);
  std::vector<double> out;
  for (const auto& p : pts)
    for (int a = 0; a < dim; ++a) out.push_back(p.x[a]);
  if (r.chance(0.25)) {
    double Q[3][3];
    random_rotation(r, dim, Q);
    rotate_rows(dim, Q, out);
    recipe += " rotated";
  }
  return out;
}

inline std::vector<double> cospherical(Rng& r, int dim, int m, double h, std::string& recipe) {
  std::vector<double> out;
  const int variant = r.below(4);
  if (variant == 0) {  // random directions, radius h about the target
    recipe += " sphere about target";
    for (int k = 0; k < m; ++k) {
      double e[3];
      unit_vector(r, dim, e);
      for (int a = 0; a < dim; ++a) out.push_back(h * e[a]);
    }
  } else if (variant == 1) {  // regular polygon / polyhedron
    if (dim == 2) {
      const int n = std::max(3, std::min(m, 24));
      const double phase = r.chance(0.5) ? 0.0 : r.uniform(0.0, 6.283185307179586);
      recipe += " regular " + std::to_string(n) + "-gon";
      for (int k = 0; k < n; ++k) {
        const double t = phase + 6.283185307179586 * k / n;
        out.push_back(h * std::cos(t));
        out.push_back(h * std::sin(t));
      }
    } else {
      const int shape = r.below(3);
      const double g = 1.6180339887498948482;
      std::vector<std::vector<double>> v;
      if (shape == 0) v = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
      if (shape == 1)
        for (int s = 0; s < 8; ++s) v.push_back({s & 1 ? 1.0 : -1.0, s & 2 ? 1.0 : -1.0, s & 4 ? 1.0 : -1.0});
      if (shape == 2)
        for (int s = 0; s < 4; ++s) {
          const double a = s & 1 ? 1.0 : -1.0, b = s & 2 ? g : -g;
          v.push_back({0, a, b});
          v.push_back({a, b, 0});
          v.push_back({b, 0, a});
        }
      static const char* shapes[] = {"octahedron", "cube", "icosahedron"};
      recipe += std::string(" ") + shapes[shape];
      for (const auto& p : v) {
        const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        for (int a = 0; a < 3; ++a) out.push_back(h * p[a] / n);
      }
    }
  } else if (variant == 2) {  // a sphere through the target: its image is a line / plane
    recipe += " sphere through target";
    double c[3];
    unit_vector(r, dim, c);
    for (int k = 0; k < m; ++k) {
      double e[3];
      unit_vector(r, dim, e);
      for (int a = 0; a < dim; ++a) out.push_back(h * (c[a] + e[a]));
    }
  } else {  // two concentric shells
    recipe += " two shells";
    for (int k = 0; k < m; ++k) {
      double e[3];
      unit_vector(r, dim, e);
      const double rad = k % 2 ? h : 2.0 * h;
      for (int a = 0; a < dim; ++a) out.push_back(rad * e[a]);
    }
  }
  return out;
}

inline std::vector<double> on_line(Rng& r, int dim, int m, double h, bool through, std::string& recipe) {
  double e[3], off[3] = {0, 0, 0};
  if (r.chance(0.4)) {
    for (int a = 0; a < dim; ++a) e[a] = 0.0;
    e[r.below(dim)] = 1.0;
  } else {
    unit_vector(r, dim, e);
  }
  if (!through) {  // offset perpendicular to e
    double n[3];
    unit_vector(r, dim, n);
    double d = 0.0;
    for (int a = 0; a < dim; ++a) d += n[a] * e[a];
    for (int a = 0; a < dim; ++a) off[a] = h * r.uniform(0.01, 1.0) * (n[a] - d * e[a]);
  }
  const bool one_sided = r.chance(0.3), integer = r.chance(0.3);
  recipe += std::string(through ? " through target" : " beside target") + (one_sided ? " one-sided" : "") +
            (integer ? " evenly spaced" : "");
  std::vector<double> out;
  for (int k = 0; k < m; ++k) {
    double t = integer ? (k / 2 + 1) * (k % 2 ? -1.0 : 1.0) / (m / 2 + 1) : r.uniform(-1.0, 1.0);
    if (one_sided) t = std::abs(t) + 1e-3;
    for (int a = 0; a < dim; ++a) out.push_back(h * t * e[a] + off[a]);
  }
  return out;
}

inline std::vector<double> on_plane(Rng& r, int m, double h, bool through, std::string& recipe) {
  double Q[3][3];
  random_rotation(r, 3, Q);
  if (r.chance(0.4)) {  // axis-aligned
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) Q[a][b] = a == b ? 1.0 : 0.0;
  }
  const double off = through ? 0.0 : h * r.uniform(0.01, 1.0);
  recipe += through ? " through target" : " beside target";
  std::vector<double> out;
  for (int k = 0; k < m; ++k) {
    const double u = h * r.uniform(-1.0, 1.0), v = h * r.uniform(-1.0, 1.0);
    for (int a = 0; a < 3; ++a) out.push_back(u * Q[0][a] + v * Q[1][a] + off * Q[2][a]);
  }
  return out;
}

}  // namespace detail

// One candidate set with at most max_count + 8 candidates.
inline CandidateSet make_candidate_set(int dim, ByteReader& in, int max_count) {
  CandidateSet s;
  s.dim = dim;
  // `general` has two slots: more sets in general position reach the Qhull oracle.
  s.family = static_cast<Family>(in.pick(static_cast<int>(Family::count) + 1) % static_cast<int>(Family::count));
  int m = detail::choose_count(in, dim, max_count);
  Rng& r = in.rng();
  const double h = r.log_uniform(-2.0, 2.0);  // candidate spacing scale
  s.recipe = family_name(s.family);
  // Target position: near the origin, or translated by up to 1e3 (relative round-off of the offsets).
  const double shift = in.chance(96) ? 0.0 : r.log_uniform(-1.0, 3.0);
  for (int a = 0; a < dim; ++a) s.target[a] = shift * r.uniform(-1.0, 1.0);

  Family base = s.family;
  if (base == Family::huge || base == Family::tiny || base == Family::aspect || base == Family::non_finite) {
    static const Family bases[] = {Family::general, Family::lattice, Family::cospherical, Family::collinear,
                                   Family::duplicates};
    base = bases[r.below(base == Family::aspect ? 2 : 5)];
    s.recipe += std::string(" of ") + family_name(base);
  }
  std::vector<double> x;
  switch (base) {
    case Family::general:
    case Family::coincident:
    case Family::duplicates: {
      const bool cone = r.chance(0.25);
      x = detail::ball(r, dim, m, h, cone);
      if (cone) s.recipe += " one-sided";
      if (base == Family::general && r.chance(0.3)) {  // mild stretch, condition <= 10
        double Q[3][3];
        detail::random_rotation(r, dim, Q);
        double f[3];
        for (int a = 0; a < dim; ++a) f[a] = r.log_uniform(-0.5, 0.5);
        detail::rotate_rows(dim, Q, x);
        for (std::size_t k = 0; k < x.size(); k += dim)
          for (int a = 0; a < dim; ++a) x[k + a] *= f[a];
        s.recipe += " stretched";
      }
      const int mm = static_cast<int>(x.size()) / dim;
      if (base == Family::coincident && mm > 0) {
        const int variant = r.below(4);
        const int k = variant == 3 ? mm : r.between(1, mm);
        static const char* variants[] = {" at target", " near target (1e-14 h)", " at one place", " all at target"};
        s.recipe += std::string(variants[variant]) + " x" + std::to_string(k);
        double place[3];
        for (int a = 0; a < dim; ++a) place[a] = h * r.uniform(-1.0, 1.0);
        for (int q = 0; q < k; ++q) {
          const int p = r.below(mm);
          for (int a = 0; a < dim; ++a)
            x[static_cast<std::size_t>(p) * dim + a] =
                variant == 1 ? 1e-14 * h * r.uniform(-1.0, 1.0) : variant == 2 ? place[a] : 0.0;
        }
      }
      if (base == Family::duplicates && mm > 1) {
        const int k = r.between(1, mm - 1);
        s.recipe += " x" + std::to_string(k);
        for (int q = 0; q < k; ++q) {
          const int from = r.below(mm), to = r.below(mm);
          for (int a = 0; a < dim; ++a)
            x[static_cast<std::size_t>(to) * dim + a] = x[static_cast<std::size_t>(from) * dim + a];
        }
      }
      s.pristine = s.family == Family::general;
      break;
    }
    case Family::collinear: x = detail::on_line(r, dim, m, h, r.chance(0.5), s.recipe); break;
    case Family::coplanar:
      if (dim == 3) {
        x = detail::on_plane(r, m, h, r.chance(0.5), s.recipe);
      } else {  // a line through the target and one point just off it
        x = detail::on_line(r, dim, std::max(m - 1, 0), h, true, s.recipe);
        s.recipe += " plus one 1e-10 h off";
        double px = x.empty() ? h : x[0], py = x.empty() ? 0.0 : x[1];
        double len = std::hypot(px, py);
        if (!(len > 0.0)) {
          px = len = h;
          py = 0.0;
        }
        x.push_back(px - 1e-10 * h * py / len);
        x.push_back(py + 1e-10 * h * px / len);
      }
      break;
    case Family::cospherical: x = detail::cospherical(r, dim, m, h, s.recipe); break;
    case Family::lattice: x = detail::lattice(r, dim, h, max_count + 8, s.recipe); break;
    default: break;
  }

  const int mm = static_cast<int>(x.size()) / dim;
  if (s.family == Family::aspect) {
    const int axis = r.below(dim);
    const double ratio = r.chance(0.25) ? 1e8 : r.log_uniform(0.0, 8.0);
    const bool squash = r.chance(0.5);
    s.recipe += " axis " + std::to_string(axis) + (squash ? " divided" : " multiplied") + " by " + std::to_string(ratio);
    for (int k = 0; k < mm; ++k) x[static_cast<std::size_t>(k) * dim + axis] *= squash ? 1.0 / ratio : ratio;
    if (r.chance(0.3)) {
      double Q[3][3];
      detail::random_rotation(r, dim, Q);
      detail::rotate_rows(dim, Q, x);
      s.recipe += " rotated";
    }
  }
  for (int k = 0; k < mm; ++k)
    for (int a = 0; a < dim; ++a) x[static_cast<std::size_t>(k) * dim + a] += s.target[a];
  if (s.family == Family::huge || s.family == Family::tiny) {
    const bool huge = s.family == Family::huge;
    const double scale = r.chance(0.5) ? (huge ? 1e150 : 1e-150) : (huge ? 0x1p500 : 0x1p-500);
    s.recipe += " scaled by " + std::to_string(scale);
    for (double& v : x) v *= scale;
    for (int a = 0; a < dim; ++a) s.target[a] *= scale;
  }
  if (s.family == Family::non_finite) {
    const double bad[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                          -std::numeric_limits<double>::infinity()};
    const int k = mm > 0 ? r.between(1, std::max(1, mm / 3)) : 0;
    s.recipe += " " + std::to_string(k) + " bad coordinates";
    for (int q = 0; q < k; ++q) x[static_cast<std::size_t>(r.below(mm)) * dim + r.below(dim)] = bad[r.below(3)];
    if (r.chance(0.25) || mm == 0) {
      s.target[r.below(dim)] = bad[r.below(3)];
      s.recipe += " and the target's";
    }
  }
  s.points = std::move(x);
  return s;
}

}  // namespace hullpoint::fuzz
