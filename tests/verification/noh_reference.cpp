// noh_reference.cpp -- a classical 1-D Lagrangian reference for the Noh implosion.
//
// A deliberately small, self-contained staggered-grid hydrocode in planar (k = 1),
// cylindrical (k = 2) or spherical (k = 3) symmetry: velocities at the nodes,
// density, energy and pressure in the zones. It runs the paper's Noh case
// (METHOD.md 8.2: gamma 5/3, rho0 1, inflow 1 cm/us, 2 cm zones on 100 cm,
// t_end 60 us) with the paper's viscosity in its 1-D form (METHOD.md 5.3, 5.5
// and the 1-D calibration of 5.2):
//   q = a1 rho c (u_j - u_j+1) + (a2 / 4) rho (u_j+1 - u_j)^2   (second term in compression only),
// the time step (V9) with its growth cap, and Heun's predictor-corrector.
//
// Forces are the compatible ones, F_j = -d(sum_i (p + q)_i V_i)/dr_j, with half
// the two zones' masses at each node, so the work of the forces is exactly the
// zones' internal-energy change and the energy balance closes up to the time
// integration's error. The node at the origin (or the symmetry plane) is held;
// the outer node is free.
//
// Why it is here: it shares no code with hullpoint, so its answers (README,
// "The Noh implosion") tell what this class of scheme gives at the paper's
// resolution, apart from hullpoint's particle discretisation.
//
// Build: the CMake target noh_reference (tests/verification), or
//   g++ -O2 -std=c++17 noh_reference.cpp -o noh_reference
// Usage: noh_reference [-k 1|2|3] [-n zones] [-a1 x] [-a2 x] [-cfl x] [-tend us] [-profile]
#include "reference_arguments.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

struct Options {
  int k = 3;               // -k: 1 planar, 2 cylindrical, 3 spherical
  int zones = 50;          // -n: zones on the extent
  double extent = 100.0;   // cm
  double gamma = 5.0 / 3.0;
  double rho0 = 1.0;       // g/cm^3
  double u0 = 1.0;         // inflow speed, cm/us
  double a1 = 0.75, a2 = 4.0;
  double cfl = 0.8;
  double growth_cap = 1.1;
  double t_end = 60.0;     // us
  bool profile = false;    // -profile: print the final zones
};

Options parse_options(int argc, char** argv) {
  Options o;
  reference::Arguments args("noh_reference", argc, argv);
  while (args.next()) {
    const std::string& opt = args.option();
    if (opt == "-k") o.k = args.integer(1, 3);
    else if (opt == "-n") o.zones = args.integer(4, 100000);
    else if (opt == "-a1") o.a1 = args.number(true);
    else if (opt == "-a2") o.a2 = args.number(true);
    else if (opt == "-cfl") o.cfl = args.number(false);
    else if (opt == "-tend") o.t_end = args.number(false);
    else if (opt == "-profile") o.profile = true;
    else args.fail("unknown option");
  }
  return o;
}

// The zones' volumes are r^k up to the constant of the geometry, which cancels
// from every output; A(r) = dV/dr is the node's area.
struct Geometry {
  int k;
  double volume(double r) const { return std::pow(r, k); }
  double area(double r) const { return k * std::pow(r, k - 1); }
};

struct State {
  std::vector<double> r, u;  // nodes
  std::vector<double> e;     // zones
};

struct Rates {
  std::vector<double> a, de;
  double dt_limit = 0.0;  // (V9) and the kinematic limit at this state
};

class Noh1D {
 public:
  explicit Noh1D(const Options& o) : o_(o), g_{o.k} {
    const int n = o.zones;
    y_.r.resize(n + 1);
    y_.u.assign(n + 1, -o.u0);
    y_.u[0] = 0.0;  // the origin or the symmetry plane
    y_.e.assign(n, 0.0);
    for (int j = 0; j <= n; ++j) y_.r[j] = o.extent * j / n;
    m_.resize(n);
    node_mass_.assign(n + 1, 0.0);
    for (int i = 0; i < n; ++i) {
      m_[i] = o.rho0 * (g_.volume(y_.r[i + 1]) - g_.volume(y_.r[i]));
      node_mass_[i] += 0.5 * m_[i];
      node_mass_[i + 1] += 0.5 * m_[i];
    }
  }

