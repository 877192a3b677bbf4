// Tensor artificial viscosity (METHOD.md 5.2-5.8): T-V1 to T-V7 against
// exact closed forms on hand-built point sets and neighbour lists, plus the
// dissipation rate and the (V9) time step, on every backend and in every
// geometry (Planar2D, Axisymmetric2D, Cartesian3D).
//
// Tolerances: values that are a handful of rounded sums compare at a
// relative 1e-13 of the problem's scale (about 500 ulp); Galilean boosts at
// 1e-12 of max |Q| (the boost itself rounds the velocities).
#include <hullpoint/kernels/tensor_viscosity.hpp>

#include <backends.hpp>
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace hullpoint::test::viscosity {

using hullpoint::Axisymmetric2D;
using hullpoint::Cartesian3D;
using hullpoint::Planar2D;
using hullpoint::Q1Form;
using hullpoint::Q2Form;
using hullpoint::ViscosityParams;

constexpr double rel_tol = 1e-13;

// Host point sets, row-major (i * dim + a), and the stress -> velocity lists.
struct PointSet {
  int dim = 2;
  std::vector<double> sx, su, rho, c, vx, vu;
  std::vector<std::vector<int>> nbrs;
  int ns() const { return static_cast<int>(rho.size()); }
  int nv() const { return static_cast<int>(vx.size()) / dim; }
};

// Adds one stress point at xs with the given velocity neighbours (positions
// and velocities), and velocity u_s.
inline void add_point(PointSet& ps, const std::vector<double>& xs, const std::vector<double>& us, double rho,
                      double c, const std::vector<std::vector<double>>& xv, const std::vector<std::vector<double>>& uv) {
  ps.sx.insert(ps.sx.end(), xs.begin(), xs.end());
  ps.su.insert(ps.su.end(), us.begin(), us.end());
  ps.rho.push_back(rho);
  ps.c.push_back(c);
  std::vector<int> n;
  for (std::size_t k = 0; k < xv.size(); ++k) {
    n.push_back(ps.nv());
    ps.vx.insert(ps.vx.end(), xv[k].begin(), xv[k].end());
    ps.vu.insert(ps.vu.end(), uv[k].begin(), uv[k].end());
  }
  ps.nbrs.push_back(n);
}

// Staggered lattice: m^dim cells of side delta from origin; velocity points
// at the corners, stress points at the centres, each with its 2^dim corners
// as neighbours (the diagonal neighbours of METHOD 5.3: g = sqrt(2) delta in
// 2-D, (4/sqrt(3)) delta in 3-D). jitter moves every point by up to
// jitter * delta per coordinate.
inline PointSet staggered_lattice(int dim, int m, double delta, const std::array<double, 3>& origin,
                                  double jitter = 0.0, unsigned seed = 1, double rho = 2.5, double c = 0.3) {
  PointSet ps;
  ps.dim = dim;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const int mv = m + 1, mz = dim == 3 ? m : 1, mvz = dim == 3 ? mv : 1;
  for (int k = 0; k < mvz; ++k)
    for (int j = 0; j < mv; ++j)
      for (int i = 0; i < mv; ++i) {
        const int idx[3] = {i, j, k};
        for (int a = 0; a < dim; ++a) ps.vx.push_back(origin[a] + delta * (idx[a] + jitter * uni(rng)));
      }
  auto vid = [&](int i, int j, int k) { return i + mv * (j + mv * k); };
  for (int k = 0; k < mz; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        const int idx[3] = {i, j, k};
        for (int a = 0; a < dim; ++a) ps.sx.push_back(origin[a] + delta * (idx[a] + 0.5 + jitter * uni(rng)));
        std::vector<int> n;
        for (int dk = 0; dk < (dim == 3 ? 2 : 1); ++dk)
          for (int dj = 0; dj < 2; ++dj)
            for (int di = 0; di < 2; ++di) n.push_back(vid(i + di, j + dj, k + dk));
        ps.nbrs.push_back(n);
        ps.rho.push_back(rho);
        ps.c.push_back(c);
      }
  ps.vu.assign(ps.vx.size(), 0.0);
  ps.su.assign(ps.sx.size(), 0.0);
  return ps;
}

// u = L x + u0 at every point (L row-major dim x dim): u_s exact.
inline void affine_velocity(PointSet& ps, const std::vector<double>& L, const std::vector<double>& u0) {
  const int d = ps.dim;
  auto apply = [&](const std::vector<double>& x, std::vector<double>& u) {
    for (std::size_t p = 0; p < x.size() / d; ++p)
      for (int a = 0; a < d; ++a) {
        double s = u0[a];
        for (int b = 0; b < d; ++b) s += L[a * d + b] * x[p * d + b];
        u[p * d + a] = s;
      }
  };
  apply(ps.vx, ps.vu);
  apply(ps.sx, ps.su);
}

inline std::vector<double> scaled_identity(int d, double s) {
  std::vector<double> L(d * d, 0.0);
  for (int a = 0; a < d; ++a) L[a * d + a] = s;
  return L;
}

template <class Space>
hullpoint::NeighborList<typename Space::memory_space> device_list(const std::vector<std::vector<int>>& nbrs) {
  std::vector<int> counts, starts, flat;
  for (const auto& n : nbrs) {
    counts.push_back(static_cast<int>(n.size()));
    starts.push_back(static_cast<int>(flat.size()));
    flat.insert(flat.end(), n.begin(), n.end());
  }
  flat.push_back(-1);  // keeps the View non-empty
  auto d_counts = to_device<Space>(counts, "hullpoint::test::counts");
  auto d_starts = to_device<Space>(starts, "hullpoint::test::starts");
  auto d_flat = to_device<Space>(flat, "hullpoint::test::flat");
  return hullpoint::build_neighbor_list(
      Space(), static_cast<int>(nbrs.size()), KOKKOS_LAMBDA(int i) { return d_counts(i); },
      KOKKOS_LAMBDA(int i, hullpoint::NeighborSlot s) {
        for (int k = 0; k < s.count; ++k) s[k] = d_flat(d_starts(i) + k);
      });
}

template <class Space>
struct DeviceSet {
  using Mem = typename Space::memory_space;
  Kokkos::View<double**, Kokkos::LayoutLeft, Mem> sx, su, vx, vu;
  Kokkos::View<double*, Mem> rho, c;
  hullpoint::NeighborList<Mem> list;

  explicit DeviceSet(const PointSet& ps)
      : sx(to_device_2d<Space>(ps.sx, ps.ns(), ps.dim, "hullpoint::test::sx")),
        su(to_device_2d<Space>(ps.su, ps.ns(), ps.dim, "hullpoint::test::su")),
        vx(to_device_2d<Space>(ps.vx, ps.nv(), ps.dim, "hullpoint::test::vx")),
        vu(to_device_2d<Space>(ps.vu, ps.nv(), ps.dim, "hullpoint::test::vu")),
        rho(to_device<Space>(ps.rho, "hullpoint::test::rho")),
        c(to_device<Space>(ps.c, "hullpoint::test::c")),
        list(device_list<Space>(ps.nbrs)) {}
};

// A rank-2 View's rows, row-major on the host.
template <class View>
std::vector<double> host_rows(const View& v) {
  auto h = to_host(v);
  std::vector<double> out(h.extent(0) * h.extent(1));
  for (std::size_t i = 0; i < h.extent(0); ++i)
    for (std::size_t k = 0; k < h.extent(1); ++k) out[i * h.extent(1) + k] = h(i, k);
  return out;
}

// Q as host rows: packed (stress_components) or full (gradient_components).
template <class Geometry, class Space>
std::vector<double> compute_q(const PointSet& ps, const ViscosityParams& p, bool full) {
  DeviceSet<Space> d(ps);
  const int nc = full ? Geometry::gradient_components : Geometry::stress_components;
  Kokkos::View<double**, Kokkos::LayoutLeft, typename Space::memory_space> q("hullpoint::test::Q", ps.ns(), nc);
  if (full)
    hullpoint::tensor_viscosity_full<Geometry>(Space(), d.sx, d.su, d.rho, d.c, d.vx, d.vu, d.list, p, q);
  else
    hullpoint::tensor_viscosity<Geometry>(Space(), d.sx, d.su, d.rho, d.c, d.vx, d.vu, d.list, p, q);
  return host_rows(q);
}

template <class Geometry, class Space>
double compute_dt(const PointSet& ps, const ViscosityParams& p, double cfl) {
  DeviceSet<Space> d(ps);
  return hullpoint::viscous_time_step<Geometry>(Space(), d.sx, d.su, d.c, d.vx, d.vu, d.list, p, cfl);
}

template <class Geometry, class Space>
std::vector<double> compute_dissipation(const std::vector<double>& q, int qcols, const std::vector<double>& L, int ns) {
  auto dq = to_device_2d<Space>(q, ns, qcols, "hullpoint::test::Q");
  auto dl = to_device_2d<Space>(L, ns, Geometry::gradient_components, "hullpoint::test::L");
  Kokkos::View<double*, typename Space::memory_space> out("hullpoint::test::dissipation", ns);
  hullpoint::viscous_dissipation<Geometry>(Space(), dq, dl, out);
  auto h = to_host(out);
  return std::vector<double>(h.data(), h.data() + ns);
}

// Component (a, b) of row i, in-plane/3-D part; b < 0 asks for Q_tt (rz).
template <class Geometry>
double component(const std::vector<double>& q, bool full, int i, int a, int b) {
  constexpr int d = Geometry::dim;
  const int nc = full ? Geometry::gradient_components : Geometry::stress_components;
  int k;
  if (b < 0)
    k = full ? d * d : 3;
  else
    k = full ? a * d + b : hullpoint::sym_index<d>(a, b);
  return q[static_cast<std::size_t>(i) * nc + k];
}

// Every row's in-plane/3-D tensor equals expected (row-major dim x dim)
// within tol, and Q_tt equals expected_tt (rz).
template <class Geometry>
void check_all(const std::vector<double>& q, bool full, int ns, const std::vector<double>& expected, double tol,
               double expected_tt = 0.0) {
  constexpr int d = Geometry::dim;
  for (int i = 0; i < ns; ++i) {
    INFO("stress point " << i);
    for (int a = 0; a < d; ++a)
      for (int b = 0; b < d; ++b) {
        if (!full && b < a) continue;
        INFO("component " << a << b);
        CHECK(std::abs(component<Geometry>(q, full, i, a, b) - expected[a * d + b]) <= tol);
      }
    if (Geometry::axisymmetric) CHECK(std::abs(component<Geometry>(q, full, i, 0, -1) - expected_tt) <= tol);
  }
}

inline ViscosityParams params(Q2Form q2, Q1Form q1, double a1 = 0.75, double a2 = 4.0) {
  ViscosityParams p;
  p.q2 = q2;
  p.q1 = q1;
  p.a1 = a1;
  p.a2 = a2;
  return p;
}

constexpr Q2Form all_q2[] = {Q2Form::normalized, Q2Form::continuous, Q2Form::plain_sum};

// --- T-V1: 1-D compression, two neighbours at -dx/2 and +dx/2 along x ------

template <class Geometry, class Space>
void one_dimensional_pair() {
  constexpr int d = Geometry::dim;
  const double dx = 0.5, uj = 0.75, uj1 = -0.5, rho = 2.5, c = 0.3;  // du = u_{j+1} - u_j = -1.25
  const double r0 = 1.0;  // off the axis in rz
  PointSet ps;
  ps.dim = d;
  std::vector<double> xs(d, 0.0), us(d, 0.0), xl(d, 0.0), xr(d, 0.0), ul(d, 0.0), ur(d, 0.0);
  xs[0] = r0;
  xl[0] = r0 - dx / 2;
  xr[0] = r0 + dx / 2;
  ul[0] = uj;
  ur[0] = uj1;
  us[0] = 0.5 * (uj + uj1);  // interpolated
  add_point(ps, xs, us, rho, c, {xl, xr}, {ul, ur});
  const double du = uj1 - uj;
  for (Q2Form f : all_q2) {
    INFO("Q2 form " << static_cast<int>(f));
    const double q2 = (f == Q2Form::plain_sum ? 4.0 / 2 : 4.0 / 4) * rho * du * du;  // a2 = 4
    std::vector<double> e(d * d, 0.0);
    e[0] = q2;
    check_all<Geometry>(compute_q<Geometry, Space>(ps, params(f, Q1Form::symmetrized, 0.0), false), false, 1, e,
                        rel_tol * q2);
    check_all<Geometry>(compute_q<Geometry, Space>(ps, params(f, Q1Form::literal, 0.0), true), true, 1, e,
                        rel_tol * q2);
    const double q1 = 0.75 * rho * c * (uj - uj1);
    e[0] = q1 + q2;
    check_all<Geometry>(compute_q<Geometry, Space>(ps, params(f, Q1Form::symmetrized), false), false, 1, e,
                        rel_tol * (q1 + q2));
    check_all<Geometry>(compute_q<Geometry, Space>(ps, params(f, Q1Form::literal), true), true, 1, e,
                        rel_tol * (q1 + q2));
  }
  // Q1 alone, both forms.
  const double q1 = 0.75 * rho * c * (uj - uj1);
  std::vector<double> e(d * d, 0.0);
  e[0] = q1;
  check_all<Geometry>(compute_q<Geometry, Space>(ps, params(Q2Form::normalized, Q1Form::symmetrized, 0.75, 0.0), false),
                      false, 1, e, rel_tol * q1);
  check_all<Geometry>(compute_q<Geometry, Space>(ps, params(Q2Form::normalized, Q1Form::literal, 0.75, 0.0), true),
                      true, 1, e, rel_tol * q1);
}

// --- T-V2: rigid rotation ---------------------------------------------------

// Spin tensor of rate omega: 2-D [[0, -w], [w, 0]]; 3-D about a unit axis.
inline std::vector<double> spin(int d, double omega) {
  if (d == 2) return {0.0, -omega, omega, 0.0};
  const double n[3] = {0.3 / std::sqrt(0.98), -0.5 / std::sqrt(0.98), 0.8 / std::sqrt(0.98)};
  return {0.0, -omega * n[2], omega * n[1], omega * n[2], 0.0, -omega * n[0], -omega * n[1], omega * n[0], 0.0};
}

inline double lattice_g(int d, double delta) { return d == 2 ? std::sqrt(2.0) * delta : 4.0 / std::sqrt(3.0) * delta; }

template <class Geometry, class Space>
void rigid_rotation() {
  constexpr int d = Geometry::dim;
  const double delta = 0.1, omega = 1.7, rho = 2.5, c = 0.3, a1 = 0.75;
  const std::array<double, 3> origin = {Geometry::axisymmetric ? 0.4 : -0.3, 0.2, -0.1};
  const std::vector<double> W = spin(d, omega), u0 = {0.3, -0.2, 0.7};
  // Q2 = 0 exactly: the switch rejects every pair (x.u is round-off), also
  // on a jittered lattice, whatever the form.
  for (double jitter : {0.0, 0.2}) {
    PointSet ps = staggered_lattice(d, d == 2 ? 6 : 4, delta, origin, jitter, 3);
    affine_velocity(ps, W, u0);
    for (Q2Form f : all_q2) {
      INFO("jitter " << jitter << " Q2 form " << static_cast<int>(f));
      check_all<Geometry>(compute_q<Geometry, Space>(ps, params(f, Q1Form::symmetrized, 0.0), false), false, ps.ns(),
                          std::vector<double>(d * d, 0.0), 0.0);
    }
  }
  PointSet ps = staggered_lattice(d, d == 2 ? 6 : 4, delta, origin);
  affine_velocity(ps, W, u0);
  const double g = lattice_g(d, delta), scale = a1 * rho * c * g * omega;
  // (V5): 0 on the isotropic lattice, with Q2 on as well.
  check_all<Geometry>(compute_q<Geometry, Space>(ps, params(Q2Form::normalized, Q1Form::symmetrized), false), false,
                      ps.ns(), std::vector<double>(d * d, 0.0), rel_tol * scale);
  // (V4): -a1 rho c g W^T, not symmetric.
  std::vector<double> e(d * d);
  for (int a = 0; a < d; ++a)
    for (int b = 0; b < d; ++b) e[a * d + b] = -a1 * rho * c * g * W[b * d + a];
  check_all<Geometry>(compute_q<Geometry, Space>(ps, params(Q2Form::normalized, Q1Form::literal), true), true, ps.ns(),
                      e, rel_tol * scale);
}

// --- T-V3 / T-V4: uniform compression and expansion u = -+eps x -------------

template <class Geometry, class Space>
void uniform_strain(double sign) {
  constexpr int d = Geometry::dim;
  const double delta = 0.1, eps = 0.9 * sign, rho = 2.5, c = 0.3, a1 = 0.75, a2 = 4.0;
  // rz: boost along z only, so that u_r / r = -eps everywhere.
  const std::array<double, 3> origin = {Geometry::axisymmetric ? 0.5 : -0.3, 0.2, -0.1};
  const std::vector<double> u0 = {Geometry::axisymmetric ? 0.0 : 0.3, -0.2, 0.7};
  PointSet ps = staggered_lattice(d, d == 2 ? 5 : 3, delta, origin, 0.0, 1, rho, c);
  affine_velocity(ps, scaled_identity(d, -eps), u0);
  const double g = lattice_g(d, delta), nn = d == 2 ? 4.0 : 8.0;
  const double q1 = a1 * rho * c * g * eps;  // Q1 = a1 rho c g eps I
  for (Q2Form f : all_q2) {
    INFO("Q2 form " << static_cast<int>(f) << " eps " << eps);
    // Compression: (V2), B: a2 rho eps^2 (delta^2 / 4) I; C: N times that.
    // Expansion: no pair approaches, Q2 = 0.
    const double q2 = eps > 0 ? a2 * rho * eps * eps * delta * delta / 4 * (f == Q2Form::plain_sum ? nn : 1.0) : 0.0;
    const double tol = rel_tol * (std::abs(q1) + q2);
    check_all<Geometry>(compute_q<Geometry, Space>(ps, params(f, Q1Form::symmetrized, 0.0), false), false, ps.ns(),
                        scaled_identity(d, q2), eps > 0 ? tol : 0.0);
    check_all<Geometry>(compute_q<Geometry, Space>(ps, params(f, Q1Form::symmetrized), false), false, ps.ns(),
                        scaled_identity(d, q1 + q2), tol);
    check_all<Geometry>(compute_q<Geometry, Space>(ps, params(f, Q1Form::literal), true), true, ps.ns(),
                        scaled_identity(d, q1 + q2), tol);
    CHECK(std::abs(q1) > 1e6 * tol);  // T-V4: Q1 has no switch, so Q = q1 I is far from 0
  }
  if (Geometry::axisymmetric) {
    // Optional hoop term: Q1_tt = -a1 rho c g D_tt = a1 rho c g eps.
    ViscosityParams p = params(Q2Form::normalized, Q1Form::symmetrized);
    p.hoop_q1 = true;
    const double q2 = eps > 0 ? a2 * rho * eps * eps * delta * delta / 4 : 0.0;
    check_all<Geometry>(compute_q<Geometry, Space>(ps, p, false), false, ps.ns(), scaled_identity(d, q1 + q2),
                        rel_tol * (std::abs(q1) + q2), q1);
    // Both hoop terms: uniform compression is isotropic, Q = (q1 + q2) I
    // including Q_tt (h^2 = Delta^2 / 4 on the staggered square).
    p.hoop_q2 = true;
    check_all<Geometry>(compute_q<Geometry, Space>(ps, p, false), false, ps.ns(), scaled_identity(d, q1 + q2),
                        rel_tol * (std::abs(q1) + q2), q1 + q2);
  }
}

// Dissipation -Q:D for uniform compression: eps tr Q > 0, packed and full.
template <class Geometry, class Space>
void dissipation_compression() {
  constexpr int d = Geometry::dim;
  const double delta = 0.1, eps = 0.9, rho = 2.5, c = 0.3, a1 = 0.75, a2 = 4.0;
  const std::array<double, 3> origin = {Geometry::axisymmetric ? 0.5 : -0.3, 0.2, -0.1};
  PointSet ps = staggered_lattice(d, d == 2 ? 5 : 3, delta, origin, 0.0, 1, rho, c);
  affine_velocity(ps, scaled_identity(d, -eps), {0.0, 0.25, -0.5});
  std::vector<double> L(static_cast<std::size_t>(ps.ns()) * Geometry::gradient_components, 0.0);
  for (int i = 0; i < ps.ns(); ++i) {
    for (int a = 0; a < d; ++a) L[i * Geometry::gradient_components + a * d + a] = -eps;
    if (Geometry::axisymmetric) L[i * Geometry::gradient_components + 4] = -eps;  // u_r / r
  }
  const double qdiag = a2 * rho * eps * eps * delta * delta / 4 + a1 * rho * c * lattice_g(d, delta) * eps;
  for (bool hoop : {false, true}) {
    if (hoop && !Geometry::axisymmetric) continue;
    ViscosityParams p;
    p.hoop_q1 = hoop;
    const double hoop_part = hoop ? eps * a1 * rho * c * lattice_g(d, delta) * eps : 0.0;
    const double expected = eps * d * qdiag + hoop_part;
    for (bool full : {false, true}) {
      INFO("full " << full << " hoop " << hoop);
      const auto q = compute_q<Geometry, Space>(ps, p, full);
      const auto diss = compute_dissipation<Geometry, Space>(
          q, full ? Geometry::gradient_components : Geometry::stress_components, L, ps.ns());
      for (int i = 0; i < ps.ns(); ++i) {
        CHECK(diss[i] > 0.0);
        CHECK(std::abs(diss[i] - expected) <= rel_tol * expected);
      }
    }
  }
}

// The rz hoop lengths on a cell thin in r (2 hr by 2 hz, hr < hz), under
// radial compression u = (-eps r, w) (D_rr = D_tt = -eps, D_zz = 0): the
// stress point at r_s has its 4 corners at (r_s +- hr, z +- hz). In-plane,
// Q1_rr = a1 rho c eps G_rr with G = sum |x| n n^T = (4 / l) diag(hr^2, hz^2),
// l = |(hr, hz)|, and Q2_rr = a2 rho eps^2 hr^2. The hoop lengths are the
// mean principal values, g = 2 l and h^2 = (hr^2 + hz^2) / 2, capped at r_s
// and r_s^2, floored at G_rr and hr^2: so beside the axis (r_s < hr) Q_tt
// equals Q_rr, as on the axis, and far out the mean holds.
template <class Space>
void hoop_length_on_thin_cells(double r_s, double expected_g, double expected_h2) {
  using Geometry = Axisymmetric2D;
  const double hr = 0.04, hz = 0.1, eps = 0.9, w = -0.3, rho = 2.5, c = 0.3, a1 = 0.75, a2 = 4.0, z = 0.7;
  PointSet ps;
  std::vector<std::vector<double>> xv, uv;
  for (double dr : {-hr, hr})
    for (double dz : {-hz, hz}) {
      xv.push_back({r_s + dr, z + dz});
      uv.push_back({-eps * (r_s + dr), w});
    }
  add_point(ps, {r_s, z}, {-eps * r_s, w}, rho, c, xv, uv);
  const double l = std::hypot(hr, hz), g_rr = 4.0 * hr * hr / l;
  const double q1_rr = a1 * rho * c * eps * g_rr, q2_rr = a2 * rho * eps * eps * hr * hr;
  ViscosityParams p = params(Q2Form::normalized, Q1Form::symmetrized);
  p.hoop_q1 = p.hoop_q2 = true;
  const auto q = compute_q<Geometry, Space>(ps, p, false);
  const double tt = a1 * rho * c * eps * expected_g + a2 * rho * eps * eps * expected_h2;
  const double tol = rel_tol * (q1_rr + q2_rr + tt);
  CHECK(std::abs(component<Geometry>(q, false, 0, 0, 0) - (q1_rr + q2_rr)) <= tol);
  CHECK(std::abs(component<Geometry>(q, false, 0, 0, -1) - tt) <= tol);
  if (r_s < hr) CHECK(std::abs(component<Geometry>(q, false, 0, 0, -1) - (q1_rr + q2_rr)) <= tol);
}

// --- T-V5: Galilean boost ---------------------------------------------------

template <class Geometry, class Space>
void galilean_boost() {
  constexpr int d = Geometry::dim;
  const std::array<double, 3> origin = {Geometry::axisymmetric ? 0.5 : -0.3, 0.2, -0.1};
  PointSet ps = staggered_lattice(d, d == 2 ? 8 : 4, 0.1, origin, 0.2, 11);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (auto& u : ps.vu) u = uni(rng);
  for (int i = 0; i < ps.ns(); ++i)  // u_s: mean of the neighbours (any value would do)
    for (int a = 0; a < d; ++a) {
      double s = 0.0;
      for (int j : ps.nbrs[i]) s += ps.vu[j * d + a];
      ps.su[i * d + a] = s / ps.nbrs[i].size();
    }
  PointSet boosted = ps;
  const double boost[3] = {3.0, -2.0, 1.5};
  for (std::size_t k = 0; k < ps.vu.size(); ++k) boosted.vu[k] += boost[k % d];
  for (std::size_t k = 0; k < ps.su.size(); ++k) boosted.su[k] += boost[k % d];
  for (Q2Form f : all_q2)
    for (Q1Form g : {Q1Form::symmetrized, Q1Form::literal}) {
      INFO("Q2 form " << static_cast<int>(f) << " Q1 form " << static_cast<int>(g));
      const bool full = g == Q1Form::literal;
      const auto q = compute_q<Geometry, Space>(ps, params(f, g), full);
      const auto qb = compute_q<Geometry, Space>(boosted, params(f, g), full);
      double qmax = 0.0;
      for (double v : q) qmax = std::max(qmax, std::abs(v));
      REQUIRE(qmax > 0.1);
      for (std::size_t k = 0; k < q.size(); ++k) CHECK(std::abs(qb[k] - q[k]) <= 1e-12 * qmax);
    }
}

// --- T-V6: sawtooth, explicit update ----------------------------------------

// A 1-D chain along x (embedded in 2-D): velocity points j = 0..n at j dx,
// stress point i between j = i and i + 1 with u_i interpolated.
inline PointSet chain(const std::vector<double>& u, double dx, double rho, double c) {
  PointSet ps;
  ps.dim = 2;
  for (std::size_t j = 0; j < u.size(); ++j) {
    ps.vx.insert(ps.vx.end(), {j * dx, 0.0});
    ps.vu.insert(ps.vu.end(), {u[j], 0.0});
  }
  for (std::size_t i = 0; i + 1 < u.size(); ++i) {
    ps.sx.insert(ps.sx.end(), {(i + 0.5) * dx, 0.0});
    ps.su.insert(ps.su.end(), {0.5 * (u[i] + u[i + 1]), 0.0});
    ps.rho.push_back(rho);
    ps.c.push_back(c);
    ps.nbrs.push_back({static_cast<int>(i), static_cast<int>(i + 1)});
  }
  return ps;
}

template <class Space>
void sawtooth_update() {
  const double dx = 0.25, rho = 2.5, c = 0.3, a1 = 0.75, cfl = 0.8;
  const double dt = cfl * dx / c;  // the paper's (V8): kappa = a1 CFL = 0.6
  const double kappa = a1 * c * dt / dx;
  const ViscosityParams q1_only = params(Q2Form::normalized, Q1Form::symmetrized, a1, 0.0);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  std::vector<double> u(41), saw(41);
  for (std::size_t j = 0; j < u.size(); ++j) {
    u[j] = uni(rng);
    saw[j] = (j % 2 ? -0.5 : 0.5);
  }
  for (const auto* field : {&u, &saw}) {
    const auto& v = *field;
    const PointSet ps = chain(v, dx, rho, c);
    const auto q = compute_q<Planar2D, Space>(ps, q1_only, false);
    for (int i = 0; i + 1 < ps.ns(); ++i) {
      // Per-step change of u_{j+1} (j = i) from the divergence of Q1 (V7).
      const double change = -dt / (rho * dx) * (q[(i + 1) * 3] - q[i * 3]);
      const double expected = kappa * (v[i] - 2 * v[i + 1] + v[i + 2]);
      CHECK(std::abs(change - expected) <= rel_tol * (std::abs(v[i]) + 2 * std::abs(v[i + 1]) + std::abs(v[i + 2])));
      if (field == &saw) CHECK(std::abs((v[i + 1] + change) - (1 - 4 * kappa) * v[i + 1]) <= rel_tol);
    }
  }
  // With the (V9) step the sawtooth is damped: |1 - 4 kappa| < 1.
  const double dt9 = compute_dt<Planar2D, Space>(chain(saw, dx, rho, c), ViscosityParams(), cfl);
  const double expected_dt9 = std::min(cfl * dx / (c * (1 + 2 * a1) + 4.0 * 0.5), 0.5 * dx / 0.5);
  CHECK(std::abs(dt9 - expected_dt9) <= rel_tol * expected_dt9);
  CHECK(std::abs(1 - 4 * a1 * c * dt9 / dx) < 1.0);
}

// --- T-V7: continuity sweep -------------------------------------------------

// One stress point at 0 with the 4 diagonal neighbours of the staggered
// square, u_s = 0: three recede (u = alpha x), and the fourth, at
// x0 = (d/2, d/2), moves with speed U at angle theta to x0. One stress point
// per theta, theta sweeping 0..180 degrees through 90.
template <class Space>
void continuity_sweep() {
  const double delta = 0.2, U = 0.8, alpha = 0.5, rho = 2.5, a2 = 4.0;
  const double pi = std::acos(-1.0);
  const int n = 1801;  // 0.1 degree steps
  std::vector<double> theta(n);
  PointSet ps;
  ps.dim = 2;
  const double h = delta / 2, s2 = 1 / std::sqrt(2.0);
  for (int k = 0; k < n; ++k) {
    theta[k] = pi * k / (n - 1);
    const double t = theta[k];
    const std::vector<double> u0 = {U * (std::cos(t) * s2 - std::sin(t) * s2), U * (std::cos(t) * s2 + std::sin(t) * s2)};
    add_point(ps, {0.0, 0.0}, {0.0, 0.0}, rho, 0.0, {{h, h}, {-h, h}, {-h, -h}, {h, -h}},
              {u0, {-alpha * h, alpha * h}, {-alpha * h, -alpha * h}, {alpha * h, -alpha * h}});
  }
  const double r = std::sqrt(2.0) * h, others4 = 3 * std::pow(alpha * r, 4);
  auto closed_form = [&](Q2Form f, int k, int a, int b) {
    const double t = theta[k], cs = std::cos(t);
    if (!(cs < -1e-8)) return 0.0;  // the switch
    const double u[2] = {U * (cs * s2 - std::sin(t) * s2), U * (cs * s2 + std::sin(t) * s2)};
    const double c4 = std::pow(cs, 4), uu = u[a] * u[b];
    if (f == Q2Form::normalized) return a2 * rho * uu;
    if (f == Q2Form::continuous) return a2 * rho * std::pow(U, 4) * c4 * uu / (std::pow(U, 4) + others4);
    return a2 * rho * c4 * uu;
  };
  const double scale = a2 * rho * U * U;
  for (Q2Form f : all_q2) {
    INFO("Q2 form " << static_cast<int>(f));
    const auto q = compute_q<Planar2D, Space>(ps, params(f, Q1Form::symmetrized, 0.0, a2), false);
    double max_step = 0.0;  // largest change of Q2 between neighbouring angles
    for (int k = 0; k < n; ++k)
      for (int a = 0; a < 2; ++a)
        for (int b = a; b < 2; ++b) {
          const double v = component<Planar2D>(q, false, k, a, b);
          CHECK(std::abs(v - closed_form(f, k, a, b)) <= rel_tol * scale);
          if (k > 0) max_step = std::max(max_step, std::abs(v - component<Planar2D>(q, false, k - 1, a, b)));
        }
    // At 90.1 degrees the neighbour barely approaches: (V2) already gives
    // it the full weight, a2 rho u (x) u (a jump of a2 rho U^2 / 2 in each
    // component magnitude here); B and C give O(cos^4) = O(1e-11).
    const int just_past = (n - 1) / 2 + 1;
    const double qxx = component<Planar2D>(q, false, just_past, 0, 0);
    if (f == Q2Form::normalized) {
      CHECK(qxx >= 0.49 * scale);
      CHECK(max_step >= 0.49 * scale);
    } else {
      CHECK(std::abs(qxx) <= 1e-10 * scale);
      // Lipschitz in theta: |dQ/dtheta| <= 6 a2 rho U^2, step 0.1 degrees.
      CHECK(max_step <= 6 * scale * pi / (n - 1));
    }
  }
}

// --- Dissipation can be negative (METHOD 5.4): reported, not clipped ---------

template <class Space>
void negative_dissipation() {
  // u = D x with principal rates (-0.5, 1); the pair x = (1, 0.7) approaches
  // (x.Dx = -0.01) and -Q2:D = -a2 rho x.D^3 x = -a2 rho 0.365.
  const double rho = 2.5, a2 = 4.0;
  PointSet ps;
  ps.dim = 2;
  add_point(ps, {0.0, 0.0}, {0.0, 0.0}, rho, 0.0, {{1.0, 0.7}}, {{-0.5, 0.7}});
  const auto q = compute_q<Planar2D, Space>(ps, params(Q2Form::normalized, Q1Form::symmetrized, 0.0, a2), false);
  const auto diss = compute_dissipation<Planar2D, Space>(q, 3, {-0.5, 0.0, 0.0, 1.0}, 1);
  CHECK(std::abs(diss[0] - (-a2 * rho * 0.365)) <= rel_tol * a2 * rho);
}

// --- Time step (V9) on lattices ----------------------------------------------

// (V9)'s length in the signal term: ell, and in rz ell shortened for the
// hoop rate, ell / sqrt(1 + ell^2 / (4 r^2 + ell^2 / 3)) (ell / 2 on the axis).
double signal_length(bool rz, double ell, double r) {
  return rz ? ell / std::sqrt(1.0 + ell * ell / (4.0 * r * r + ell * ell / 3.0)) : ell;
}

template <class Geometry, class Space>
void time_step_lattice() {
  constexpr int d = Geometry::dim;
  const double delta = 0.1, eps = 0.9, c0 = 0.3, a1 = 0.75, a2 = 4.0, cfl = 0.8;
  const std::array<double, 3> origin = {Geometry::axisymmetric ? 0.5 : -0.3, 0.2, -0.1};
  const double ell = delta;                                         // min distance between two corners
  const double umax = eps * delta * (d == 2 ? std::sqrt(0.5) : std::sqrt(0.75));  // |u_ij| to every corner
  const std::vector<double> u0 = {0.3, -0.2, 0.7};
  // Compression, sound speed varying by point: the fastest point limits
  // (in rz, the fastest for its radius).
  PointSet ps = staggered_lattice(d, d == 2 ? 5 : 3, delta, origin);
  affine_velocity(ps, scaled_identity(d, -eps), u0);
  for (int i = 0; i < ps.ns(); ++i) ps.c[i] = c0 * (1 + 0.1 * (i % 7));
  // The signal term's limit, the smallest over the stress points.
  const auto signal_limit = [&](double a2_now, double mu) {
    double dt = hullpoint::unlimited_time_step;
    for (int i = 0; i < ps.ns(); ++i)
      dt = std::min(dt, cfl * signal_length(Geometry::axisymmetric, ell, ps.sx[static_cast<std::size_t>(i) * d]) /
                            (ps.c[i] * (1 + 2 * a1) + a2_now * mu));
    return dt;
  };
  double expected = std::min(signal_limit(a2, umax), 0.5 * ell / umax);
  ViscosityParams p;
  double dt = compute_dt<Geometry, Space>(ps, p, cfl);
  CHECK(std::abs(dt - expected) <= rel_tol * expected);
  // Cold gas (c = 0) in compression: the a2 term limits (CFL / a2 < 0.5);
  // with a2 = 0 the kinematic limit does.
  for (auto& ci : ps.c) ci = 0.0;
  expected = signal_limit(a2, umax);
  dt = compute_dt<Geometry, Space>(ps, p, cfl);
  CHECK(std::abs(dt - expected) <= rel_tol * expected);
  p.a2 = 0.0;
  expected = 0.5 * ell / umax;
  dt = compute_dt<Geometry, Space>(ps, p, cfl);
  CHECK(std::abs(dt - expected) <= rel_tol * expected);
  // Cold expansion: nothing approaches, only the kinematic limit.
  affine_velocity(ps, scaled_identity(d, eps), u0);
  p = ViscosityParams();
  dt = compute_dt<Geometry, Space>(ps, p, cfl);
  CHECK(std::abs(dt - expected) <= rel_tol * expected);
  // Cold and at rest: no limit, and no NaN.
  affine_velocity(ps, scaled_identity(d, 0.0), u0);
  CHECK(compute_dt<Geometry, Space>(ps, p, cfl) == hullpoint::unlimited_time_step);
  // Warm and at rest: (V8) scaled by 1 + 2 a1.
  for (auto& ci : ps.c) ci = c0;
  expected = signal_limit(a2, 0.0);
  dt = compute_dt<Geometry, Space>(ps, p, cfl);
  CHECK(std::abs(dt - expected) <= rel_tol * expected);
  // Stress points with fewer than two neighbours set no limit.
  for (auto& n : ps.nbrs) n.resize(1);
  CHECK(compute_dt<Geometry, Space>(ps, p, cfl) == hullpoint::unlimited_time_step);
  PointSet empty;
  empty.dim = d;
  CHECK(compute_dt<Geometry, Space>(empty, p, cfl) == hullpoint::unlimited_time_step);
}

// One stress point at radius r with its staggered-square corners: the rz
// step over the planar one of the same data is the hoop factor, 1/2 on the
// axis; the kinematic limit (cold gas, a2 = 0) does not change.
template <class Space>
void time_step_hoop(double r) {
  const double delta = 0.1, c = 0.3, cfl = 0.8;
  PointSet ps;
  ps.dim = 2;
  std::vector<std::vector<double>> corners, rest(4, {0.0, 0.0}), squeeze;
  for (double sr : {-0.5, 0.5})
    for (double sz : {-0.5, 0.5}) {
      corners.push_back({r + sr * delta, 1.0 + sz * delta});
      squeeze.push_back({-0.1 * sr, -0.1 * sz});
    }
  add_point(ps, {r, 1.0}, {0.0, 0.0}, 2.5, c, corners, rest);
  ViscosityParams p;
  const double ratio = compute_dt<Axisymmetric2D, Space>(ps, p, cfl) / compute_dt<Planar2D, Space>(ps, p, cfl);
  const double expected = signal_length(true, delta, r) / delta;
  CHECK(std::abs(ratio - expected) <= 1e-14);
  ps.c[0] = 0.0;
  p.a2 = 0.0;
  ps.vu.clear();
  for (const auto& u : squeeze) ps.vu.insert(ps.vu.end(), u.begin(), u.end());
  CHECK(compute_dt<Axisymmetric2D, Space>(ps, p, cfl) == compute_dt<Planar2D, Space>(ps, p, cfl));
}

// --- The Q2 limiter (ViscosityParams::q2_limiter) ----------------------------

// Gradient rows (n, gradient_components) holding the in-plane/3-D L
// (row-major dim x dim) on every row, the rz hoop entry 0.
template <class Geometry, class Space>
TensorView<typename Space::memory_space> gradient_rows(const std::vector<double>& L, int n) {
  constexpr int d = Geometry::dim, ng = Geometry::gradient_components;
  std::vector<double> h(static_cast<std::size_t>(n) * ng, 0.0);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < d * d; ++k) h[static_cast<std::size_t>(i) * ng + k] = L[k];
  return to_device_2d<Space>(h, n, ng, "hullpoint::test::L");
}

