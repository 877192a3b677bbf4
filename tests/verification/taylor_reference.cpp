// taylor_reference.cpp -- reference solution for the copper Taylor anvil test.
//
// A deliberately small, self-contained 2-D axisymmetric (r, z) staggered-grid
// Lagrangian hydrocode in the style of Wilkins' HEMP (M. L. Wilkins, "Calculation
// of elastic-plastic flow", Methods in Computational Physics 3, 1964).  It is
// used as a verification oracle: an OFHC copper rod (radius 0.38 cm, length
// 2.54 cm) hits a rigid, frictionless wall at 190 m/s.
//
// Physics: Mie-Grueneisen EOS referenced to the shock Hugoniot; hypoelastic
// deviatoric stress with the Jaumann rate; J2 plasticity by radial return with a
// Johnson-Cook flow stress; adiabatic heating by plastic work; HEMP quadratic +
// linear artificial viscosity; Flanagan-Belytschko viscous hourglass control.
//
// Discretisation: quadrilateral zones, velocities at nodes and half steps,
// everything else at zone centres and whole steps.  Forces are the volume-
// weighted one-point Galerkin ("compatible") form F_a = -V dD/du_a : sigma, so
// the work done by the corner forces is exactly the internal-energy change of
// the zones and the discrete energy balance closes up to time-centring error.
//
// Units: cm, us, g, Mbar; specific energy (cm/us)^2.  Extensive quantities are
// per radian: zone volume V = A * rbar (planar area times mean node radius).
//
// Why it is here: it shares no code with hullpoint, so its converged answer
// (README, "The Taylor anvil") tells what the material model of the Taylor
// decks gives, apart from hullpoint's particle discretisation.
//
// Build: the CMake target taylor_reference (tests/verification), or
//   g++ -O2 -std=c++17 -ffp-contract=off taylor_reference.cpp -o taylor_reference
// (the reference numbers are bitwise reproducible only without FMA contraction;
// -march=native alone lets GCC fuse multiply-adds and changes the last digits).
// Usage: taylor_reference [-f N] [-wall sym|contact] [-v cm/us] [-tend us]
//        [-kestop frac] [-cfl x] [-cq x] [-cl x] [-hg x] [-tprint us]
#include "reference_arguments.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace {

// ------------------------------------------------------------------ options
struct Options {
  int refine = 1;             // -f: zones = (5 f) x (33 f)
  bool contact_wall = false;  // -wall contact: unilateral wall (rod may lift off); sym: z = 0 is a symmetry plane
  double v0 = 0.019;          // -v: impact speed, cm/us
  double t_end = 150;         // -tend, us
  double ke_stop = 0.005;     // -kestop: stop when KE < ke_stop * KE0 (0 disables)
  double cfl = 0.5;           // -cfl
  double cq = 2.0, cl = 0.1;  // -cq, -cl: quadratic and linear artificial viscosity
  double hg = 0.1;            // -hg: hourglass viscosity coefficient
  double t_print = 5.0;       // -tprint: interval between progress rows, us
};

Options parse_options(int argc, char** argv) {
  Options o;
  reference::Arguments args("taylor_reference", argc, argv);
  while (args.next()) {
    const std::string& opt = args.option();
    if (opt == "-f") o.refine = args.integer(1, 64);
    else if (opt == "-wall") {
      const std::string w = args.value();
      if (w != "sym" && w != "contact") args.fail("expected sym or contact, got '" + w + "'");
      o.contact_wall = (w == "contact");
    } else if (opt == "-v") o.v0 = args.number(false);
    else if (opt == "-tend") o.t_end = args.number(false);
    else if (opt == "-kestop") o.ke_stop = args.number(true);
    else if (opt == "-cfl") o.cfl = args.number(false);
    else if (opt == "-cq") o.cq = args.number(true);
    else if (opt == "-cl") o.cl = args.number(true);
    else if (opt == "-hg") o.hg = args.number(true);
    else if (opt == "-tprint") o.t_print = args.number(false);
    else args.fail("unknown option");
  }
  return o;
}

