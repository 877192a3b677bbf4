#pragma once
// The body of fuzz_mls_2d and fuzz_mls_3d: the MLS fits (mls_gradient.hpp,
// mls_divergence.hpp) on Kokkos::DefaultHostExecutionSpace for one to six
// targets, each with a generated neighbour set (candidate_sets.hpp) that
// carries linear fields about the target:
//   u_j = c + G (x_j - x_t),  sigma_j = sigma0 + S (x_j - x_t).
// Calls: mls_velocity_gradient, mls_stress_point_velocity,
// mls_stress_divergence, mls_interpolate (targets as stress or velocity
// points, the sets as the other type) and mls_gradient_collocated with both
// fits on the union; Planar2D or Axisymmetric2D in 2D, Cartesian3D in 3D.
// Every call checks, per target: a status was written, with known bits only;
// every output is finite (outputs start as NaN, so an unwritten one fails);
// not_finite exactly where an input is non-finite or an index out of range
// (or the offsets are beyond 1e150, where their squares overflow), and then
// zero outputs; too_few where fewer neighbours are listed than the fit needs.
// Where the status is clean and the stencil well conditioned (2-norm
// condition of the weighted moment matrix M, computed here with Eigen, at
// most 1e5, and no neighbour nearer than 1e-3 l, l the largest neighbour
// distance) the linear field is reproduced to
//   1e-7 |G| (fits through the own value) or 1e-7 |G| (1 + |x_t| / l)
//   (centred fits, which take positions relative to a neighbour), plus
//   100 eps ||M^-1|| sum_j w_j |y_j| |f|max / l: 100 times what the field
//   values' own round-off moves the fit (noise()),
// and intercepts and interpolated values likewise. The velocity gradient
// and the divergence are also rerun with positions (and velocities) times 2^k
// where everything stays in [1e-140, 1e140]: the results must be identical.

#include "../unit/mls_test_support.hpp"
#include "byte_reader.hpp"
#include "candidate_sets.hpp"
#include "fuzz_check.hpp"
#include "fuzz_counters.hpp"
#include "fuzz_kokkos.hpp"

#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/sym_tensor.hpp>
#include <hullpoint/kernels/mls_divergence.hpp>
#include <hullpoint/kernels/mls_gradient.hpp>
#include <hullpoint/kernels/mls_weights.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace hullpoint::fuzz {