// Packed Q with L_s at every stress and L_v at every velocity point for the
// limiters that p turns on.
template <class Geometry, class Space>
std::vector<double> compute_gradient_limited_q(const PointSet& ps, const ViscosityParams& p,
                                               const std::vector<double>& L_s, const std::vector<double>& L_v) {
  DeviceSet<Space> d(ps);
  const int nc = Geometry::stress_components;
  Kokkos::View<double**, Kokkos::LayoutLeft, typename Space::memory_space> q("hullpoint::test::Q", ps.ns(), nc);
  const hullpoint::Q2LimiterGradients<typename Space::memory_space> g{gradient_rows<Geometry, Space>(L_s, ps.ns()),
                                                                     gradient_rows<Geometry, Space>(L_v, ps.nv())};
  hullpoint::tensor_viscosity<Geometry>(Space(), d.sx, d.su, d.rho, d.c, d.vx, d.vu, d.list, p, g, q);
  return host_rows(q);
}

// The same with the Q2 limiter on.
template <class Geometry, class Space>
std::vector<double> compute_limited_q(const PointSet& ps, ViscosityParams p, const std::vector<double>& L_s,
                                      const std::vector<double>& L_v) {
  p.q2_limiter = true;
  return compute_gradient_limited_q<Geometry, Space>(ps, p, L_s, L_v);
}

