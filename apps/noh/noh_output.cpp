#include "noh_output.hpp"

#include <hullpoint/core/error.hpp>
#include <hullpoint/io/atomic_file.hpp>

#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace noh_app {

namespace {

std::string exact_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Runs argv[0] with argv (no shell, so paths need no quoting); returns the
// exit status, or -1 when it could not start. quiet sends its output to
// /dev/null.
int run(const std::vector<std::string>& args, bool quiet) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  }
  pid_t pid;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

void write_profile_csv(const std::filesystem::path& path, const hullpoint::noh::Profile& profile,
                       const hullpoint::noh::Exact& exact, double t, const std::vector<std::string>& axes) {
  if (static_cast<int>(axes.size()) != profile.dim)
    throw hullpoint::Error("profile " + path.string() + ": " + std::to_string(axes.size()) + " axis names for dim " +
                           std::to_string(profile.dim));
  hullpoint::io::write_file_atomically(path, [&](std::ostream& out) {
    out << "radius,density,pressure,energy,velocity,density_exact,pressure_exact,energy_exact,velocity_exact";
    for (const auto& a : axes) out << ',' << a;
    out << '\n';
    for (std::size_t i = 0; i < profile.size(); ++i) {
      const double R = profile.radius[i];
      out << exact_text(R) << ',' << exact_text(profile.density[i]) << ',' << exact_text(profile.pressure[i]) << ','
          << exact_text(profile.energy[i]) << ',' << exact_text(profile.velocity[i]) << ','
          << exact_text(exact.density(R, t)) << ',' << exact_text(exact.pressure(R, t)) << ','
          << exact_text(exact.energy(R, t)) << ',' << exact_text(exact.velocity(R, t));
      for (int a = 0; a < profile.dim; ++a) out << ',' << exact_text(profile.x[i * profile.dim + a]);
      out << '\n';
    }
  });
}

PlotOutcome plot_profile(const std::filesystem::path& script, const std::filesystem::path& csv,
                         const std::filesystem::path& png, const std::string& title,
                         const hullpoint::noh::Exact& exact, double t, const std::filesystem::path& python) {
  PlotOutcome out;
  if (::access(python.c_str(), X_OK) != 0) {
    out.message = png.string() + " not written: " + python.string() + " not found";
    return out;
  }
  if (run({python.string(), "-c", "import matplotlib"}, true) != 0) {
    out.message = png.string() + " not written: " + python.string() + " has no matplotlib";
    return out;
  }
  if (!std::filesystem::exists(script)) {
    out.message = png.string() + " not written: plot script " + script.string() + " not found";
    return out;
  }
  const int rc = run({python.string(), script.string(), "--profile", csv.string(), "--out", png.string(), "--title",
                      title, "--k", std::to_string(exact.k), "--gamma", exact_text(exact.gamma), "--rho0",
                      exact_text(exact.rho0), "--u0", exact_text(exact.u0), "--time", exact_text(t)},
                     false);
  if (rc != 0) {
    out.message = png.string() + " not written: " + script.string() + " exited with status " + std::to_string(rc);
    return out;
  }
  out.written = true;
  out.message = "wrote " + png.string();
  return out;
}

}  // namespace noh_app
