#pragma once
// hullpoint-taylor's shape outputs: outline.csv (one row per point, stress
// and velocity: set, r, z, then the stress points' plastic strain, density,
// pressure, temperature and boundary flags; x, y in 3D) and outline.png
// drawn from it by plot_outline.py (particles in the r-z plane, the initial
// rod, the measured final length and footprint radius when known).

#include <hullpoint/kernels/problems/taylor_metrics.hpp>
#include <hullpoint/kernels/problems/taylor_setup.hpp>

#include "plot_script.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace taylor_app {

void write_outline_csv(const std::filesystem::path& path, const hullpoint::taylor::Outline& outline);

struct OutlinePlot {
  std::string title;
  double t = 0.0;  // us
  double radius = 0.0, length = 0.0;  // initial rod, cm
  double final_length = 0.0, footprint = 0.0;  // computed, cm
  std::optional<double> measured_length, measured_footprint;  // cm
};

// Runs `python plot_outline.py --outline CSV --out PNG ...`; writes nothing
// and says why when python, matplotlib or the script is missing or fails.
hullpoint::app::PlotOutcome plot_outline(const std::filesystem::path& script, const std::filesystem::path& csv,
                                         const std::filesystem::path& png, const OutlinePlot& plot);

}  // namespace taylor_app