// A limiter's three cases, against the unlimited Q and the part that the
// limiter leaves alone (kept): phi = 1 leaves kept, phi = 0 the unlimited Q,
// phi = 1/4 kept + 9/16 of the limited part.
inline void check_limited(const std::vector<double>& unlimited, const std::vector<double>& kept,
                          const std::vector<double>& smooth, const std::vector<double>& unsmooth,
                          const std::vector<double>& steeper) {
  double scale = 0.0, limited_size = 0.0;
  for (std::size_t k = 0; k < unlimited.size(); ++k) {
    scale = std::max(scale, std::abs(unlimited[k]));
    limited_size = std::max(limited_size, std::abs(unlimited[k] - kept[k]));
  }
  const double tol = rel_tol * scale;
  REQUIRE(limited_size > 1e6 * tol);  // the limited part is there to remove
  for (std::size_t k = 0; k < unlimited.size(); ++k) {
    INFO("entry " << k);
    CHECK(std::abs(smooth[k] - kept[k]) <= tol);
    CHECK(std::abs(unsmooth[k] - unlimited[k]) <= tol);
    CHECK(std::abs(steeper[k] - (kept[k] + 9.0 / 16.0 * (unlimited[k] - kept[k]))) <= tol);
  }
}

// Uniform compression u = -eps x on a jittered lattice, hoop terms on in rz:
// with the exact gradient at both ends (phi = 1) Q is Q1 alone; with none at
// the velocity points (phi = 0) Q is the unlimited Q; with twice the
// gradient there (r = 1/2, phi = 1/4 on every pair) Q2 and the hoop Q2 are
// (1 - 1/4)^2 = 9/16 of the unlimited ones.
template <class Geometry, class Space>
void limiter_uniform_compression() {
  constexpr int d = Geometry::dim;
  const double eps = 0.9;
  const std::array<double, 3> origin = {Geometry::axisymmetric ? 0.5 : -0.3, 0.2, -0.1};
  PointSet ps = staggered_lattice(d, d == 2 ? 5 : 3, 0.1, origin, 0.2, 7);
  affine_velocity(ps, scaled_identity(d, -eps), {0.0, 0.0, 0.0});
  ViscosityParams p = params(Q2Form::normalized, Q1Form::symmetrized);
  p.hoop_q1 = p.hoop_q2 = Geometry::axisymmetric;
  ViscosityParams first_order_only = p;
  first_order_only.a2 = 0.0;
  const auto L = scaled_identity(d, -eps);
  const auto unlimited = compute_q<Geometry, Space>(ps, p, false);
  const auto q1 = compute_q<Geometry, Space>(ps, first_order_only, false);
  const auto smooth = compute_limited_q<Geometry, Space>(ps, p, L, L);
  const auto edge = compute_limited_q<Geometry, Space>(ps, p, L, scaled_identity(d, 0.0));
  const auto steeper = compute_limited_q<Geometry, Space>(ps, p, L, scaled_identity(d, -2.0 * eps));
  check_limited(unlimited, q1, smooth, edge, steeper);
}

