// hullpoint-noh --deck FILE [--out DIR] [--restart FILE] [--quiet]
//
// The Noh implosion on the dual particle lattice (METHOD.md 8.2). Reads and
// checks the whole deck before writing anything, builds the initial state
// (or reads a restart), writes snapshots (DIR/snapshot_*.h5 + .xmf and the
// series DIR/snapshot.xmf), restart files (DIR/restart_*.hprst),
// DIR/profile.csv, DIR/profile.png and DIR/summary.json.
//
// The step is the library's DualHydroStepper (neighbors refreshed from the
// previous lists, the rates of METHOD 6.6, the predictor-corrector G13);
// everything it carries between steps is in the restart file, so a
// restarted run repeats the original bit for bit.
// Exit status: 0 done; 2 bad arguments or deck (the message names the key);
// 4 the run failed mid-way (the message names the step, the particle and
// the quantity; the last good state is written as snapshot and restart).

#include "noh_config.hpp"
#include "noh_output.hpp"

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/geometry.hpp>
#include <hullpoint/io/json_summary.hpp>
#include <hullpoint/io/particle_restart.hpp>
#include <hullpoint/io/particle_snapshot.hpp>
#include <hullpoint/io/progress.hpp>
#include <hullpoint/io/restart.hpp>
#include <hullpoint/io/snapshot.hpp>
#include <hullpoint/kernels/dual_hydro_step.hpp>
#include <hullpoint/kernels/materials/ideal_gas.hpp>
#include <hullpoint/kernels/problems/noh_metrics.hpp>
#include <hullpoint/kernels/problems/noh_setup.hpp>

#include <Kokkos_Core.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>

#ifndef HULLPOINT_NOH_PLOT_SCRIPT
#define HULLPOINT_NOH_PLOT_SCRIPT "plot_profile.py"
#endif

namespace fs = std::filesystem;

namespace {

constexpr const char* app_name = "hullpoint-noh";
constexpr int exit_bad_input = 2;
constexpr int exit_run_failed = 4;

struct Options {
  fs::path deck;
  fs::path out = "noh-out";
  std::optional<fs::path> restart;
  bool quiet = false;
};

[[noreturn]] void usage(const std::string& problem) {
  std::fprintf(stderr, "%s: %s\nusage: %s --deck FILE [--out DIR] [--restart FILE] [--quiet]\n", app_name,
               problem.c_str(), app_name);
  std::exit(exit_bad_input);
}

Options parse_arguments(int argc, char* argv[]) {
  Options o;
  bool have_deck = false;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    const auto value = [&]() -> std::string {
      if (k + 1 >= argc) usage(a + " needs a value");
      return argv[++k];
    };
    if (a == "--deck") {
      o.deck = value();
      have_deck = true;
    } else if (a == "--out") {
      o.out = value();
    } else if (a == "--restart") {
      o.restart = value();
    } else if (a == "--quiet") {
      o.quiet = true;
    } else if (a == "--help" || a == "-h") {
      usage("help");
    } else if (a.rfind("--kokkos", 0) == 0) {
      continue;  // Kokkos options, read by Kokkos::initialize
    } else {
      usage("unknown argument " + a);
    }
  }
  if (!have_deck) usage("--deck is required");
  return o;
}

std::string restart_name(std::int64_t step) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "restart_%08lld.hprst", static_cast<long long>(step));
  return buf;
}

// The deck values a restart must agree with.
void put_setup(hullpoint::io::RestartData& r, const noh_app::Config& c) {
  r.put_scalar("setup/spacing", c.setup.spacing);
  r.put_scalar("setup/extent", c.setup.extent);
  r.put_scalar("setup/gamma", c.setup.gamma);
  r.put_scalar("setup/rho0", c.setup.rho0);
  r.put_scalar("setup/inflow_speed", c.setup.inflow_speed);
}

void check_setup(const hullpoint::io::RestartData& r, const noh_app::Config& c) {
  const auto same = [&](const char* name, double deck_value, const char* key) {
    const double v = r.scalar(std::string("setup/") + name);
    if (v != deck_value) {
      char buf[1024];
      std::snprintf(buf, sizeof buf, " = %.17g, deck %s has %.17g", v, c.deck.c_str(), deck_value);
      throw hullpoint::Error("restart " + r.source + " was written for " + hullpoint::io::Deck::describe_key(key) + buf);
    }
  };
  same("spacing", c.setup.spacing, "mesh.spacing");
  same("extent", c.setup.extent, "mesh.extent");
  same("gamma", c.setup.gamma, "gas.gamma");
  same("rho0", c.setup.rho0, "gas.rho0");
  same("inflow_speed", c.setup.inflow_speed, "gas.inflow_speed");
}