// ----------------------------------------------------------------- material
// OFHC copper.  Pressure p = p_c(mu) + gamma0 rho0 e with mu = rho/rho0 - 1 and
// p_c the Hugoniot-referenced cold curve; Johnson-Cook flow stress.
struct Copper {
  double rho0 = 8.93;    // g/cm^3
  double c0 = 0.394;     // Hugoniot intercept, cm/us
  double s = 1.489;      // Hugoniot slope
  double gamma0 = 2.02;  // Grueneisen coefficient
  double G = 0.477;      // shear modulus, Mbar
  double A = 9.0e-4, B = 2.92e-3, n = 0.31;  // Johnson-Cook hardening, Mbar
  double C = 0.025, rate0 = 1e-6;            // strain-rate term, reference rate 1/us
  double m = 1.09, T_room = 294, T_melt = 1356;  // thermal softening, K
  double cp = 3.83e-6;   // specific heat, (cm/us)^2 / K
  double chi = 0.9;      // Taylor-Quinney fraction of plastic work turned into heat

  double cold_pressure(double mu) const {
    double K0 = rho0 * c0 * c0;
    if (mu > 0) { double d = 1 - (s - 1) * mu; return K0 * mu * (1 + (1 - gamma0 / 2) * mu) / (d * d); }
    return K0 * mu;
  }
  double cold_pressure_slope(double mu) const {  // dp_c/dmu, central difference
    double h = 1e-7;
    return (cold_pressure(mu + h) - cold_pressure(mu - h)) / (2 * h);
  }
  double flow_stress(double eps_p, double rate, double T) const {
    double r = std::max(rate / rate0, 1.0);  // no rate softening below the reference rate
    double Ts = (T - T_room) / (T_melt - T_room);
    Ts = std::min(std::max(Ts, 0.0), 1.0);
    return (A + B * (eps_p > 0 ? std::pow(eps_p, n) : 0.0)) * (1 + C * std::log(r)) * (1 - std::pow(Ts, m));
  }
};

// --------------------------------------------------------------------- mesh
// Uniform (5 f) x (33 f) grid on the rod cross-section; the wall is z = 0, the
// axis r = 0.  Zone corners run counter-clockwise: (i,j) (i+1,j) (i+1,j+1) (i,j+1).
struct Mesh {
  int nr = 0, nz = 0;  // zones in r and z
  int ni = 0, nj = 0;  // nodes in r and z
  std::vector<int> corners;  // 4 node ids per zone
  int node(int i, int j) const { return j * ni + i; }
  int num_nodes() const { return ni * nj; }
  int num_zones() const { return nr * nz; }
  const int* zone_nodes(int k) const { return &corners[4 * k]; }
};

Mesh make_mesh(int refine) {
  Mesh mesh;
  mesh.nr = 5 * refine; mesh.nz = 33 * refine;
  mesh.ni = mesh.nr + 1; mesh.nj = mesh.nz + 1;
  mesh.corners.resize(4 * mesh.num_zones());
  for (int j = 0; j < mesh.nz; j++)
    for (int i = 0; i < mesh.nr; i++) {
      int* c = &mesh.corners[4 * (j * mesh.nr + i)];
      c[0] = mesh.node(i, j); c[1] = mesh.node(i + 1, j);
      c[2] = mesh.node(i + 1, j + 1); c[3] = mesh.node(i, j + 1);
    }
  return mesh;
}

// -------------------------------------------------------------------- state
struct Nodes {
  std::vector<double> r, z;    // position at t^n
  std::vector<double> ur, uz;  // velocity at t^{n-1/2} (t^{n+1/2} after the node update)
  std::vector<double> mass;    // lumped: a quarter of each adjacent zone's mass
};

struct Zones {
  std::vector<double> mass, volume, rho;
  std::vector<double> e, p, q;         // specific internal energy, pressure, artificial viscosity
  std::vector<double> srr, szz, srz;   // stress deviator (s_tt = -s_rr - s_zz)
  std::vector<double> eps_p, T;        // equivalent plastic strain, temperature
  std::vector<double> c, dt_stable;    // sound speed, zone time-step limit
};

struct Quad { double r[4], z[4]; };

Quad gather(const int* nd, const std::vector<double>& r, const std::vector<double>& z) {
  Quad x;
  for (int a = 0; a < 4; a++) { x.r[a] = r[nd[a]]; x.z[a] = z[nd[a]]; }
  return x;
}

// One-point (zone-centre) gradient operator: b_a = 2A dN_a/dx.
struct QuadGeometry { double br[4], bz[4], area, rbar; };