// A linear flow u = L x with compression, shear and rotation on a jittered
// lattice, hoop terms on in rz, Q1 limiter on: with the exact gradient at
// both ends (phi = 1) Q is Q2 alone; with none at the velocity points
// (phi = 0) the unlimited Q; with twice the gradient there (r = 1/2,
// phi = 1/4 on every pair) Q1 and the hoop Q1 are 9/16 of the unlimited ones.
template <class Geometry, class Space>
void q1_limiter_linear_flow() {
  constexpr int d = Geometry::dim;
  const std::array<double, 3> origin = {Geometry::axisymmetric ? 0.5 : -0.3, 0.2, -0.1};
  PointSet ps = staggered_lattice(d, d == 2 ? 5 : 3, 0.1, origin, 0.2, 11);
  const std::vector<double> L = d == 2 ? std::vector<double>{-0.9, 0.4, -0.1, 0.3}
                                       : std::vector<double>{-0.9, 0.4, 0.2, -0.1, 0.3, -0.5, 0.6, 0.1, -0.4};
  std::vector<double> L2(L), zero(L.size(), 0.0);
  for (double& v : L2) v *= 2.0;
  affine_velocity(ps, L, {0.1, -0.2, 0.3});
  ViscosityParams p = params(Q2Form::normalized, Q1Form::symmetrized);
  p.hoop_q1 = p.hoop_q2 = Geometry::axisymmetric;
  ViscosityParams second_order_only = p;
  second_order_only.a1 = 0.0;
  const auto unlimited = compute_q<Geometry, Space>(ps, p, false);
  const auto q2 = compute_q<Geometry, Space>(ps, second_order_only, false);
  p.q1_limiter = true;
  const auto smooth = compute_gradient_limited_q<Geometry, Space>(ps, p, L, L);
  const auto noisy = compute_gradient_limited_q<Geometry, Space>(ps, p, L, zero);
  const auto steeper = compute_gradient_limited_q<Geometry, Space>(ps, p, L, L2);
  check_limited(unlimited, q2, smooth, noisy, steeper);
}

