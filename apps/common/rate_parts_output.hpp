#pragma once
// Deck key output.rate_parts: every snapshot also holds the rates by cause
// at its state (DualHydroStepper::rate_parts): on the velocity points the
// acceleration a_pressure, a_viscosity, a_hourglass, on the stress points
// the heating de_pressure, de_viscosity, de_hourglass, and a_deviator,
// de_deviator where the material has strength. Where the rates cannot be
// evaluated (the last good state of a failed run may be the one that
// failed) the snapshot is written without them, and says so.

#include "dual_run.hpp"

#include <hullpoint/core/error.hpp>
#include <hullpoint/kernels/dual_hydro_step.hpp>

#include <cstdio>
#include <string>

namespace hullpoint::app {

template <class Geometry, class Mem, class Stepper>
void add_rate_parts(const std::string& app, DualRunFiles<Geometry, Mem>& files, Stepper& stepper,
                    bool with_deviator) {
  files.add_to_snapshots([app, &stepper, with_deviator, parts = RateParts<Geometry::dim, Mem>{}](
                             const DualHydroState<Geometry, Mem>& y, io::Snapshot& snap) mutable {
    const std::string at = "the snapshot of step " + std::to_string(y.steps);
    try {
      stepper.rate_parts(y, parts, at);
    } catch (const Error& e) {
      std::fprintf(stderr, "%s: no rate parts in %s: %s\n", app.c_str(), at.c_str(), e.what());
      return;
    }
    for (auto& set : snap.sets) {
      if (set.name() == "velocity_points") {
        set.vector("a_pressure", parts.a_pressure).vector("a_viscosity", parts.a_viscosity);
        set.vector("a_hourglass", parts.a_hourglass);
        if (with_deviator) set.vector("a_deviator", parts.a_deviator);
      } else if (set.name() == "stress_points") {
        set.scalar("de_pressure", parts.de_pressure).scalar("de_viscosity", parts.de_viscosity);
        set.scalar("de_hourglass", parts.de_hourglass);
        if (with_deviator) set.scalar("de_deviator", parts.de_deviator);
      }
    }
  });
}

}  // namespace hullpoint::app
