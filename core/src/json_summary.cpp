#include <hullpoint/core/error.hpp>
#include <hullpoint/io/atomic_file.hpp>
#include <hullpoint/io/json_summary.hpp>

#ifndef HULLPOINT_VERSION_STRING
#error "core/CMakeLists.txt defines HULLPOINT_VERSION_STRING from the project version"
#endif

namespace hullpoint::io {

std::string library_version() { return HULLPOINT_VERSION_STRING; }

nlohmann::json summary_common(const RunSummary& s) {
  nlohmann::json j;
  j["app"] = s.app;
  j["version"] = library_version();
  j["backend"] = s.backend;
  j["threads"] = s.threads;
  j["geometry"] = s.geometry;
  j["n_stress_points"] = s.n_stress_points;
  j["n_velocity_points"] = s.n_velocity_points;
  j["steps"] = s.steps;
  j["t_final"] = s.t_final;
  j["wall_seconds"] = s.wall_seconds;
  return j;
}

const std::vector<std::string>& summary_required_keys() {
  static const std::vector<std::string> keys = {"app",   "version", "backend", "threads",  "geometry", "n_stress_points",
                                                "n_velocity_points", "steps", "t_final", "wall_seconds"};
  return keys;
}

void require_summary_fields(const nlohmann::json& summary, const std::string& what) {
  if (!summary.is_object()) throw Error(what + " is not a JSON object");
  for (const auto& key : summary_required_keys())
    if (!summary.contains(key)) throw Error(what + " lacks the required field \"" + key + "\"");
}

void write_summary(const std::filesystem::path& path, const nlohmann::json& summary) {
  require_summary_fields(summary, path.string());
  // dump() throws on invalid UTF-8; replace it rather than lose the summary.
  const std::string text = summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
  write_file_atomically(path, [&](std::ostream& out) { out << text << '\n'; });
}

}  // namespace hullpoint::io