// mean_stress_gradient: row j is the mean of the rows of j's stress neighbours.
template <class Space>
void mean_of_stress_gradients() {
  using Geometry = Axisymmetric2D;
  constexpr int ng = Geometry::gradient_components;
  const int ns = 4;
  std::vector<double> rows(ns * ng);
  for (int i = 0; i < ns; ++i)
    for (int k = 0; k < ng; ++k) rows[i * ng + k] = (i + 1) * (k - 2.5);
  const auto L_s = to_device_2d<Space>(rows, ns, ng, "hullpoint::test::L_s");
  const std::vector<std::vector<int>> vel_to_stress = {{0, 1}, {3}, {}, {0, 1, 2, 3}};
  Kokkos::View<double**, Kokkos::LayoutLeft, typename Space::memory_space> L_v("hullpoint::test::L_v", 4, ng);
  hullpoint::mean_stress_gradient<Geometry>(Space(), device_list<Space>(vel_to_stress), L_s, L_v);
  const auto h = to_host(L_v);
  const double factor[4] = {1.5, 4.0, 0.0, 2.5};  // mean of (i + 1) over the neighbours
  for (int j = 0; j < 4; ++j)
    for (int k = 0; k < ng; ++k) CHECK(h(j, k) == factor[j] * (k - 2.5));
}

}  // namespace hullpoint::test::viscosity