hullpoint::Q1Form q1_form(const std::string& s) {
  return s == "literal" ? hullpoint::Q1Form::literal : hullpoint::Q1Form::symmetrized;
}
hullpoint::Q2Form q2_form(const std::string& s) {
  if (s == "continuous") return hullpoint::Q2Form::continuous;
  if (s == "plain_sum") return hullpoint::Q2Form::plain_sum;
  return hullpoint::Q2Form::normalized;
}

template <class Geometry>
hullpoint::DualHydroParams hydro_params(const noh_app::Config& cfg) {
  hullpoint::DualHydroParams p;
  p.viscosity.a1 = cfg.a1;
  p.viscosity.a2 = cfg.a2;
  p.viscosity.q1 = q1_form(cfg.q1_form);
  p.viscosity.q2 = q2_form(cfg.q2_form);
  p.hull.blend = cfg.blend;
  p.cfl = cfg.cfl;
  p.growth_cap = cfg.growth_cap;
  for (int a = 0; a < Geometry::dim; ++a) p.symmetry_planes |= hullpoint::flags::symmetry(a);
  return p;
}

template <class Geometry>
int run(const noh_app::Config& cfg, const Options& opt) {
  using Space = Kokkos::DefaultExecutionSpace;
  const Space space;
  const auto exact = cfg.exact();

  using Mem = Space::memory_space;
  using Gas = hullpoint::Material<hullpoint::IdealGas>;
  const auto params = hydro_params<Geometry>(cfg);
  hullpoint::DualHydroState<Geometry, Mem> y;
  std::int64_t& step = y.steps;
  double& t = y.t;
  double energy_initial = 0.0;
  double next_snapshot = 0.0, next_restart = 0.0;
  hullpoint::io::SnapshotSeries series(opt.out, "snapshot");
  if (opt.restart) {
    const auto r = hullpoint::io::read_restart(*opt.restart, {app_name, Geometry::name, Geometry::dim});
    check_setup(r, cfg);
    hullpoint::io::get_particles<Geometry>(r, y.stress, y.velocity);
    y.stress_to_vel = hullpoint::io::get_neighbor_list<Mem>(r, "stress_to_vel", y.stress.size());
    y.vel_to_stress = hullpoint::io::get_neighbor_list<Mem>(r, "vel_to_stress", y.velocity.size());
    step = r.step;
    t = r.time;
    energy_initial = r.scalar("energy_initial");
    next_snapshot = r.scalar("next_snapshot");
    next_restart = r.scalar("next_restart");
    y.dt_last = r.scalar("dt_previous");
    series.resume(step);
  } else {
    auto init = hullpoint::noh::initial_state<Geometry>(space, cfg.setup);
    y.stress = init.stress;
    y.velocity = init.velocity;
    energy_initial = hullpoint::noh::total_energy(y.stress, y.velocity);
    hullpoint::initialize_dual_neighbors(space, y, params, cfg.setup.spacing);
    // The growth cap turns a deck's dt_initial into the first step's bound.
    if (cfg.dt_initial > 0.0) y.dt_last = cfg.dt_initial / cfg.growth_cap;
  }

  const auto write_restart = [&](double next_snap, double next_rest) {
    hullpoint::io::RestartData r;
    r.app = app_name;
    r.step = step;
    r.time = t;
    hullpoint::io::put_particles<Geometry>(r, y.stress, y.velocity);
    hullpoint::io::put_neighbor_list(r, "stress_to_vel", y.stress_to_vel);
    hullpoint::io::put_neighbor_list(r, "vel_to_stress", y.vel_to_stress);
    put_setup(r, cfg);
    r.put_scalar("energy_initial", energy_initial);
    r.put_scalar("next_snapshot", next_snap);
    r.put_scalar("next_restart", next_rest);
    r.put_scalar("dt_previous", y.dt_last);
    hullpoint::io::write_restart(opt.out / restart_name(step), r);
  };
  const auto write_snapshot = [&] {
    series.write(hullpoint::io::dual_snapshot<Geometry>(y.stress, y.velocity, step, t));
  };
  const auto interval_after = [](double now, double interval) { return interval > 0 ? now + interval : -1.0; };

  const auto wall_start = std::chrono::steady_clock::now();
  if (!opt.restart) {
    write_snapshot();
    next_snapshot = interval_after(t, cfg.snapshot_interval);
    next_restart = interval_after(t, cfg.restart_interval);
    write_restart(next_snapshot, next_restart);
  }

  const std::int64_t first_step = step;
  hullpoint::io::Progress progress(t, cfg.t_end, opt.quiet);
  std::string failure;
  hullpoint::DualHydroStepper<Geometry, Gas, Space> stepper(space, y, Gas{hullpoint::IdealGas{cfg.setup.gamma}},
                                                            params);
  while (t < cfg.t_end && step < cfg.max_steps) {
    double dt = 0.0;
    try {
      dt = stepper.step(y, cfg.t_end);
    } catch (const hullpoint::Error& e) {
      failure = e.what();  // y is still the last good state
      break;
    }
    progress.update(step, t, dt);
    // Interval outputs; a step that crosses several intervals writes once.
    if (next_snapshot > 0.0 && t >= next_snapshot && t < cfg.t_end) {
      write_snapshot();
      while (next_snapshot <= t) next_snapshot += cfg.snapshot_interval;
    }
    if (next_restart > 0.0 && t >= next_restart && t < cfg.t_end) {
      while (next_restart <= t) next_restart += cfg.restart_interval;
      write_restart(next_snapshot, next_restart);
    }
  }
  const bool stepped = failure.empty() && t >= cfg.t_end;
  progress.finish(step, t);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  // Final outputs at the time reached.
  if (step > first_step) {
    write_snapshot();
    write_restart(-1.0, -1.0);
  }
  auto profile = hullpoint::noh::make_profile(y.stress);
  const auto axes = hullpoint::noh::axis_names<Geometry>();
  noh_app::write_profile_csv(opt.out / "profile.csv", profile, exact, t, axes);
  const std::string title = cfg.title.empty() ? "Noh " + cfg.geometry_key : cfg.title;
  const auto plot = noh_app::plot_profile(HULLPOINT_NOH_PLOT_SCRIPT, opt.out / "profile.csv", opt.out / "profile.png",
                                          title, exact, t);
  if (!opt.quiet || !plot.written) std::fprintf(stderr, "%s: %s\n", app_name, plot.message.c_str());

  hullpoint::io::RunSummary run;
  run.app = app_name;
  hullpoint::io::describe_backend(space, run);
  run.geometry = Geometry::name;
  run.n_stress_points = y.stress.size();
  run.n_velocity_points = y.velocity.size();
  run.steps = step;
  run.t_final = t;
  run.wall_seconds = wall;
  auto summary = hullpoint::io::summary_common(run);
  summary["deck"] = cfg.deck;
  summary["problem"] = cfg.geometry_key;
  summary["symmetry_factor"] = exact.k;
  summary["spacing"] = cfg.setup.spacing;
  summary["extent"] = cfg.setup.extent;
  summary["t_end"] = cfg.t_end;
  const double threshold = hullpoint::noh::shock_threshold(exact);
  summary["shock_threshold"] = threshold;
  summary["shock_radius"] = hullpoint::noh::shock_radius(profile, exact);
  summary["shock_radius_exact"] = exact.shock_radius(t);
  nlohmann::json rays = nlohmann::json::object();
  for (const auto& ray : hullpoint::noh::shock_radius_rays(profile, threshold, 0.5 * cfg.setup.spacing, axes))
    rays[ray.name] = ray.radius;
  summary["shock_radius_rays"] = rays;
  const auto plateau = hullpoint::noh::plateau_density(profile, exact, t);
  summary["plateau_density_mean"] = plateau.mean;
  summary["plateau_density_exact"] = plateau.exact;
  const auto err = hullpoint::noh::density_errors(profile, exact, t);
  summary["density_L1"] = err.l1;
  summary["density_L2"] = err.l2;
  summary["density_Linf"] = err.linf;
  summary["total_energy_initial"] = energy_initial;
  summary["total_energy_final"] = hullpoint::noh::total_energy(y.stress, y.velocity);
  summary["total_mass"] = hullpoint::noh::total_mass(y.stress);
  summary["complete"] = stepped;
  if (!failure.empty()) summary["error"] = failure;
  hullpoint::io::write_summary(opt.out / "summary.json", summary);

  if (!failure.empty()) {
    std::fprintf(stderr, "%s: %s\n%s: stopped at t = %g of %g us; the last good state is in %s\n", app_name,
                 failure.c_str(), app_name, t, cfg.t_end, (opt.out / restart_name(step)).c_str());
    return exit_run_failed;
  }
  return 0;
}

}  // namespace

int main(int argc, char* argv[]) {
  // Arguments and the whole deck first: a bad one costs no Kokkos start.
  const Options opt = parse_arguments(argc, argv);
  noh_app::Config cfg;
  try {
    cfg = noh_app::read_config(opt.deck);
  } catch (const hullpoint::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return exit_bad_input;
  }
  Kokkos::ScopeGuard kokkos(argc, argv);
  try {
    fs::create_directories(opt.out);
    switch (cfg.geometry) {
      case noh_app::Geometry::cylindrical: return run<hullpoint::Planar2D>(cfg, opt);
      case noh_app::Geometry::spherical: return run<hullpoint::Cartesian3D>(cfg, opt);
      default: return run<hullpoint::Axisymmetric2D>(cfg, opt);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", app_name, e.what());
    return 1;
  }
}
