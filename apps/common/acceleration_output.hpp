#pragma once
// Deck key output.acceleration_parts: every snapshot's velocity points also
// get their acceleration by cause at the snapshot's state
// (DualHydroStepper::acceleration_parts): a_pressure, a_viscosity,
// a_hourglass, and a_deviator where the material has strength. Where the
// rates cannot be evaluated (the last good state of a failed run may be
// the one that failed) the snapshot is written without them, and says so.

#include "dual_run.hpp"

#include <hullpoint/core/error.hpp>
#include <hullpoint/kernels/dual_hydro_step.hpp>

#include <cstdio>
#include <string>

namespace hullpoint::app {

template <class Geometry, class Mem, class Stepper>
void add_acceleration_parts(const std::string& app, DualRunFiles<Geometry, Mem>& files, Stepper& stepper,
                            bool with_deviator) {
  files.add_to_snapshots([app, &stepper, with_deviator, parts = AccelerationParts<Geometry::dim, Mem>{}](
                             const DualHydroState<Geometry, Mem>& y, io::Snapshot& snap) mutable {
    const std::string at = "the snapshot of step " + std::to_string(y.steps);
    try {
      stepper.acceleration_parts(y, parts, at);
    } catch (const Error& e) {
      std::fprintf(stderr, "%s: no acceleration parts in %s: %s\n", app.c_str(), at.c_str(), e.what());
      return;
    }
    for (auto& set : snap.sets) {
      if (set.name() != "velocity_points") continue;
      set.vector("a_pressure", parts.pressure).vector("a_viscosity", parts.viscosity);
      set.vector("a_hourglass", parts.hourglass);
      if (with_deviator) set.vector("a_deviator", parts.deviator);
    }
  });
}

}  // namespace hullpoint::app