using namespace hullpoint::test::viscosity;

TEMPLATE_LIST_TEST_CASE("T-V1 two-neighbour 1-D compression gives the closed-form Q1 and Q2", "[kernels][viscosity]",
                        Backends) {
  SECTION("planar") { one_dimensional_pair<Planar2D, TestType>(); }
  SECTION("rz") { one_dimensional_pair<Axisymmetric2D, TestType>(); }
  SECTION("3d") { one_dimensional_pair<Cartesian3D, TestType>(); }
}

TEMPLATE_LIST_TEST_CASE("T-V2 rigid rotation gives Q2 = 0 and symmetric Q1 = 0 and literal Q1 = -a1 rho c g W^T",
                        "[kernels][viscosity]", Backends) {
  SECTION("planar") { rigid_rotation<Planar2D, TestType>(); }
  SECTION("rz") { rigid_rotation<Axisymmetric2D, TestType>(); }
  SECTION("3d") { rigid_rotation<Cartesian3D, TestType>(); }
}

TEMPLATE_LIST_TEST_CASE("T-V3 uniform compression on staggered lattices gives the closed-form Q",
                        "[kernels][viscosity]", Backends) {
  SECTION("planar") { uniform_strain<Planar2D, TestType>(+1.0); }
  SECTION("rz") { uniform_strain<Axisymmetric2D, TestType>(+1.0); }
  SECTION("3d") { uniform_strain<Cartesian3D, TestType>(+1.0); }
}