QuadGeometry quad_geometry(const Quad& x) {
  const double* r = x.r; const double* z = x.z;
  QuadGeometry g;
  g.br[0] = z[1] - z[3]; g.br[1] = z[2] - z[0]; g.br[2] = z[3] - z[1]; g.br[3] = z[0] - z[2];
  g.bz[0] = r[3] - r[1]; g.bz[1] = r[0] - r[2]; g.bz[2] = r[1] - r[3]; g.bz[3] = r[2] - r[0];
  g.area = 0.5 * ((r[2] - r[0]) * (z[3] - z[1]) - (r[3] - r[1]) * (z[2] - z[0]));
  g.rbar = 0.25 * (r[0] + r[1] + r[2] + r[3]);
  return g;
}

// Smallest zone "altitude" A / edge length: the length scale of the CFL limit.
double min_altitude(const Quad& x, double area) {
  double h = 1e30;
  for (int a = 0; a < 4; a++) {
    int b = (a + 1) % 4;
    h = std::min(h, area / std::hypot(x.r[b] - x.r[a], x.z[b] - x.z[a]));
  }
  return h;
}

struct Problem { double radius = 0.38, length = 2.54; };

// Rod at rest in its stress-free state, moving as a whole at -v0 towards z = 0.
void initialise(const Copper& mat, const Options& opt, const Mesh& mesh, Nodes& nodes, Zones& zones) {
  const Problem rod;
  const int nn = mesh.num_nodes(), nzn = mesh.num_zones();
  nodes.r.resize(nn); nodes.z.resize(nn);
  nodes.ur.assign(nn, 0.0); nodes.uz.assign(nn, -opt.v0); nodes.mass.assign(nn, 0.0);
  for (int j = 0; j < mesh.nj; j++)
    for (int i = 0; i < mesh.ni; i++) {
      nodes.r[mesh.node(i, j)] = rod.radius * i / mesh.nr;
      nodes.z[mesh.node(i, j)] = rod.length * j / mesh.nz;
    }
  for (auto* v : {&zones.e, &zones.p, &zones.q, &zones.srr, &zones.szz, &zones.srz, &zones.eps_p}) v->assign(nzn, 0.0);
  zones.T.assign(nzn, mat.T_room);
  zones.mass.resize(nzn); zones.volume.resize(nzn); zones.rho.resize(nzn);
  zones.c.resize(nzn); zones.dt_stable.resize(nzn);
  // initial longitudinal (bulk + 4/3 shear) sound speed
  const double c_init = std::sqrt((mat.rho0 * mat.c0 * mat.c0 + 4 * mat.G / 3) / mat.rho0);
  for (int k = 0; k < nzn; k++) {
    const int* nd = mesh.zone_nodes(k);
    Quad x = gather(nd, nodes.r, nodes.z);
    QuadGeometry g = quad_geometry(x);
    zones.volume[k] = g.area * g.rbar;
    zones.rho[k] = mat.rho0;
    zones.mass[k] = mat.rho0 * zones.volume[k];
    zones.c[k] = c_init;
    zones.dt_stable[k] = opt.cfl * min_altitude(x, g.area) / c_init;
    for (int a = 0; a < 4; a++) nodes.mass[nd[a]] += 0.25 * zones.mass[k];
  }
}

// ------------------------------------------------- corner forces + hourglass
// Stress and hourglass forces are kept apart so their work can be tallied apart.
struct NodalForces { std::vector<double> fr, fz, hr, hz; };

// F_a = -V dD/du_a : sigma with V = A rbar: the hoop stress enters through
// dD_tt/du_ra = 1/(4 rbar), giving -s_tt A/4 (exactly compatible with
// dV/dt = V (D_rr + D_zz + ubar_r / rbar)).
void add_stress_forces(const Zones& zones, int k, const QuadGeometry& g, const int* nd, NodalForces& f) {
  double P = zones.p[k] + zones.q[k];
  double srr = zones.srr[k] - P, szz = zones.szz[k] - P, srz = zones.srz[k];
  double stt = -(zones.srr[k] + zones.szz[k]) - P;
  for (int a = 0; a < 4; a++) {
    f.fr[nd[a]] += -0.5 * g.rbar * (srr * g.br[a] + srz * g.bz[a]) - stt * g.area * 0.25;
    f.fz[nd[a]] += -0.5 * g.rbar * (szz * g.bz[a] + srz * g.br[a]);
  }
}

