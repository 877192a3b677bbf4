#pragma once
// hullpoint-noh's profile outputs: profile.csv (one row per stress point:
// radius, density, pressure, energy, radial velocity, the exact values at the
// same radius, and the coordinates) and profile.png drawn from it by
// plot_profile.py when /usr/bin/python3 with matplotlib is there.

#include <hullpoint/kernels/problems/noh_exact.hpp>
#include <hullpoint/kernels/problems/noh_metrics.hpp>

#include "plot_script.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace noh_app {

// Writes the CSV atomically; `axes` names the coordinate columns ("r", "z").
void write_profile_csv(const std::filesystem::path& path, const hullpoint::noh::Profile& profile,
                       const hullpoint::noh::Exact& exact, double t, const std::vector<std::string>& axes);

// Runs `python script --profile CSV --out PNG --title TITLE --k K --gamma G
// --rho0 R --u0 U --time T`; says so and writes nothing when the
// interpreter or matplotlib is missing, or when the script fails.
hullpoint::app::PlotOutcome plot_profile(const std::filesystem::path& script, const std::filesystem::path& csv,
                         const std::filesystem::path& png, const std::string& title,
                         const hullpoint::noh::Exact& exact, double t,
                         const std::filesystem::path& python = "/usr/bin/python3");

}  // namespace noh_app