TEMPLATE_LIST_TEST_CASE("T-V4 expansion gives Q2 = 0 and Q1 nonzero", "[kernels][viscosity]", Backends) {
  SECTION("planar") { uniform_strain<Planar2D, TestType>(-1.0); }
  SECTION("rz") { uniform_strain<Axisymmetric2D, TestType>(-1.0); }
  SECTION("3d") { uniform_strain<Cartesian3D, TestType>(-1.0); }
}

TEMPLATE_LIST_TEST_CASE("T-V5 a Galilean boost leaves Q unchanged", "[kernels][viscosity]", Backends) {
  SECTION("planar") { galilean_boost<Planar2D, TestType>(); }
  SECTION("rz") { galilean_boost<Axisymmetric2D, TestType>(); }
  SECTION("3d") { galilean_boost<Cartesian3D, TestType>(); }
}

TEMPLATE_LIST_TEST_CASE("T-V6 the divergence of Q1 is conservative smoothing with kappa = a1 c dt / dx",
                        "[kernels][viscosity]", Backends) {
  sawtooth_update<TestType>();
}

TEMPLATE_LIST_TEST_CASE("T-V7 angle sweep through 90 degrees: V2 jumps and Variants B and C are continuous",
                        "[kernels][viscosity]", Backends) {
  continuity_sweep<TestType>();
}

TEMPLATE_LIST_TEST_CASE("viscous dissipation is eps tr Q in uniform compression and is not clipped",
                        "[kernels][viscosity]", Backends) {
  SECTION("planar") { dissipation_compression<Planar2D, TestType>(); }
  SECTION("rz") { dissipation_compression<Axisymmetric2D, TestType>(); }
  SECTION("3d") { dissipation_compression<Cartesian3D, TestType>(); }
  SECTION("negative") { negative_dissipation<TestType>(); }
}

TEMPLATE_LIST_TEST_CASE("the rz hoop lengths are the mean in-plane ones, capped by r beside the axis and floored "
                        "at the smallest, so Q_tt = Q_rr there on cells thin in r",
                        "[kernels][viscosity]", Backends) {
  const double hr = 0.04, hz = 0.1, l = std::hypot(hr, hz);
  const double g_rr = 4.0 * hr * hr / l, g_mean = 2.0 * l, h2_rr = hr * hr, h2_mean = 0.5 * (hr * hr + hz * hz);
  SECTION("beside the axis: the radial lengths") { hoop_length_on_thin_cells<TestType>(0.03, g_rr, h2_rr); }
  SECTION("one cell out: g capped at r") { hoop_length_on_thin_cells<TestType>(0.1, 0.1, h2_mean); }
  SECTION("far out: the means") { hoop_length_on_thin_cells<TestType>(5.0, g_mean, h2_mean); }
}

TEMPLATE_LIST_TEST_CASE("viscous time step matches V9 and the kinematic limit on lattices", "[kernels][viscosity]",
                        Backends) {
  SECTION("planar") { time_step_lattice<Planar2D, TestType>(); }
  SECTION("rz") { time_step_lattice<Axisymmetric2D, TestType>(); }
  SECTION("3d") { time_step_lattice<Cartesian3D, TestType>(); }
}

