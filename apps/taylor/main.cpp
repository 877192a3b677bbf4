// hullpoint-taylor --deck FILE [--out DIR] [--restart FILE] [--quiet]
//
// The Taylor anvil (METHOD.md 8.3): a copper rod hits a rigid frictionless
// wall (the symmetry plane z = 0) and runs until its kinetic energy is below
// time.rest_fraction of the initial value, or t_max. Reads and checks the
// whole deck before writing anything, builds the initial state (or reads a
// restart), writes snapshots (DIR/snapshot_*.h5 + .xmf and the series
// DIR/snapshot.xmf), restart files (DIR/restart_*.hprst), DIR/outline.csv,
// DIR/outline.png and DIR/summary.json. A fresh run (no --restart) first
// removes all of these that an earlier run left in DIR.
//
// The step is the library's DualHydroStepper with a Mie-Grueneisen solid
// under J2 plasticity with Johnson-Cook flow stress; everything it carries
// between steps is in the restart file, so a restarted run repeats the
// original bit for bit.
// --help prints the options, --kokkos-help Kokkos's; both exit with 0.
// Exit status: 0 done; 2 bad arguments or deck (the message names the key),
// or a --restart file that is unreadable or was written for another app or
// deck (nothing is written);
// 4 the run failed mid-way (the message names the step, the particle and
// the quantity; the last good state is written as snapshot and restart), or
// before step 1 in the first neighbour selection (a candidate overflow from
// [neighbors] initial_radius; only summary.json is written, see
// apps/common/initial_neighbors.hpp).

#include "taylor_config.hpp"
#include "taylor_output.hpp"

#include "rate_parts_output.hpp"
#include "app_main.hpp"
#include "dual_run.hpp"
#include "initial_neighbors.hpp"
#include "restart_setup.hpp"

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/geometry.hpp>
#include <hullpoint/io/progress.hpp>
#include <hullpoint/kernels/dual_hydro_step.hpp>
#include <hullpoint/kernels/dual_neighbors.hpp>
#include <hullpoint/kernels/materials/j2_plasticity.hpp>
#include <hullpoint/kernels/materials/johnson_cook.hpp>
#include <hullpoint/kernels/materials/mie_gruneisen.hpp>
#include <hullpoint/kernels/problems/dual_totals.hpp>
#include <hullpoint/kernels/problems/taylor_metrics.hpp>
#include <hullpoint/kernels/problems/taylor_setup.hpp>

#include <Kokkos_Core.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#ifndef HULLPOINT_TAYLOR_PLOT_SCRIPT
#define HULLPOINT_TAYLOR_PLOT_SCRIPT "plot_outline.py"
#endif

namespace fs = std::filesystem;