// Flanagan & Belytschko (IJNME 17, 1981): the gamma vectors
// gamma_a = (h_a - (h.x) b_a / 2A) / 4, h = (1,-1,1,-1), are orthogonal to every
// linear velocity field, so this viscous force resists only the hourglass mode.
void add_hourglass_forces(const Nodes& nodes, const Quad& x, const QuadGeometry& g, const int* nd, double rho,
                          double c, double hg, NodalForces& f) {
  static constexpr double h[4] = {1, -1, 1, -1};
  double hr = 0, hz = 0;
  for (int a = 0; a < 4; a++) { hr += h[a] * x.r[a]; hz += h[a] * x.z[a]; }
  double gamma[4], qr = 0, qz = 0;
  for (int a = 0; a < 4; a++) {
    gamma[a] = 0.25 * (h[a] - (hr * g.br[a] + hz * g.bz[a]) / (2 * g.area));
    qr += gamma[a] * nodes.ur[nd[a]]; qz += gamma[a] * nodes.uz[nd[a]];
  }
  double coeff = 4 * hg * rho * c * std::sqrt(g.area) * g.rbar;
  for (int a = 0; a < 4; a++) { f.hr[nd[a]] -= coeff * qr * gamma[a]; f.hz[nd[a]] -= coeff * qz * gamma[a]; }
}

// Forces at x^n from sigma^n; hourglass viscosity from u^{n-1/2}.
void compute_nodal_forces(const Mesh& mesh, const Nodes& nodes, const Zones& zones, double hg, NodalForces& f) {
  for (auto* v : {&f.fr, &f.fz, &f.hr, &f.hz}) v->assign(mesh.num_nodes(), 0.0);
  for (int k = 0; k < mesh.num_zones(); k++) {
    const int* nd = mesh.zone_nodes(k);
    Quad x = gather(nd, nodes.r, nodes.z);
    QuadGeometry g = quad_geometry(x);
    add_stress_forces(zones, k, g, nd, f);
    add_hourglass_forces(nodes, x, g, nd, zones.mass[k] / zones.volume[k], zones.c[k], hg, f);
  }
}

// ---------------------------------------------------------------- node update
// Work done on the nodes (trapezoidal in velocity) by each kind of force; the
// constraint term covers the axis and the wall.
struct WorkTally { double stress = 0, hourglass = 0, constraint = 0; };

// u^{n+1/2} = u^{n-1/2} + dt_v F / m, then the axis (u_r = 0) and wall
// conditions; x^{n+1} = x^n + dt u^{n+1/2}.  With -wall contact a node that
// would cross z = 0 while moving down is stopped on the wall, and may leave it.
void update_nodes(const Mesh& mesh, const Options& opt, double dt, double dt_v, const NodalForces& f, Nodes& nodes,
                  std::vector<double>& r_new, std::vector<double>& z_new, WorkTally& work) {
  for (int n = 0; n < mesh.num_nodes(); n++) {
    const double m = nodes.mass[n];
    const double ur_old = nodes.ur[n], uz_old = nodes.uz[n];
    double dur_s = dt_v * f.fr[n] / m, duz_s = dt_v * f.fz[n] / m;
    double dur_h = dt_v * f.hr[n] / m, duz_h = dt_v * f.hz[n] / m;
    double ur_free = ur_old + dur_s + dur_h, uz_free = uz_old + duz_s + duz_h;
    double ur = ur_free, uz = uz_free;
    const bool on_axis = (n % mesh.ni == 0), on_bottom = (n / mesh.ni == 0);
    if (on_axis) ur = 0;
    if (!opt.contact_wall && on_bottom) uz = 0;
    double z1 = nodes.z[n] + dt * uz;
    if (opt.contact_wall && z1 <= 0 && uz < 0) { uz = 0; z1 = 0; }
    double ur_mid = 0.5 * (ur + ur_old), uz_mid = 0.5 * (uz + uz_old);
    work.stress += m * (dur_s * ur_mid + duz_s * uz_mid);
    work.hourglass += m * (dur_h * ur_mid + duz_h * uz_mid);
    work.constraint += m * ((ur - ur_free) * ur_mid + (uz - uz_free) * uz_mid);
    nodes.ur[n] = ur; nodes.uz[n] = uz;
    r_new[n] = on_axis ? 0.0 : nodes.r[n] + dt * ur;
    z_new[n] = z1;
  }
}

// ---------------------------------------------------------------- zone update
// Rate of deformation and spin from the one-point gradient at the time-centred
// geometry x^{n+1/2}; hoop rate D_tt = mean(u_r) / mean(r).
struct StrainRate { double rr, zz, tt, rz, spin, div; };