  double density(const State& y, int i) const { return m_[i] / (g_.volume(y.r[i + 1]) - g_.volume(y.r[i])); }

  Rates rates(const State& y) const {
    const int n = o_.zones;
    Rates d;
    d.a.assign(n + 1, 0.0);
    d.de.assign(n, 0.0);
    std::vector<double> P(n);
    d.dt_limit = HUGE_VAL;
    for (int i = 0; i < n; ++i) {
      const double rho = density(y, i);
      const double c = std::sqrt(o_.gamma * (o_.gamma - 1.0) * std::max(y.e[i], 0.0));
      const double du = y.u[i + 1] - y.u[i];
      double q = -o_.a1 * rho * c * du;  // Q1: no switch
      if (du < 0) q += 0.25 * o_.a2 * rho * du * du;
      P[i] = (o_.gamma - 1.0) * rho * y.e[i] + q;
      // (V9) with l = the zone's width and mu = |u_ij| = |du| / 2 (u_i the mean of the nodes'),
      // and a kinematic limit: no zone closes by more than half its width in a step.
      const double width = y.r[i + 1] - y.r[i];
      const double mu = 0.5 * std::abs(du);
      const double signal = c + 2.0 * o_.a1 * c + (du < 0 ? o_.a2 * mu : 0.0);
      if (signal > 0) d.dt_limit = std::min(d.dt_limit, o_.cfl * width / signal);
      if (du < 0) d.dt_limit = std::min(d.dt_limit, 0.5 * width / -du);
    }
    for (int j = 1; j <= n; ++j) {
      const double right = j < n ? P[j] : 0.0;  // nothing outside the outer node
      d.a[j] = g_.area(y.r[j]) * (P[j - 1] - right) / node_mass_[j];
    }
    for (int i = 0; i < n; ++i) {
      const double dV = g_.area(y.r[i + 1]) * y.u[i + 1] - g_.area(y.r[i]) * y.u[i];
      d.de[i] = -P[i] * dV / m_[i];
    }
    return d;
  }

  double energy(const State& y) const {
    double E = 0.0;
    for (std::size_t j = 0; j < y.u.size(); ++j) E += 0.5 * node_mass_[j] * y.u[j] * y.u[j];
    for (std::size_t i = 0; i < y.e.size(); ++i) E += m_[i] * y.e[i];
    return E;
  }

  // Heun's predictor-corrector to t_end; the step from the state at its start.
  int run() {
    double t = 0.0, dt_previous = 0.0;
    int steps = 0;
    while (t < o_.t_end * (1.0 - 1e-12)) {
      const Rates d0 = rates(y_);
      double dt = d0.dt_limit;
      if (dt_previous > 0.0) dt = std::min(dt, o_.growth_cap * dt_previous);
      dt = std::min(dt, o_.t_end - t);
      if (!(dt > 1e-12 * o_.t_end)) {
        std::fprintf(stderr, "noh_reference: time step %g at t = %g us\n", dt, t);
        std::exit(1);
      }
      State y1 = y_;
      advance(y1, y_, d0, dt);
      const Rates d1 = rates(y1);
      for (std::size_t j = 0; j < y_.r.size(); ++j) {
        y_.r[j] += 0.5 * dt * (y_.u[j] + y1.u[j]);
        y_.u[j] += 0.5 * dt * (d0.a[j] + d1.a[j]);
      }
      for (std::size_t i = 0; i < y_.e.size(); ++i) y_.e[i] += 0.5 * dt * (d0.de[i] + d1.de[i]);
      t += dt;
      check_state(t);
      dt_previous = dt;
      ++steps;
    }
    t_ = t;
    return steps;
  }

  const State& state() const { return y_; }
  double time() const { return t_; }