namespace {

constexpr const char* app_name = "hullpoint-taylor";

using Solid = hullpoint::Material<hullpoint::MieGruneisen, hullpoint::J2Plasticity<hullpoint::JohnsonCook>>;

Solid material(const taylor_app::Config& c) {
  const auto mapping = c.return_mapping == "explicit_yield" ? hullpoint::ReturnMapping::explicit_yield
                                                            : hullpoint::ReturnMapping::implicit;
  return Solid{c.eos, hullpoint::J2Plasticity<hullpoint::JohnsonCook>{c.shear_modulus, c.flow, c.c_p, c.chi, mapping}};
}

// The deck values a restart must agree with (code units).
std::vector<hullpoint::app::SetupValue> setup_values(const taylor_app::Config& c) {
  return {{"radius", "rod.radius_cm", c.setup.radius},
          {"length", "rod.length_cm", c.setup.length},
          {"impact_speed", "rod.impact_speed_m_s", c.setup.impact_speed},
          {"spacing", "mesh.spacing_cm", c.setup.spacing},
          {"rho0", "eos.rho0_g_cm3", c.eos.rho0},
          {"T_room", "strength.room_temperature_K", c.setup.T_room}};
}

template <class Geometry>
int run(const taylor_app::Config& cfg, const hullpoint::app::AppOptions& opt) {
  using Space = Kokkos::DefaultExecutionSpace;
  using Mem = Space::memory_space;
  const Space space;
  const auto params = hullpoint::app::hydro_params(cfg.hydro, hullpoint::app::every_symmetry_plane<Geometry>());
  const auto setup = setup_values(cfg);

  hullpoint::DualHydroState<Geometry, Mem> y;
  double kinetic_initial = 0.0;
  const auto put_extra = [&](hullpoint::io::RestartData& r) {
    hullpoint::app::put_setup(r, setup);
    r.put_scalar("kinetic_energy_initial", kinetic_initial);
  };
  hullpoint::app::DualRunFiles<Geometry, Mem> files(
      app_name, opt.out, hullpoint::app::OutputSchedule(cfg.snapshot_interval, cfg.restart_interval), put_extra);
  if (opt.restart) {
    const auto read_extra = [&](const hullpoint::io::RestartData& r) { kinetic_initial = r.scalar("kinetic_energy_initial"); };
    if (!files.resume_checked(*opt.restart, y, setup, cfg.deck, read_extra)) return hullpoint::app::exit_bad_input;
  } else {
    auto init = hullpoint::taylor::initial_state<Geometry>(space, cfg.setup, cfg.eos);
    y.stress = init.stress;
    y.velocity = init.velocity;
    kinetic_initial = hullpoint::kinetic_energy(y.velocity);
    files.clear_earlier_run({"summary.json", "outline.csv", "outline.png"}, opt.quiet);
    const auto failure = hullpoint::app::initial_neighbors(space, y, params, cfg.setup.spacing);
    if (!failure.empty()) return hullpoint::app::initial_failure(app_name, space, y, cfg.deck, failure, opt.out);
    // The growth cap turns a deck's dt_initial into the first step's bound.
    if (cfg.dt_initial > 0.0) y.dt_last = cfg.dt_initial / cfg.hydro.growth_cap;
  }
  const double mass_initial = hullpoint::sum_of(y.stress.mass);

  hullpoint::DualHydroStepper<Geometry, Solid, Space> stepper(space, y, material(cfg), params);
  if (cfg.rate_parts) hullpoint::app::add_rate_parts(app_name, files, stepper, true);
  const auto wall_start = std::chrono::steady_clock::now();
  if (!opt.restart) files.begin(y);
  const std::int64_t first_step = y.steps;
  hullpoint::io::Progress progress(y.t, cfg.t_max, opt.quiet);
  double kinetic = hullpoint::kinetic_energy(y.velocity);
  const auto at_rest = [&](const hullpoint::DualHydroState<Geometry, Mem>& s) {
    kinetic = hullpoint::kinetic_energy(s.velocity);
    return kinetic < cfg.rest_fraction * kinetic_initial;
  };
  const std::string failure = hullpoint::app::run_steps(stepper, y, cfg.t_max, cfg.max_steps, files, progress, at_rest);
  const bool rest = failure.empty() && kinetic < cfg.rest_fraction * kinetic_initial;
  progress.finish(y.steps, y.t);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  // Final outputs at the time reached.
  if (y.steps > first_step) files.finish(y);
  const auto outline = hullpoint::taylor::make_outline(y.stress, y.velocity);
  const double length = hullpoint::taylor::rod_length(outline);
  const double footprint = hullpoint::taylor::footprint_radius(outline);
  taylor_app::write_outline_csv(opt.out / "outline.csv", outline);
  taylor_app::OutlinePlot plot;
  plot.title = cfg.title.empty() ? "Taylor anvil " + cfg.geometry_key : cfg.title;
  plot.t = y.t;
  plot.radius = cfg.setup.radius;
  plot.length = cfg.setup.length;
  plot.final_length = length;
  plot.footprint = footprint;
  plot.measured_length = cfg.measured_length;
  plot.measured_footprint = cfg.measured_footprint;
  const auto png =
      taylor_app::plot_outline(HULLPOINT_TAYLOR_PLOT_SCRIPT, opt.out / "outline.csv", opt.out / "outline.png", plot);
  if (!opt.quiet || !png.written) std::fprintf(stderr, "%s: %s\n", app_name, png.message.c_str());

  auto summary = hullpoint::io::summary_common(hullpoint::app::run_summary(app_name, space, y, wall));
  const auto lattice = hullpoint::taylor::lattice(cfg.setup);
  summary["deck"] = cfg.deck;
  summary["problem"] = cfg.geometry_key;
  summary["impact_speed_m_s"] = cfg.setup.impact_speed / taylor_app::units::m_s;
  summary["initial_length_cm"] = cfg.setup.length;
  summary["initial_radius_cm"] = cfg.setup.radius;
  summary["spacing_cm"] = cfg.setup.spacing;
  summary["lattice_cells"] = {{"radial", lattice.n_r}, {"axial", lattice.n_z}};
  summary["final_length_cm"] = length;
  summary["footprint_radius_cm"] = footprint;
  summary["t_final_us"] = y.t;
  summary["t_max_us"] = cfg.t_max;
  summary["at_rest"] = rest;
  summary["rest_fraction"] = cfg.rest_fraction;
  summary["kinetic_energy_initial"] = kinetic_initial;
  summary["kinetic_energy_final"] = kinetic;
  summary["kinetic_energy_fraction"] = kinetic_initial > 0.0 ? kinetic / kinetic_initial : 0.0;
  summary["internal_energy_final"] = hullpoint::internal_energy(y.stress);
  summary["axial_momentum_final"] = hullpoint::axial_momentum(y.velocity);
  summary["max_plastic_strain"] = hullpoint::taylor::max_plastic_strain(outline);
  summary["total_mass"] = hullpoint::sum_of(y.stress.mass);
  summary["total_mass_initial"] = mass_initial;
  if (cfg.measured_length) {
    summary["final_length_measured_cm"] = *cfg.measured_length;
    summary["final_length_error"] = length / *cfg.measured_length - 1.0;
  }
  if (cfg.measured_footprint) {
    summary["footprint_radius_measured_cm"] = *cfg.measured_footprint;
    summary["footprint_radius_error"] = footprint / *cfg.measured_footprint - 1.0;
  }
  summary["complete"] = failure.empty() && (rest || y.t >= cfg.t_max);
  if (!failure.empty()) summary["error"] = failure;
  hullpoint::io::write_summary(opt.out / "summary.json", summary);

  return hullpoint::app::run_status(app_name, failure, y.t, cfg.t_max, files.restart_path(y.steps));
}

}  // namespace

int main(int argc, char* argv[]) {
  const auto read = [](const fs::path& deck) { return taylor_app::read_config(deck); };
  const auto dispatch = [](const taylor_app::Config& cfg, const hullpoint::app::AppOptions& opt) {
    if (cfg.geometry == taylor_app::Geometry::cartesian3d) return run<hullpoint::Cartesian3D>(cfg, opt);
    return run<hullpoint::Axisymmetric2D>(cfg, opt);
  };
  return hullpoint::app::app_main(app_name, "taylor-out", argc, argv, read, dispatch);
}