StrainRate strain_rate(const QuadGeometry& g, const double* ur, const double* uz) {
  double drr = 0, dzz = 0, durdz = 0, duzdr = 0, ur_mean = 0;
  for (int a = 0; a < 4; a++) {
    drr += g.br[a] * ur[a]; dzz += g.bz[a] * uz[a];
    durdz += g.bz[a] * ur[a]; duzdr += g.br[a] * uz[a];
    ur_mean += 0.25 * ur[a];
  }
  const double inv2A = 1.0 / (2 * g.area);
  drr *= inv2A; dzz *= inv2A; durdz *= inv2A; duzdr *= inv2A;
  StrainRate D;
  D.rr = drr; D.zz = dzz; D.tt = ur_mean / g.rbar;
  D.rz = 0.5 * (durdz + duzdr); D.spin = 0.5 * (durdz - duzdr);
  D.div = D.rr + D.zz + D.tt;
  return D;
}

// Von Mises equivalent of the deviatoric strain rate; drives Johnson-Cook's rate term.
double equivalent_rate(const StrainRate& D) {
  double d3 = D.div / 3;
  double dr = D.rr - d3, dz = D.zz - d3, dt = D.tt - d3;
  return std::sqrt(2.0 / 3.0 * (dr * dr + dz * dz + dt * dt + 2 * D.rz * D.rz));
}

struct Deviator {
  double rr, zz, rz;
  double tt() const { return -(rr + zz); }
  double von_mises() const { double t = tt(); return std::sqrt(1.5 * (rr * rr + zz * zz + t * t + 2 * rz * rz)); }
};

// Hypoelastic trial stress with the Jaumann (co-rotational) rate, as in HEMP.
Deviator jaumann_trial(const Deviator& s0, const StrainRate& D, double G, double dt) {
  double d3 = D.div / 3;
  Deviator s;
  s.rr = s0.rr + dt * (2 * G * (D.rr - d3) + 2 * D.spin * s0.rz);
  s.zz = s0.zz + dt * (2 * G * (D.zz - d3) - 2 * D.spin * s0.rz);
  s.rz = s0.rz + dt * (2 * G * D.rz + D.spin * (s0.zz - s0.rr));
  return s;
}

// Wilkins' radial return onto the J2 yield surface; the plastic work (fraction
// chi) heats the zone adiabatically.  Flow stress uses the total strain rate.
void radial_return(const Copper& mat, double rate, double rho, Deviator& s, double& eps_p, double& T) {
  double Y = mat.flow_stress(eps_p, rate, T);
  double seq = s.von_mises();
  if (!(seq > Y)) return;  // elastic
  double f = Y / seq;
  s.rr *= f; s.zz *= f; s.rz *= f;
  double deps = (seq - Y) / (3 * mat.G);
  eps_p += deps;
  T += mat.chi * Y * deps / (rho * mat.cp);
}

// Deviatoric work over the step, time-centred stress times D.
double deviatoric_work(const Deviator& s0, const Deviator& s1, const StrainRate& D, double dt, double V_half) {
  double srr = 0.5 * (s0.rr + s1.rr), szz = 0.5 * (s0.zz + s1.zz);
  double stt = 0.5 * (s0.tt() + s1.tt()), srz = 0.5 * (s0.rz + s1.rz);
  return dt * V_half * (srr * D.rr + szz * D.zz + stt * D.tt + 2 * srz * D.rz);
}

// HEMP artificial viscosity, quadratic + linear, in compression only.
double artificial_viscosity(const Options& opt, double rho, double area, double c, double div) {
  if (!(div < 0)) return 0;
  return rho * (opt.cq * opt.cq * area * div * div + opt.cl * c * std::sqrt(area) * (-div));
}

// Energy equation de = (dE_dev - (p^{n+1/2} + q) dV) / M with p^{n+1/2} the mean
// of old and new pressure; the EOS is linear in e, so the implicit solve is exact.
void update_energy_pressure(const Copper& mat, double M, double rho1, double dV, double dE_dev, double q,
                            double& e, double& p) {
  double mu1 = rho1 / mat.rho0 - 1;
  double pc1 = mat.cold_pressure(mu1);
  double e_star = e + dE_dev / M - (0.5 * p + q) * dV / M;
  double grho0 = mat.gamma0 * mat.rho0;
  e = (e_star - 0.5 * pc1 * dV / M) / (1 + 0.5 * grho0 * dV / M);
  p = pc1 + grho0 * e;
}

// Longitudinal sound speed from the EOS bulk modulus (floored at 10 % of rho0 c0^2) plus 4G/3.
double sound_speed(const Copper& mat, double rho1, double p1) {
  double mu1 = rho1 / mat.rho0 - 1;
  double grho0 = mat.gamma0 * mat.rho0;
  double K = rho1 * (mat.cold_pressure_slope(mu1) / mat.rho0 + grho0 * p1 / (rho1 * rho1));
  K = std::max(K, 0.1 * mat.rho0 * mat.c0 * mat.c0);
  return std::sqrt((K + 4 * mat.G / 3) / rho1);
}

