// hullpoint-noh --deck FILE [--out DIR] [--restart FILE] [--quiet]
//
// The Noh implosion on the dual particle lattice (METHOD.md 8.2). Reads and
// checks the whole deck before writing anything, builds the initial state
// (or reads a restart), writes snapshots (DIR/snapshot_*.h5 + .xmf and the
// series DIR/snapshot.xmf), restart files (DIR/restart_*.hprst),
// DIR/profile.csv, DIR/profile.png and DIR/summary.json. A fresh run (no
// --restart) first removes all of these that an earlier run left in DIR.
//
// The step is the library's DualHydroStepper (neighbors refreshed from the
// previous lists, the rates of METHOD 6.6, the predictor-corrector G13);
// everything it carries between steps is in the restart file, so a
// restarted run repeats the original bit for bit.
// --help prints the options, --kokkos-help Kokkos's; both exit with 0.
// Exit status: 0 done; 2 bad arguments or deck (the message names the key),
// or a --restart file that is unreadable or was written for another app or
// deck (nothing is written);
// 4 the run failed mid-way (the message names the step, the particle and
// the quantity; the last good state is written as snapshot and restart), or
// before step 1 in the first neighbour selection (a candidate overflow from
// [neighbors] initial_radius; only summary.json is written, see
// apps/common/initial_neighbors.hpp).

#include "noh_config.hpp"
#include "noh_output.hpp"

#include "rate_parts_output.hpp"
#include "app_main.hpp"
#include "dual_run.hpp"
#include "hydro_deck.hpp"
#include "initial_neighbors.hpp"
#include "restart_setup.hpp"

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/geometry.hpp>
#include <hullpoint/io/progress.hpp>
#include <hullpoint/kernels/dual_hydro_step.hpp>
#include <hullpoint/kernels/materials/ideal_gas.hpp>
#include <hullpoint/kernels/problems/dual_totals.hpp>
#include <hullpoint/kernels/problems/noh_metrics.hpp>
#include <hullpoint/kernels/problems/noh_setup.hpp>

#include <Kokkos_Core.hpp>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#ifndef HULLPOINT_NOH_PLOT_SCRIPT
#define HULLPOINT_NOH_PLOT_SCRIPT "plot_profile.py"
#endif

namespace fs = std::filesystem;