 private:
  // A tangled zone or a non-finite energy stops the run with a message, never NaN output.
  void check_state(double t) const {
    for (int i = 0; i < o_.zones; ++i)
      if (!(y_.r[i + 1] > y_.r[i]) || !std::isfinite(y_.e[i])) {
        std::fprintf(stderr, "noh_reference: zone %d collapsed or lost its energy at t = %g us\n", i, t);
        std::exit(1);
      }
  }

  static void advance(State& out, const State& y, const Rates& d, double dt) {
    for (std::size_t j = 0; j < y.r.size(); ++j) {
      out.r[j] = y.r[j] + dt * y.u[j];
      out.u[j] = y.u[j] + dt * d.a[j];
    }
    for (std::size_t i = 0; i < y.e.size(); ++i) out.e[i] = y.e[i] + dt * d.de[i];
  }

  Options o_;
  Geometry g_;
  State y_;
  std::vector<double> m_, node_mass_;
  double t_ = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse_options(argc, argv);
  Noh1D sim(o);
  const double E0 = sim.energy(sim.state());
  const int steps = sim.run();
  const State& y = sim.state();
  const double t = sim.time();

  // Exact solution (METHOD.md 8.2, E1-E3).
  const double compression = (o.gamma + 1.0) / (o.gamma - 1.0);
  const double rho_plateau = o.rho0 * std::pow(compression, o.k);
  const double rho_ahead = o.rho0 * std::pow(compression, o.k - 1);
  const double r_shock = 0.5 * (o.gamma - 1.0) * o.u0 * t;

  // The plateau as the apps measure it: zones with 0.25 r_s < R < 0.75 r_s.
  // The shock: the outermost crossing of the mean of the plateau and the
  // density just ahead, interpolated between zone centres.
  const double threshold = 0.5 * (rho_plateau + rho_ahead);
  double sum = 0.0, energy_sum = 0.0, shock = 0.0;
  int count = 0;
  const int n = o.zones;
  std::vector<double> centre(n), rho(n);
  for (int i = 0; i < n; ++i) {
    centre[i] = 0.5 * (y.r[i] + y.r[i + 1]);
    rho[i] = sim.density(y, i);
    if (centre[i] > 0.25 * r_shock && centre[i] < 0.75 * r_shock) {
      sum += rho[i];
      energy_sum += y.e[i];
      ++count;
    }
  }
  for (int i = n - 1; i > 0; --i)
    if (rho[i - 1] >= threshold && rho[i] < threshold) {
      shock = centre[i - 1] + (threshold - rho[i - 1]) * (centre[i] - centre[i - 1]) / (rho[i] - rho[i - 1]);
      break;
    }

  if (o.profile)
    for (int i = 0; i < n; ++i) std::printf("zone %.6f %.6f %.6f\n", centre[i], rho[i], y.e[i]);
  std::printf("constant gas.gamma %.17g\nconstant gas.rho0 %.17g\nconstant gas.inflow_speed %.17g\n", o.gamma, o.rho0,
              o.u0);
  std::printf("constant viscosity.a1 %.17g\nconstant viscosity.a2 %.17g\n", o.a1, o.a2);
  std::printf("constant time.cfl %.17g\nconstant time.t_end %.17g\nconstant time.growth_cap %.17g\n", o.cfl, o.t_end,
              o.growth_cap);
  std::printf("constant mesh.extent %.17g\nconstant mesh.spacing %.17g\n", o.extent, o.extent / n);
  std::printf("steps %d\nt_final %.10g\n", steps, t);
  std::printf("plateau_density_mean %.10g\nplateau_density_exact %.10g\nplateau_zones %d\n", count ? sum / count : 0.0,
              rho_plateau, count);
  std::printf("plateau_energy_mean %.10g\nplateau_energy_exact %.10g\n", count ? energy_sum / count : 0.0,
              0.5 * o.u0 * o.u0);
  std::printf("shock_radius %.10g\nshock_radius_exact %.10g\n", shock, r_shock);
  std::printf("origin_density %.10g\norigin_energy %.10g\n", rho[0], y.e[0]);
  std::printf("energy_error %.6e\n", sim.energy(y) / E0 - 1.0);
  return 0;
}