// HEMP time-step limit with the viscosity's contribution b: dt = cfl h / (b + sqrt(b^2 + c^2)).
double stable_time_step(const Options& opt, double h, double area, double c, double div) {
  double b = opt.cl * c + ((div < 0) ? opt.cq * opt.cq * std::sqrt(area) * (-div) : 0.0);
  return opt.cfl * h / (b + std::sqrt(b * b + c * c));
}

// Advances zone k from t^n to t^{n+1}; false if the zone turned inside out.
bool update_zone(const Copper& mat, const Options& opt, const Quad& x_half, const Quad& x_new, const double* ur,
                 const double* uz, double dt, Zones& zones, int k) {
  QuadGeometry gh = quad_geometry(x_half), g1 = quad_geometry(x_new);
  if (g1.area <= 0 || gh.area <= 0) return false;
  StrainRate D = strain_rate(gh, ur, uz);
  const double M = zones.mass[k];
  const double V1 = g1.area * g1.rbar, V_half = gh.area * gh.rbar, dV = V1 - zones.volume[k];
  const double rho1 = M / V1, rho_half = M / V_half;

  Deviator s0{zones.srr[k], zones.szz[k], zones.srz[k]};
  Deviator s1 = jaumann_trial(s0, D, mat.G, dt);
  radial_return(mat, equivalent_rate(D), rho1, s1, zones.eps_p[k], zones.T[k]);
  zones.srr[k] = s1.rr; zones.szz[k] = s1.zz; zones.srz[k] = s1.rz;

  double q = artificial_viscosity(opt, rho_half, gh.area, zones.c[k], D.div);
  update_energy_pressure(mat, M, rho1, dV, deviatoric_work(s0, s1, D, dt, V_half), q, zones.e[k], zones.p[k]);
  zones.q[k] = q; zones.volume[k] = V1; zones.rho[k] = rho1;

  double c = sound_speed(mat, rho1, zones.p[k]);
  zones.c[k] = c;
  zones.dt_stable[k] = stable_time_step(opt, min_altitude(x_new, g1.area), g1.area, c, D.div);
  return true;
}

bool update_zones(const Copper& mat, const Options& opt, const Mesh& mesh, const Nodes& nodes,
                  const std::vector<double>& r_new, const std::vector<double>& z_new, double dt, double t, Zones& zones) {
  bool ok = true;
  for (int k = 0; k < mesh.num_zones(); k++) {
    const int* nd = mesh.zone_nodes(k);
    Quad x_half, x_new = gather(nd, r_new, z_new);
    double ur[4], uz[4];
    for (int a = 0; a < 4; a++) {
      x_half.r[a] = 0.5 * (nodes.r[nd[a]] + r_new[nd[a]]);
      x_half.z[a] = 0.5 * (nodes.z[nd[a]] + z_new[nd[a]]);
      ur[a] = nodes.ur[nd[a]]; uz[a] = nodes.uz[nd[a]];
    }
    if (!update_zone(mat, opt, x_half, x_new, ur, uz, dt, zones, k)) {
      ok = false;
      std::fprintf(stderr, "zone %d (i=%d j=%d) non-positive area at t=%g\n", k, k % mesh.nr, k / mesh.nr, t);
    }
  }
  return ok;
}

// ------------------------------------------------------------------ stepping
struct Simulation {
  Copper mat;
  Options opt;
  Mesh mesh;
  Nodes nodes;
  Zones zones;
  NodalForces forces;
  std::vector<double> r_new, z_new;
  WorkTally work;
  double t = 0, dt_old = 0, dt_min = 1e30, dt_max = 0;
  long steps = 0;
};