namespace mls_fuzz {

using test::mls::Lists;
using test::mls::Rows;
namespace st = neighbor_status;
using Space = Kokkos::DefaultHostExecutionSpace;
using DRows = Kokkos::View<double**, Kokkos::LayoutLeft, Space::memory_space>;
using DStatus = Kokkos::View<std::uint32_t*, Space::memory_space>;

constexpr std::uint32_t sentinel = 0xDEADBEEFu;
constexpr std::uint32_t mls_bits = st::too_few | st::degenerate | st::not_finite;
constexpr double kappa_checked = 1e5;  // exactness is checked up to this 2-norm condition
constexpr double nearest_checked = 1e-3;  // and where no neighbour is nearer than this times l
constexpr double tol = 1e-7;
constexpr double range = 1e140;  // beyond it (or below 1/range) the scaled rerun is skipped

// The targets, their neighbour sets and the fields.
struct Case {
  int dim = 2;
  std::vector<CandidateSet> sets;
  Rows tx, sx;           // targets, sources
  Lists lists;           // per target, source indices (may hold bad ones)
  Rows G, c;             // per target: G (dim x dim, row-major) and c (dim)
  Rows S, s0;            // per target: S (ncomp x dim) and sigma0 (ncomp)
  Rows tu, su, sigma;    // target velocities (c), source velocities and stresses
  int ncomp = 3;
  std::string describe(int i) const {
    std::ostringstream o;
    o << "target " << i << ": " << sets[static_cast<std::size_t>(i)].describe() << "; list:";
    for (int j : lists[static_cast<std::size_t>(i)]) o << " " << j;
    return o.str();
  }
};

inline Case make_case(int dim, int ncomp, ByteReader& in) {
  Case c;
  c.dim = dim;
  c.ncomp = ncomp;
  const int nt = 1 + in.pick(6);
  Rng& r = in.rng();
  c.tx = Rows(0, dim);
  c.sx = Rows(0, dim);
  std::vector<int> owner;
  for (int t = 0; t < nt; ++t) {
    c.sets.push_back(make_candidate_set(dim, in, 40));
    const CandidateSet& s = c.sets.back();
    c.tx.push(std::vector<double>(s.target, s.target + dim));
    std::vector<int> list;
    for (int k = 0; k < s.size(); ++k) {
      list.push_back(c.sx.n);
      c.sx.push(std::vector<double>(s[k], s[k] + dim));
      owner.push_back(t);
    }
    c.lists.push_back(list);
  }
  c.tx.k = c.sx.k = dim;
  // Fields about each target; magnitudes from 1e-3 to 1e3.
  c.G = Rows(nt, dim * dim);
  c.c = Rows(nt, dim);
  c.S = Rows(nt, ncomp * dim);
  c.s0 = Rows(nt, ncomp);
  for (int t = 0; t < nt; ++t) {
    const double g = r.log_uniform(-3.0, 3.0);
    for (auto* row : {&c.G, &c.S})
      for (int k = 0; k < row->k; ++k) (*row)(t, k) = g * r.uniform(-1.0, 1.0);
    // Intercepts of the size of the field's variation over the set.
    double h = 0.0;
    const CandidateSet& s = c.sets[static_cast<std::size_t>(t)];
    for (int k = 0; k < s.size(); ++k) {
      double d2 = 0.0;
      for (int a = 0; a < dim; ++a) d2 += (s[k][a] - s.target[a]) * (s[k][a] - s.target[a]);
      if (std::isfinite(d2)) h = std::max(h, std::sqrt(d2));
    }
    for (int k = 0; k < dim; ++k) c.c(t, k) = g * h * r.uniform(-1.0, 1.0);
    for (int k = 0; k < ncomp; ++k) c.s0(t, k) = g * h * r.uniform(-1.0, 1.0);
  }
  c.tu = Rows(nt, dim);
  for (int t = 0; t < nt; ++t)
    for (int a = 0; a < dim; ++a) c.tu(t, a) = c.c(t, a);
  c.su = Rows(c.sx.n, dim);
  c.sigma = Rows(c.sx.n, ncomp);
  for (int j = 0; j < c.sx.n; ++j) {
    const int t = owner[static_cast<std::size_t>(j)];
    for (int a = 0; a < dim; ++a) {
      double v = c.c(t, a);
      for (int b = 0; b < dim; ++b) v += c.G(t, a * dim + b) * (c.sx(j, b) - c.tx(t, b));
      c.su(j, a) = v;
    }
    for (int k = 0; k < ncomp; ++k) {
      double v = c.s0(t, k);
      for (int b = 0; b < dim; ++b) v += c.S(t, k * dim + b) * (c.sx(j, b) - c.tx(t, b));
      c.sigma(j, k) = v;
    }
  }
  // List edits: an index out of range, one listed twice, shuffled order.
  for (int t = 0; t < nt; ++t) {
    auto& l = c.lists[static_cast<std::size_t>(t)];
    if (in.chance(8)) l.push_back(in.flag() ? -1 - r.below(3) : c.sx.n + r.below(3));
    if (!l.empty() && in.chance(16)) l.push_back(l[static_cast<std::size_t>(r.below(static_cast<int>(l.size())))]);
    if (in.flag())
      for (std::size_t k = l.size(); k > 1; --k) std::swap(l[k - 1], l[static_cast<std::size_t>(r.below(static_cast<int>(k)))]);
  }
  return c;
}

inline MlsParams random_params(ByteReader& in) {
  MlsParams p;
  p.weight = static_cast<MlsWeight>(in.pick(3));
  const double supports[] = {1.5, 1.2, 0.5, 3.0};
  p.kernel_support = supports[in.pick(4)];
  const double conditions[] = {1e8, 1e8, 1e4, 1e12};
  p.max_condition = conditions[in.pick(4)];
  const double coincident[] = {1e-8, 1e-8, 0.0, 1e-4};
  p.coincident_tolerance = coincident[in.pick(4)];
  return p;
}

// Host-side facts about one target's stencil.
struct Stencil {
  bool bad = false;           // non-finite position of the target or a neighbour, or an index out of range
  bool out_of_range = false;  // finite offsets whose squares may overflow or underflow
  bool coincident = false;    // a neighbour within eps_c * l (excluded and flagged by the kernel)
  double nearest = 0.0;       // smallest neighbour distance / l
  int listed = 0;             // in-range entries other than the target itself
  double ell = 0.0;
  double kappa_through = std::numeric_limits<double>::infinity();  // B = sum w y y^T
  double kappa_centred = std::numeric_limits<double>::infinity();  // C = sum w (y - ybar)(y - ybar)^T
  // ||M^-1|| sum w |y| for M = B, C: how much a perturbation of the field
  // values (their own round-off) moves the fitted gradient, times l.
  double amp_through = std::numeric_limits<double>::infinity();
  double amp_centred = std::numeric_limits<double>::infinity();
};

// Condition number and smallest eigenvalue of a symmetric matrix.
inline std::pair<double, double> kappa_of(const Eigen::MatrixXd& M) {
  const double inf = std::numeric_limits<double>::infinity();
  if (!M.allFinite()) return {inf, 0.0};
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(M);
  const double lo = es.eigenvalues().minCoeff(), hi = es.eigenvalues().maxCoeff();
  return {lo > 0.0 ? hi / lo : inf, lo};
}

inline Stencil stencil(const Rows& tx, int i, const Rows& sx, const std::vector<int>& list, int self,
                       const MlsParams& p) {
  const int dim = tx.k;
  Stencil s;
  for (int a = 0; a < dim; ++a) s.bad = s.bad || !std::isfinite(tx(i, a));
  std::vector<double> d;
  for (int j : list) {
    if (j == self) continue;
    if (j < 0 || j >= sx.n) {
      s.bad = true;
      continue;
    }
    ++s.listed;
    double r2 = 0.0;
    for (int a = 0; a < dim; ++a) {
      const double v = sx(j, a) - tx(i, a);
      if (!std::isfinite(v)) s.bad = true;
      if (std::abs(v) > 1e150 || (v != 0.0 && std::abs(v) < 1e-150)) s.out_of_range = true;
      d.push_back(v);
      r2 += v * v;
    }
    if (!std::isfinite(r2)) s.out_of_range = true;
  }
  if (s.bad || s.out_of_range || d.empty()) return s;
  const int m = static_cast<int>(d.size()) / dim;
  double max2 = 0.0, min2 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < m; ++k) {
    double r2 = 0.0;
    for (int a = 0; a < dim; ++a) r2 += d[static_cast<std::size_t>(k * dim + a)] * d[static_cast<std::size_t>(k * dim + a)];
    max2 = std::max(max2, r2);
    min2 = std::min(min2, r2);
  }
  s.ell = std::sqrt(max2);
  s.nearest = s.ell > 0.0 ? std::sqrt(min2) / s.ell : 0.0;
  s.coincident = !(min2 > p.coincident_tolerance * p.coincident_tolerance * max2);
  if (s.coincident) return s;
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(dim, dim), C = B;
  Eigen::VectorXd ybar = Eigen::VectorXd::Zero(dim);
  double W = 0.0;
  std::vector<Eigen::VectorXd> ys;
  std::vector<double> ws;
  for (int k = 0; k < m; ++k) {
    Eigen::VectorXd y(dim);
    for (int a = 0; a < dim; ++a) y(a) = d[static_cast<std::size_t>(k * dim + a)] / s.ell;
    const double w = hullpoint::detail::mls_weight(p.weight, p.kernel_support, y.squaredNorm());
    B += w * y * y.transpose();
    ybar += w * y;
    W += w;
    ys.push_back(y);
    ws.push_back(w);
  }
  double sum_through = 0.0, sum_centred = 0.0;
  for (std::size_t k = 0; k < ys.size(); ++k) sum_through += ws[k] * ys[k].norm();
  const auto kb = kappa_of(B);
  s.kappa_through = kb.first;
  if (kb.second > 0.0) s.amp_through = sum_through / kb.second;
  if (W > 0.0) {
    ybar /= W;
    for (std::size_t k = 0; k < ys.size(); ++k) {
      C += ws[k] * (ys[k] - ybar) * (ys[k] - ybar).transpose();
      sum_centred += ws[k] * (ys[k] - ybar).norm();
    }
    const auto kc = kappa_of(C);
    s.kappa_centred = kc.first;
    if (kc.second > 0.0) s.amp_centred = sum_centred / kc.second;
  }
  return s;
}

