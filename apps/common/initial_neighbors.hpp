#pragma once
// The first neighbour selection of a fresh run as a run failure rather than
// an exception: a [neighbors] initial_radius whose circle holds more
// candidates than the hull selection's fixed capacity overflows it (the
// message names the particle and "overflow"), and the run stops before
// step 1. No state with neighbours exists yet, so there is no snapshot or
// restart to leave: summary.json ("complete": false, "error") is the only
// file, and the exit status is exit_run_failed.

#include "app_options.hpp"
#include "dual_run.hpp"

#include <hullpoint/core/error.hpp>
#include <hullpoint/io/json_summary.hpp>
#include <hullpoint/kernels/dual_hydro.hpp>
#include <hullpoint/kernels/dual_neighbors.hpp>

#include <cstdio>
#include <filesystem>
#include <string>

namespace hullpoint::app {

// initialize_dual_neighbors; returns its failure (empty when none).
template <class ExecSpace, class Geometry, class Mem>
std::string initial_neighbors(const ExecSpace& space, DualHydroState<Geometry, Mem>& y, const DualHydroParams& params,
                              double spacing) {
  try {
    initialize_dual_neighbors(space, y, params, spacing);
  } catch (const Error& e) {
    const std::string& what = e.message();
    char radius[32];
    std::snprintf(radius, sizeof radius, "%g", params.initial_radius_factor);
    const bool overflow = what.find("overflow") != std::string::npos;
    return "initial neighbors (before step 1, [neighbors] initial_radius = " + std::string(radius) +
           " spacings): " + what +
           (overflow ? " (more candidates than the hull selection holds: lower [neighbors] initial_radius)" : "");
  }
  return {};
}

// Writes DIR/summary.json of a run that stopped before step 1, prints the
// failure and returns exit_run_failed.
template <class ExecSpace, class Geometry, class Mem>
int initial_failure(const std::string& app, const ExecSpace& space, const DualHydroState<Geometry, Mem>& y,
                    const std::string& deck, const std::string& failure, const std::filesystem::path& out) {
  auto summary = io::summary_common(run_summary(app, space, y, 0.0));
  summary["deck"] = deck;
  summary["complete"] = false;
  summary["error"] = failure;
  io::write_summary(out / "summary.json", summary);
  std::fprintf(stderr, "%s: %s\n%s: stopped before step 1; no snapshot or restart file was written\n", app.c_str(),
               failure.c_str(), app.c_str());
  return exit_run_failed;
}

}  // namespace hullpoint::app