// One leapfrog cycle; false if a zone tangled.
bool advance(Simulation& sim) {
  double dt = *std::min_element(sim.zones.dt_stable.begin(), sim.zones.dt_stable.end());
  if (sim.dt_old > 0) dt = std::min(dt, 1.2 * sim.dt_old);  // limit growth to 20 % per cycle
  sim.dt_min = std::min(sim.dt_min, dt); sim.dt_max = std::max(sim.dt_max, dt);
  // velocities live at half steps: t^{n+1/2} - t^{n-1/2} (the initial velocity is taken at t^0)
  const double dt_v = (sim.dt_old > 0) ? 0.5 * (sim.dt_old + dt) : 0.5 * dt;
  compute_nodal_forces(sim.mesh, sim.nodes, sim.zones, sim.opt.hg, sim.forces);
  update_nodes(sim.mesh, sim.opt, dt, dt_v, sim.forces, sim.nodes, sim.r_new, sim.z_new, sim.work);
  bool ok = update_zones(sim.mat, sim.opt, sim.mesh, sim.nodes, sim.r_new, sim.z_new, dt, sim.t, sim.zones);
  std::swap(sim.nodes.r, sim.r_new);  // update_nodes rewrites every entry of r_new, z_new next cycle
  std::swap(sim.nodes.z, sim.z_new);
  sim.t += dt; sim.dt_old = dt; sim.steps++;
  return ok;
}

// --------------------------------------------------------------- diagnostics
struct Totals { double kinetic = 0, internal = 0, momentum_z = 0; };

Totals totals(const Nodes& nodes, const Zones& zones) {
  Totals s;
  for (size_t n = 0; n < nodes.mass.size(); n++) {
    s.kinetic += 0.5 * nodes.mass[n] * (nodes.ur[n] * nodes.ur[n] + nodes.uz[n] * nodes.uz[n]);
    s.momentum_z += nodes.mass[n] * nodes.uz[n];
  }
  for (size_t k = 0; k < zones.mass.size(); k++) s.internal += zones.mass[k] * zones.e[k];
  return s;
}

// Closed energy balance (KE + IE + HG + wall_loss) / KE0 - 1, where HG and
// wall_loss are the energies removed by hourglass viscosity and the constraints.
double energy_error(const Totals& s, const WorkTally& w, double ke0) {
  return (s.kinetic + s.internal - w.hourglass - w.constraint - ke0) / ke0;
}

double rod_length(const Nodes& nodes) {
  auto [lo, hi] = std::minmax_element(nodes.z.begin(), nodes.z.end());
  return *hi - *lo;
}

// Max r of the bottom node row, and of those bottom nodes that touch the wall.
struct Footprint { double bottom_row = 0, in_contact = 0; };

Footprint footprint(const Mesh& mesh, const Nodes& nodes) {
  Footprint fp;
  for (int i = 0; i < mesh.ni; i++) {
    int n = mesh.node(i, 0);
    fp.bottom_row = std::max(fp.bottom_row, nodes.r[n]);
    if (nodes.z[n] <= 1e-9) fp.in_contact = std::max(fp.in_contact, nodes.r[n]);
  }
  return fp;
}

// Times of the first axial-momentum sign change (in the elastic test the rod is
// momentarily at rest when the compression wave reaches its top, t = L / c_bar)
// and of lift-off from a contact wall.
struct Events {
  double momentum_sign_change = -1, lift_off = -1;
  bool had_contact = false;
  void update(const Mesh& mesh, const Nodes& nodes, bool contact_wall, double t, double momentum_z) {
    if (momentum_sign_change < 0 && momentum_z >= 0) momentum_sign_change = t;
    bool touching = false;
    for (int i = 0; i < mesh.ni; i++) touching = touching || nodes.z[mesh.node(i, 0)] <= 1e-12;
    had_contact = had_contact || touching;
    if (contact_wall && had_contact && !touching && lift_off < 0) lift_off = t;
  }
};

// The model's constants under the Taylor decks' key names and units, so that a
// check can hold them against apps/taylor/taylor-cu-190-rz.toml.
void print_constants(const Copper& mat, const Options& opt) {
  const Problem rod;
  const struct { const char* key; double value; } constants[] = {
      {"rod.radius_cm", rod.radius},
      {"rod.length_cm", rod.length},
      {"rod.impact_speed_m_s", opt.v0 * 1e4},
      {"eos.rho0_g_cm3", mat.rho0},
      {"eos.c0_m_s", mat.c0 * 1e4},
      {"eos.s", mat.s},
      {"eos.gamma0", mat.gamma0},
      {"strength.shear_modulus_GPa", mat.G * 100},
      {"strength.A_MPa", mat.A * 1e5},
      {"strength.B_MPa", mat.B * 1e5},
      {"strength.n", mat.n},
      {"strength.C", mat.C},
      {"strength.m", mat.m},
      {"strength.reference_strain_rate_per_s", mat.rate0 * 1e6},
      {"strength.room_temperature_K", mat.T_room},
      {"strength.melt_temperature_K", mat.T_melt},
      {"strength.specific_heat_J_kg_K", mat.cp * 1e8},
      {"strength.taylor_quinney", mat.chi},
  };
  for (const auto& c : constants) std::printf("constant %s %.17g\n", c.key, c.value);
}