TEMPLATE_LIST_TEST_CASE("the rz time step shortens ell for the hoop rate, to ell / 2 on the axis",
                        "[kernels][viscosity]", Backends) {
  SECTION("on the axis") { time_step_hoop<TestType>(0.0); }
  SECTION("one spacing out") { time_step_hoop<TestType>(0.1); }
  SECTION("far out") { time_step_hoop<TestType>(5.0); }
}

TEMPLATE_LIST_TEST_CASE("tensor viscosity rejects bad arguments with a message naming them", "[kernels][viscosity]",
                        Backends) {
  using Space = TestType;
  PointSet ps = staggered_lattice(2, 2, 0.1, {0.0, 0.0, 0.0});
  DeviceSet<Space> d(ps);
  using View2 = Kokkos::View<double**, Kokkos::LayoutLeft, typename Space::memory_space>;
  View2 q("hullpoint::test::Q", ps.ns(), 3), q_wrong("hullpoint::test::Q", ps.ns(), 4);
  ViscosityParams p;
  p.q1 = Q1Form::literal;
  REQUIRE_THROWS_WITH(hullpoint::tensor_viscosity<Planar2D>(Space(), d.sx, d.su, d.rho, d.c, d.vx, d.vu, d.list, p, q),
                      Catch::Contains("tensor_viscosity_full"));
  p = ViscosityParams();
  REQUIRE_THROWS_WITH(
      hullpoint::tensor_viscosity<Planar2D>(Space(), d.sx, d.su, d.rho, d.c, d.vx, d.vu, d.list, p, q_wrong),
      Catch::Contains("Q is"));
  auto short_rho = Kokkos::subview(d.rho, std::make_pair(0, 2));
  REQUIRE_THROWS_WITH(
      hullpoint::tensor_viscosity<Planar2D>(Space(), d.sx, d.su, short_rho, d.c, d.vx, d.vu, d.list, p, q),
      Catch::Contains("rho is (2)"));
  p.a2 = -1.0;
  REQUIRE_THROWS_WITH(hullpoint::tensor_viscosity<Planar2D>(Space(), d.sx, d.su, d.rho, d.c, d.vx, d.vu, d.list, p, q),
                      Catch::Contains("a2"));
  p = ViscosityParams();
  REQUIRE_THROWS_WITH(hullpoint::viscous_time_step<Planar2D>(Space(), d.sx, d.su, d.c, d.vx, d.vu, d.list, p, 0.0),
                      Catch::Contains("cfl"));
  REQUIRE_THROWS_WITH(
      hullpoint::viscous_time_step<Cartesian3D>(Space(), d.sx, d.su, d.c, d.vx, d.vu, d.list, p, 0.8),
      Catch::Contains("stress_x is (4, 2), expected (4, 3)"));
  View2 l("hullpoint::test::L", ps.ns(), 4);
  Kokkos::View<double*, typename Space::memory_space> out("hullpoint::test::out", ps.ns());
  REQUIRE_THROWS_WITH(hullpoint::viscous_dissipation<Planar2D>(Space(), l, q, out), Catch::Contains("L is (4, 3)"));
  View2 q5("hullpoint::test::Q", ps.ns(), 5);
  REQUIRE_THROWS_WITH(hullpoint::viscous_dissipation<Planar2D>(Space(), q5, l, out), Catch::Contains("5 columns"));
}

TEMPLATE_LIST_TEST_CASE("the Q2 limiter removes Q2 in smooth compression and keeps it at a gradient's edge",
                        "[kernels][viscosity]", Backends) {
  SECTION("planar") { limiter_uniform_compression<Planar2D, TestType>(); }
  SECTION("rz") { limiter_uniform_compression<Axisymmetric2D, TestType>(); }
  SECTION("3d") { limiter_uniform_compression<Cartesian3D, TestType>(); }
  SECTION("velocity-point gradients") { mean_of_stress_gradients<TestType>(); }
}

TEMPLATE_LIST_TEST_CASE("the Q1 limiter removes Q1 from a smooth flow and keeps it where the gradients disagree",
                        "[kernels][viscosity]", Backends) {
  SECTION("planar") { q1_limiter_linear_flow<Planar2D, TestType>(); }
  SECTION("rz") { q1_limiter_linear_flow<Axisymmetric2D, TestType>(); }
  SECTION("3d") { q1_limiter_linear_flow<Cartesian3D, TestType>(); }
}

TEMPLATE_LIST_TEST_CASE("the limiters ask for their gradients and the Q2 limiter for the (V2) form by name",
                        "[kernels][viscosity]", Backends) {
  using Space = TestType;
  using Mem = typename Space::memory_space;
  PointSet ps = staggered_lattice(2, 2, 0.1, {0.0, 0.0, 0.0});
  DeviceSet<Space> d(ps);
  using View2 = Kokkos::View<double**, Kokkos::LayoutLeft, Mem>;
  View2 q("hullpoint::test::Q", ps.ns(), 3);
  ViscosityParams p;
  p.q2_limiter = true;
  REQUIRE_THROWS_WITH(hullpoint::tensor_viscosity<Planar2D>(Space(), d.sx, d.su, d.rho, d.c, d.vx, d.vu, d.list, p, q),
                      Catch::Contains("q2_limiter needs the stress- and velocity-point gradients"));
  const int ng = Planar2D::gradient_components;
  const hullpoint::Q2LimiterGradients<Mem> wrong{View2("hullpoint::test::L_s", ps.ns(), ng + 1),
                                                 View2("hullpoint::test::L_v", ps.nv(), ng)};
  REQUIRE_THROWS_WITH(
      hullpoint::tensor_viscosity<Planar2D>(Space(), d.sx, d.su, d.rho, d.c, d.vx, d.vu, d.list, p, wrong, q),
      Catch::Contains("Q2LimiterGradients::stress is"));
  const hullpoint::Q2LimiterGradients<Mem> right{View2("hullpoint::test::L_s", ps.ns(), ng),
                                                 View2("hullpoint::test::L_v", ps.nv(), ng)};
  p.q2 = Q2Form::continuous;
  REQUIRE_THROWS_WITH(
      hullpoint::tensor_viscosity<Planar2D>(Space(), d.sx, d.su, d.rho, d.c, d.vx, d.vu, d.list, p, right, q),
      Catch::Contains("q2_limiter needs Q2Form::normalized"));
  p.q2 = Q2Form::normalized;
  hullpoint::tensor_viscosity<Planar2D>(Space(), d.sx, d.su, d.rho, d.c, d.vx, d.vu, d.list, p, right, q);
  p.q2_limiter = false;  // without the limiter the gradients are not read
  hullpoint::tensor_viscosity<Planar2D>(Space(), d.sx, d.su, d.rho, d.c, d.vx, d.vu, d.list, p, wrong, q);
  p.q1_limiter = true;  // any Q2 form
  p.q2 = Q2Form::continuous;
  REQUIRE_THROWS_WITH(hullpoint::tensor_viscosity<Planar2D>(Space(), d.sx, d.su, d.rho, d.c, d.vx, d.vu, d.list, p, q),
                      Catch::Contains("q1_limiter needs the stress- and velocity-point gradients"));
  REQUIRE_THROWS_WITH(
      hullpoint::tensor_viscosity<Planar2D>(Space(), d.sx, d.su, d.rho, d.c, d.vx, d.vu, d.list, p, wrong, q),
      Catch::Contains("Q2LimiterGradients::stress is"));
  hullpoint::tensor_viscosity<Planar2D>(Space(), d.sx, d.su, d.rho, d.c, d.vx, d.vu, d.list, p, right, q);
}