// Rows -> View, with a given fill for outputs.
inline DRows view_of(const Rows& r) { return test::mls::upload<Space>(r); }
inline DRows output(int n, int k) {
  DRows v("hullpoint::fuzz::out", n, k);
  Kokkos::deep_copy(v, std::numeric_limits<double>::quiet_NaN());
  return v;
}
inline DStatus status_view(int n) {
  DStatus v("hullpoint::fuzz::status", n);
  Kokkos::deep_copy(v, sentinel);
  return v;
}

struct Out {
  Rows values;
  std::vector<std::uint32_t> status;
};

inline Out fetch(const DRows& v, const DStatus& s) {
  return {test::mls::download(v), test::mls::download_status(s)};
}

// The checks every call shares: status written, known bits, finite outputs,
// not_finite exactly on bad input, zero outputs then, too_few on short lists.
inline void check_common(const char* call, const Case& c, const Out& o, const std::vector<Stencil>& sts,
                         int needed, int rows_checked) {
  for (int i = 0; i < rows_checked; ++i) {
    const std::uint32_t s = o.status[static_cast<std::size_t>(i)];
    const Stencil& t = sts[static_cast<std::size_t>(i)];
    auto where = [&] {
      std::ostringstream w;
      w.precision(17);
      w << call << ", status " << (s == sentinel ? std::string("unwritten") : st::describe(s)) << ", outputs";
      for (int k = 0; k < o.values.k; ++k) w << " " << o.values(i, k);
      w << "; " << (i < static_cast<int>(c.sets.size()) ? c.describe(i) : std::string("source row"));
      return w.str();
    };
    HULLPOINT_FUZZ_CHECK(s != sentinel, "no status written; " << where());
    HULLPOINT_FUZZ_CHECK((s & ~mls_bits) == 0u, "unknown status bits; " << where());
    bool finite = true, zero = true;
    for (int k = 0; k < o.values.k; ++k) {
      finite = finite && std::isfinite(o.values(i, k));
      zero = zero && o.values(i, k) == 0.0;
    }
    HULLPOINT_FUZZ_CHECK(finite, "non-finite or unwritten output; " << where());
    if (t.bad) HULLPOINT_FUZZ_CHECK((s & st::not_finite) != 0u, "bad input not flagged not_finite; " << where());
    if (s & st::not_finite) {
      HULLPOINT_FUZZ_CHECK(t.bad || t.out_of_range, "not_finite without a bad input; " << where());
      HULLPOINT_FUZZ_CHECK(zero, "not_finite with non-zero outputs; " << where());
    } else if (t.listed < needed) {
      HULLPOINT_FUZZ_CHECK((s & st::too_few) != 0u, t.listed << " neighbours, the fit needs " << needed
                                                              << ", and too_few is not set; " << where());
    }
  }
}

