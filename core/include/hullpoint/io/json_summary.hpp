#pragma once
// summary.json: the machine-readable result of a run (DESIGN.md, "Programs
// and their machine-readable outputs"). Every app writes the common fields
// below plus its problem's figures; other checks read them, so names stay.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace hullpoint::io {

// hullpoint's version, "major.minor.patch".
std::string library_version();

// The fields every summary.json holds.
struct RunSummary {
  std::string app;        // "hullpoint-noh"
  std::string backend;    // execution space name, e.g. "OpenMP"
  int threads = 1;        // its concurrency
  std::string geometry;   // Geometry::name
  std::int64_t n_stress_points = 0;
  std::int64_t n_velocity_points = 0;
  std::int64_t steps = 0;
  double t_final = 0.0;       // us
  double wall_seconds = 0.0;  // of the time loop
};

// backend and threads from an execution space instance.
template <class ExecSpace>
void describe_backend(const ExecSpace& space, RunSummary& summary) {
  summary.backend = ExecSpace::name();
  summary.threads = static_cast<int>(space.concurrency());
}

// The common fields as JSON, with "version" = library_version().
nlohmann::json summary_common(const RunSummary& summary);

// Keys DESIGN.md requires: app, version, backend, threads, geometry,
// n_stress_points, n_velocity_points, steps, t_final, wall_seconds.
const std::vector<std::string>& summary_required_keys();

// Throws hullpoint::Error naming the first required key that is missing.
void require_summary_fields(const nlohmann::json& summary, const std::string& what = "summary");

// Checks the required keys, then writes the JSON (indent 2) atomically.
// Non-finite numbers become null, as JSON has no NaN or infinity.
void write_summary(const std::filesystem::path& path, const nlohmann::json& summary);

}  // namespace hullpoint::io