namespace {

constexpr const char* app_name = "hullpoint-noh";

// The deck values a restart must agree with.
std::vector<hullpoint::app::SetupValue> setup_values(const noh_app::Config& c) {
  return {{"spacing", "mesh.spacing", c.setup.spacing},
          {"extent", "mesh.extent", c.setup.extent},
          {"gamma", "gas.gamma", c.setup.gamma},
          {"rho0", "gas.rho0", c.setup.rho0},
          {"inflow_speed", "gas.inflow_speed", c.setup.inflow_speed}};
}

template <class Geometry>
int run(const noh_app::Config& cfg, const hullpoint::app::AppOptions& opt) {
  using Space = Kokkos::DefaultExecutionSpace;
  const Space space;
  const auto exact = cfg.exact();

  using Mem = Space::memory_space;
  using Gas = hullpoint::Material<hullpoint::IdealGas>;
  const auto params = hullpoint::app::hydro_params(cfg.hydro, hullpoint::app::every_symmetry_plane<Geometry>());
  const auto setup = setup_values(cfg);
  hullpoint::DualHydroState<Geometry, Mem> y;
  const double& t = y.t;
  double energy_initial = 0.0;
  const auto put_extra = [&](hullpoint::io::RestartData& r) {
    hullpoint::app::put_setup(r, setup);
    r.put_scalar("energy_initial", energy_initial);
  };
  hullpoint::app::DualRunFiles<Geometry, Mem> files(
      app_name, opt.out, hullpoint::app::OutputSchedule(cfg.snapshot_interval, cfg.restart_interval), put_extra);
  if (opt.restart) {
    const auto read_extra = [&](const hullpoint::io::RestartData& r) { energy_initial = r.scalar("energy_initial"); };
    if (!files.resume_checked(*opt.restart, y, setup, cfg.deck, read_extra)) return hullpoint::app::exit_bad_input;
  } else {
    auto init = hullpoint::noh::initial_state<Geometry>(space, cfg.setup);
    y.stress = init.stress;
    y.velocity = init.velocity;
    energy_initial = hullpoint::total_energy(y.stress, y.velocity);
    files.clear_earlier_run({"summary.json", "profile.csv", "profile.png"}, opt.quiet);
    const auto failure = hullpoint::app::initial_neighbors(space, y, params, cfg.setup.spacing);
    if (!failure.empty()) return hullpoint::app::initial_failure(app_name, space, y, cfg.deck, failure, opt.out);
    // The growth cap turns a deck's dt_initial into the first step's bound.
    if (cfg.dt_initial > 0.0) y.dt_last = cfg.dt_initial / cfg.hydro.growth_cap;
  }

  hullpoint::DualHydroStepper<Geometry, Gas, Space> stepper(space, y, Gas{hullpoint::IdealGas{cfg.setup.gamma}},
                                                            params);
  if (cfg.rate_parts) hullpoint::app::add_rate_parts(app_name, files, stepper, false);  // a gas: no deviator
  const auto wall_start = std::chrono::steady_clock::now();
  if (!opt.restart) files.begin(y);
  const std::int64_t first_step = y.steps;
  hullpoint::io::Progress progress(t, cfg.t_end, opt.quiet);
  const std::string failure = hullpoint::app::run_steps(stepper, y, cfg.t_end, cfg.max_steps, files, progress,
                                                        [](const auto&) { return false; });
  const bool stepped = failure.empty() && t >= cfg.t_end;
  progress.finish(y.steps, t);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  // Final outputs at the time reached.
  if (y.steps > first_step) files.finish(y);
  auto profile = hullpoint::noh::make_profile(y.stress);
  const auto axes = hullpoint::noh::axis_names<Geometry>();
  noh_app::write_profile_csv(opt.out / "profile.csv", profile, exact, t, axes);
  const std::string title = cfg.title.empty() ? "Noh " + cfg.geometry_key : cfg.title;
  const auto plot = noh_app::plot_profile(HULLPOINT_NOH_PLOT_SCRIPT, opt.out / "profile.csv", opt.out / "profile.png",
                                          title, exact, t);
  if (!opt.quiet || !plot.written) std::fprintf(stderr, "%s: %s\n", app_name, plot.message.c_str());

  auto summary = hullpoint::io::summary_common(hullpoint::app::run_summary(app_name, space, y, wall));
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
  summary["total_energy_final"] = hullpoint::total_energy(y.stress, y.velocity);
  summary["total_mass"] = hullpoint::total_mass(y.stress);
  summary["complete"] = stepped;
  if (!failure.empty()) summary["error"] = failure;
  hullpoint::io::write_summary(opt.out / "summary.json", summary);

  return hullpoint::app::run_status(app_name, failure, y.t, cfg.t_end, files.restart_path(y.steps));
}

}  // namespace

int main(int argc, char* argv[]) {
  const auto read = [](const fs::path& deck) { return noh_app::read_config(deck); };
  const auto dispatch = [](const noh_app::Config& cfg, const hullpoint::app::AppOptions& opt) {
    switch (cfg.geometry) {
      case noh_app::Geometry::cylindrical: return run<hullpoint::Planar2D>(cfg, opt);
      case noh_app::Geometry::spherical: return run<hullpoint::Cartesian3D>(cfg, opt);
      default: return run<hullpoint::Axisymmetric2D>(cfg, opt);
    }
  };
  return hullpoint::app::app_main(app_name, "noh-out", argc, argv, read, dispatch);
}