inline bool exact_ok(const Stencil& t, std::uint32_t s, bool centred) {
  // A neighbour at distance d carries the field's own round-off eps |u| / (|G| d)
  // with weight 1/d^2 (W1): the nearest-distance bound keeps that below the tolerance.
  return s == 0u && !t.bad && !t.out_of_range && !t.coincident && t.ell > 0.0 && t.nearest >= nearest_checked &&
         (centred ? t.kappa_centred : t.kappa_through) <= kappa_checked;
}

inline double max_abs(const Rows& r, int i) {
  double m = 0.0;
  for (int k = 0; k < r.k; ++k) m = std::max(m, std::abs(r(i, k)));
  return m;
}

// Largest |value| of field f over a list's in-range entries.
inline double field_max(const Rows& f, const std::vector<int>& list) {
  double m = 0.0;
  for (int j : list)
    if (j >= 0 && j < f.n)
      for (int k = 0; k < f.k; ++k) m = std::max(m, std::abs(f(j, k)));
  return m;
}

// 100 times the first-order effect on a fitted gradient of the field values'
// own round-off (eps |f|max each), in field units per length: the data are
// only that exact, however well the fit reproduces them.
inline double noise(double amp, double fmax, double ell) {
  return 100.0 * std::numeric_limits<double>::epsilon() * amp * fmax / ell;
}