void print_progress_row(const Simulation& sim, const Totals& s, double ke0) {
  Footprint fp = footprint(sim.mesh, sim.nodes);
  std::printf("%9.3f %9.5f %9.5f %9.5f %11.3e %11.3e %11.3e\n", sim.t, rod_length(sim.nodes), fp.bottom_row,
              fp.in_contact, s.kinetic / ke0, energy_error(s, sim.work, ke0), s.momentum_z);
}

void print_final_report(const Simulation& sim, const Totals& s, double ke0, double mass0, const Events& ev) {
  const Zones& zn = sim.zones;
  Footprint fp = footprint(sim.mesh, sim.nodes);
  double eps_max = 0, mass = 0;
  for (int k = 0; k < sim.mesh.num_zones(); k++) {
    eps_max = std::max(eps_max, zn.eps_p[k]);
    mass += zn.rho[k] * zn.volume[k];
  }
  std::printf("# steps=%ld dt[min,max]=%.4g %.4g  Tmax=%.1f K\n", sim.steps, sim.dt_min, sim.dt_max,
              *std::max_element(zn.T.begin(), zn.T.end()));
  std::printf("# energy / KE0: KE=%.5f IE=%.5f HG=%.5f wall_loss=%.5f\n", s.kinetic / ke0, s.internal / ke0,
              -sim.work.hourglass / ke0, -sim.work.constraint / ke0);
  std::printf("final_length_cm %.17g\n", rod_length(sim.nodes));
  std::printf("footprint_radius_cm %.17g\n", fp.bottom_row);
  std::printf("footprint_contact_cm %.17g\n", fp.in_contact);
  std::printf("t_final_us %.17g\n", sim.t);
  std::printf("max_plastic_strain %.17g\n", eps_max);
  std::printf("energy_error %.17g\n", energy_error(s, sim.work, ke0));
  std::printf("mass_error %.17g\n", (mass - mass0) / mass0);
  std::printf("momentum_sign_change_us %.17g\n", ev.momentum_sign_change);
  std::printf("lift_off_us %.17g\n", ev.lift_off);
}

}  // namespace

// Exit status: 0 done, 2 bad command line, 3 the mesh tangled.
int main(int argc, char** argv) {
  Simulation sim;
  sim.opt = parse_options(argc, argv);
  sim.mesh = make_mesh(sim.opt.refine);
  initialise(sim.mat, sim.opt, sim.mesh, sim.nodes, sim.zones);
  sim.r_new.resize(sim.mesh.num_nodes()); sim.z_new.resize(sim.mesh.num_nodes());
  double mass0 = 0;
  for (double m : sim.zones.mass) mass0 += m;
  const double ke0 = totals(sim.nodes, sim.zones).kinetic;
  std::printf("# taylor_reference: %dx%d zones, wall=%s, cQ=%g cL=%g hg=%g v0=%g cfl=%g; mass/rad=%.10g KE0=%.8g\n",
              sim.mesh.nr, sim.mesh.nz, sim.opt.contact_wall ? "contact" : "sym", sim.opt.cq, sim.opt.cl, sim.opt.hg,
              sim.opt.v0, sim.opt.cfl, mass0, ke0);
  print_constants(sim.mat, sim.opt);
  std::printf("#   t(us)    length   foot_r(bottom row)  foot_r(in contact)  KE/KE0    Eerr/KE0   Pz\n");

  Events events;
  double t_next_print = 0;
  while (true) {
    const bool ok = advance(sim);
    const Totals s = totals(sim.nodes, sim.zones);
    events.update(sim.mesh, sim.nodes, sim.opt.contact_wall, sim.t, s.momentum_z);
    const bool ke_low = sim.opt.ke_stop > 0 && s.kinetic < sim.opt.ke_stop * ke0;
    const bool stop = !ok || ke_low || sim.t >= sim.opt.t_end;
    if (sim.t >= t_next_print || stop) {
      print_progress_row(sim, s, ke0);
      t_next_print += sim.opt.t_print;
    }
    if (stop) {
      std::printf("# stop: %s\n", ke_low ? "KE<kestop" : !ok ? "tangled" : "tend");
      print_final_report(sim, s, ke0, mass0, events);
      return ok ? 0 : 3;
    }
  }
}