inline double max_abs_position(const Rows& x, int i) {
  double m = 0.0;
  for (int k = 0; k < x.k; ++k) m = std::max(m, std::abs(x(i, k)));
  return m;
}

// 2^k that keeps every coordinate and offset of the case within [1/range, range]; 0 if none.
inline double exact_scale(const Case& c, ByteReader& in) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  auto take = [&](double v) {
    v = std::abs(v);
    if (!std::isfinite(v) || v == 0.0) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  };
  for (double v : c.tx.v) take(v);
  for (double v : c.sx.v) take(v);
  for (std::size_t i = 0; i < c.lists.size(); ++i)
    for (int j : c.lists[i])
      if (j >= 0 && j < c.sx.n)
        for (int a = 0; a < c.dim; ++a) take(c.sx(j, a) - c.tx(static_cast<int>(i), a));
  for (double v : c.su.v) take(v);
  for (double v : c.tu.v) take(v);
  if (hi == 0.0 || hi > range || lo < 1.0 / range) return 0.0;
  const int k = in.flag() ? (in.flag() ? 400 : -400) : in.integer(-300, 300);
  for (int kk = k; kk != 0; kk /= 2) {
    const double s = std::ldexp(1.0, kk);
    if (hi * s <= range && lo * s >= 1.0 / range) return s;
  }
  return 0.0;
}

inline Rows scaled(Rows r, double s) {
  for (double& v : r.v) v *= s;
  return r;
}

inline void check_identical(const char* what, const Case& c, const Out& a, const Out& b, int rows) {
  for (int i = 0; i < rows; ++i) {
    bool same = a.status[static_cast<std::size_t>(i)] == b.status[static_cast<std::size_t>(i)];
    for (int k = 0; k < a.values.k; ++k) same = same && a.values(i, k) == b.values(i, k);
    if (same) continue;
    std::ostringstream w;
    w.precision(17);
    w << what << " changed the result: status " << st::describe(a.status[static_cast<std::size_t>(i)]) << " vs "
      << st::describe(b.status[static_cast<std::size_t>(i)]) << ", outputs";
    for (int k = 0; k < a.values.k; ++k) w << " " << a.values(i, k) << "/" << b.values(i, k);
    w << "; " << c.describe(i);
    HULLPOINT_FUZZ_CHECK(false, w.str());
  }
}

template <class G>
void run_case(const Case& c, const MlsParams& p, ByteReader& in) {
  constexpr int D = G::dim;
  constexpr int NC = G::stress_components;
  const int nt = c.tx.n;
  const auto list = test::mls::make_list<Space>(c.lists);
  std::vector<Stencil> sts;
  for (int i = 0; i < nt; ++i) sts.push_back(stencil(c.tx, i, c.sx, c.lists[static_cast<std::size_t>(i)], -1, p));
  std::ostringstream pd;
  pd << G::name << " weight " << static_cast<int>(p.weight) << " support " << p.kernel_support << " max_condition "
     << p.max_condition << " eps_c " << p.coincident_tolerance;
  const std::string params = pd.str();
  // Own velocities: non-finite where the target's position is.
  Rows tu = c.tu;
  for (int i = 0; i < nt; ++i)
    for (int a = 0; a < D; ++a)
      if (!std::isfinite(c.tx(i, a)))
        for (int b = 0; b < D; ++b) tu(i, b) = std::numeric_limits<double>::quiet_NaN();
  const DRows dtx = view_of(c.tx), dsx = view_of(c.sx), dtu = view_of(tu), dsu = view_of(c.su),
              dsig = view_of(c.sigma);

  // Velocity gradient through the own value (M7-M9).
  auto gradient = [&](const DRows& x, const DRows& u, const DRows& vx, const DRows& vu) {
    DRows L = output(nt, G::gradient_components);
    DStatus s = status_view(nt);
    mls_velocity_gradient<G>(Space(), x, u, vx, vu, list, p, L, s);
    return fetch(L, s);
  };
  const Out L = gradient(dtx, dtu, dsx, dsu);
  check_common(("mls_velocity_gradient, " + params).c_str(), c, L, sts, D, nt);
  for (int i = 0; i < nt; ++i) {
    const Stencil& t = sts[static_cast<std::size_t>(i)];
    if (!exact_ok(t, L.status[static_cast<std::size_t>(i)], false)) continue;
    const double umax = std::max(field_max(c.su, c.lists[static_cast<std::size_t>(i)]), max_abs(c.c, i));
    const double bound = tol * max_abs(c.G, i) + noise(t.amp_through, umax, t.ell);
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b)
        HULLPOINT_FUZZ_CHECK(std::abs(L.values(i, a * D + b) - c.G(i, a * D + b)) <= bound,
                             "gradient L(" << a << "," << b << ") = " << L.values(i, a * D + b) << ", exact "
                                           << c.G(i, a * D + b) << ", kappa " << t.kappa_through << "; " << params
                                           << "; " << c.describe(i));
    if constexpr (G::axisymmetric) {
      const double r = c.tx(i, 0);
      if (std::abs(r) > p.coincident_tolerance * t.ell)
        HULLPOINT_FUZZ_CHECK(L.values(i, 4) == c.c(i, 0) / r, "hoop rate " << L.values(i, 4) << ", expected u_r / r = "
                                                                           << c.c(i, 0) / r << "; " << c.describe(i));
    }
    count("gradient-checked");
  }

  // Stress-point velocity: the intercept of the centred fit (M10).
  {
    DRows u = output(nt, D);
    DStatus s = status_view(nt);
    mls_stress_point_velocity<G>(Space(), dtx, dsx, dsu, list, p, u, s);
    const Out o = fetch(u, s);
    check_common(("mls_stress_point_velocity, " + params).c_str(), c, o, sts, D + 1, nt);
    for (int i = 0; i < nt; ++i) {
      const Stencil& t = sts[static_cast<std::size_t>(i)];
      if (!exact_ok(t, o.status[static_cast<std::size_t>(i)], true)) continue;
      const double scale = (1.0 + max_abs_position(c.tx, i) / t.ell) * (max_abs(c.c, i) + max_abs(c.G, i) * t.ell * D);
      const double umax = field_max(c.su, c.lists[static_cast<std::size_t>(i)]);
      const double bound = tol * scale + noise(1.0 + t.amp_centred, umax, 1.0);
      for (int a = 0; a < D; ++a)
        HULLPOINT_FUZZ_CHECK(std::abs(o.values(i, a) - c.c(i, a)) <= bound,
                             "intercept u_" << a << " = " << o.values(i, a) << ", exact " << c.c(i, a) << ", kappa "
                                            << t.kappa_centred << "; " << params << "; " << c.describe(i));
      count("intercept-checked");
    }
  }

  // Divergence and interpolation: targets as velocity points, sets as stress points.
  auto divergence = [&](const DRows& x, const DRows& sxv, const DRows& sig) {
    DRows div = output(nt, D);
    DStatus s = status_view(nt);
    mls_stress_divergence<G>(Space(), x, sxv, sig, list, p, div, s);
    return fetch(div, s);
  };
  const Out dv = divergence(dtx, dsx, dsig);
  check_common(("mls_stress_divergence, " + params).c_str(), c, dv, sts, D + 1, nt);
  {
    DRows val = output(nt, NC);
    DStatus s = status_view(nt);
    mls_interpolate<G>(Space(), dtx, dsx, dsig, list, p, val, s);
    const Out o = fetch(val, s);
    check_common(("mls_interpolate, " + params).c_str(), c, o, sts, D + 1, nt);
    for (int i = 0; i < nt; ++i) {
      const Stencil& t = sts[static_cast<std::size_t>(i)];
      if (!exact_ok(t, o.status[static_cast<std::size_t>(i)], true)) continue;
      const double rel = 1.0 + max_abs_position(c.tx, i) / t.ell;
      const double smax_field = field_max(c.sigma, c.lists[static_cast<std::size_t>(i)]);
      const double scale = rel * (max_abs(c.s0, i) + max_abs(c.S, i) * t.ell * D) + noise(1.0 + t.amp_centred, smax_field, 1.0) / tol;
      for (int k = 0; k < NC; ++k)
        HULLPOINT_FUZZ_CHECK(std::abs(o.values(i, k) - c.s0(i, k)) <= tol * scale,
                             "interpolated component " << k << " = " << o.values(i, k) << ", exact " << c.s0(i, k)
                                                       << "; " << params << "; " << c.describe(i));
      // The divergence from the same fit: sum_b dS_ab/dx_b, plus the hoop terms in rz.
      if (dv.status[static_cast<std::size_t>(i)] != 0u) continue;
      const double smax = max_abs(c.S, i);
      for (int a = 0; a < D; ++a) {
        double exact = 0.0;
        for (int b = 0; b < D; ++b) exact += c.S(i, sym_index<D>(a, b) * D + b);
        double bound = tol * rel * smax * D * D + D * noise(t.amp_centred, smax_field, t.ell);
        if constexpr (G::axisymmetric) {
          const double r = c.tx(i, 0);
          if (!(std::abs(r) > 1e-3 * t.ell)) continue;  // the on-axis limit is another formula
          exact += a == 0 ? (c.s0(i, 0) - c.s0(i, 3)) / r : c.s0(i, 2) / r;
          bound += 2.0 * tol * scale / std::abs(r);
        }
        HULLPOINT_FUZZ_CHECK(std::abs(dv.values(i, a) - exact) <= bound,
                             "divergence_" << a << " = " << dv.values(i, a) << ", exact " << exact << ", kappa "
                                           << t.kappa_centred << "; " << params << "; " << c.describe(i));
      }
      count("divergence-checked");
    }
  }

  // Collocated gradient on the union: targets first, then the sources.
  {
    Rows x = c.tx, u = tu;
    for (int j = 0; j < c.sx.n; ++j) {
      x.push(std::vector<double>(c.sx.v.begin() + j * D, c.sx.v.begin() + (j + 1) * D));
      u.push(std::vector<double>(c.su.v.begin() + j * D, c.su.v.begin() + (j + 1) * D));
    }
    Lists lists(static_cast<std::size_t>(x.n));
    for (int i = 0; i < nt; ++i)
      for (int j : c.lists[static_cast<std::size_t>(i)]) lists[static_cast<std::size_t>(i)].push_back(j < 0 ? j : j + nt);
    for (int i = 0; i < nt; ++i)
      if (in.chance(64)) lists[static_cast<std::size_t>(i)].push_back(i);  // itself: skipped
    std::vector<Stencil> cs;
    for (int i = 0; i < x.n; ++i) cs.push_back(stencil(x, i, x, lists[static_cast<std::size_t>(i)], i, p));
    const auto clist = test::mls::make_list<Space>(lists);
    const DRows dx = view_of(x), du = view_of(u);
    for (MlsCollocatedFit fit : {MlsCollocatedFit::constrained, MlsCollocatedFit::centred}) {
      DRows Lc = output(x.n, G::gradient_components);
      DStatus s = status_view(x.n);
      mls_gradient_collocated<G>(Space(), dx, du, clist, p, Lc, s, fit);
      const Out o = fetch(Lc, s);
      const bool centred = fit == MlsCollocatedFit::centred;
      // Rows past the targets have no neighbours; their own velocity is finite
      // unless their position is not, which makes not_finite legitimate there too.
      std::vector<Stencil> cs2 = cs;
      for (int i = 0; i < x.n; ++i)
        for (int a = 0; a < D; ++a) cs2[static_cast<std::size_t>(i)].bad = cs2[static_cast<std::size_t>(i)].bad || !std::isfinite(u(i, a));
      check_common((std::string("mls_gradient_collocated ") + (centred ? "centred, " : "constrained, ") + params).c_str(),
                   c, o, cs2, centred ? D + 1 : D, x.n);
      for (int i = 0; i < nt; ++i) {
        const Stencil& t = cs2[static_cast<std::size_t>(i)];
        if (!exact_ok(t, o.status[static_cast<std::size_t>(i)], centred)) continue;
        const double umax = std::max(field_max(u, lists[static_cast<std::size_t>(i)]), max_abs(c.c, i));
        const double bound = tol * max_abs(c.G, i) * (centred ? 1.0 + max_abs_position(c.tx, i) / t.ell : 1.0) +
                             noise(centred ? t.amp_centred : t.amp_through, umax, t.ell);
        for (int a = 0; a < D; ++a)
          for (int b = 0; b < D; ++b)
            HULLPOINT_FUZZ_CHECK(std::abs(o.values(i, a * D + b) - c.G(i, a * D + b)) <= bound,
                                 "collocated gradient L(" << a << "," << b << ") = " << o.values(i, a * D + b)
                                                          << ", exact " << c.G(i, a * D + b) << "; " << params << "; "
                                                          << c.describe(i));
        count("collocated-checked");
      }
    }
  }

  // Scale covariance: positions and velocities times 2^k leave L unchanged,
  // positions times 2^k scale the divergence by 2^-k (exactly, in binary).
  const double s = exact_scale(c, in);
  if (s != 0.0) {
    const Out L2 = gradient(view_of(scaled(c.tx, s)), view_of(scaled(tu, s)), view_of(scaled(c.sx, s)),
                            view_of(scaled(c.su, s)));
    std::ostringstream what;
    what << "scaling positions and velocities by 2^" << std::ilogb(s) << " (" << params << ")";
    check_identical(what.str().c_str(), c, L, L2, nt);
    Out d2 = divergence(view_of(scaled(c.tx, s)), view_of(scaled(c.sx, s)), dsig);
    for (double& v : d2.values.v) v *= s;
    std::ostringstream what2;
    what2 << "scaling positions by 2^" << std::ilogb(s) << " (divergence times 2^" << std::ilogb(s) << ", " << params
          << ")";
    check_identical(what2.str().c_str(), c, dv, d2, nt);
    count("scale-checked");
  }
}

}  // namespace mls_fuzz

template <int Dim>
int fuzz_mls(const std::uint8_t* data, std::size_t size) {
  using namespace mls_fuzz;
  ensure_kokkos();
  summary_at_exit();
  note_input(Dim == 2 ? "fuzz_mls_2d" : "fuzz_mls_3d");
  ByteReader in(data, size);
  const bool axisymmetric = Dim == 2 && in.chance(64);
  const int ncomp = Dim == 3 ? Cartesian3D::stress_components
                             : axisymmetric ? Axisymmetric2D::stress_components : Planar2D::stress_components;
  const Case c = make_case(Dim, ncomp, in);
  count("sets", c.sets.size());
  const MlsParams p = random_params(in);
  if constexpr (Dim == 3) {
    run_case<Cartesian3D>(c, p, in);
  } else {
    if (axisymmetric) run_case<Axisymmetric2D>(c, p, in);
    else run_case<Planar2D>(c, p, in);
  }
  return 0;
}

}  // namespace hullpoint::fuzz
