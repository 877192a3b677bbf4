#include "noh_output.hpp"

#include <hullpoint/core/error.hpp>
#include <hullpoint/io/atomic_file.hpp>

namespace noh_app {

using hullpoint::app::exact_text;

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

hullpoint::app::PlotOutcome plot_profile(const std::filesystem::path& script, const std::filesystem::path& csv,
                                         const std::filesystem::path& png, const std::string& title,
                                         const hullpoint::noh::Exact& exact, double t,
                                         const std::filesystem::path& python) {
  return hullpoint::app::run_plot_script(script, png,
                                         {"--profile", csv.string(), "--out", png.string(), "--title", title, "--k",
                                          std::to_string(exact.k), "--gamma", exact_text(exact.gamma), "--rho0",
                                          exact_text(exact.rho0), "--u0", exact_text(exact.u0), "--time",
                                          exact_text(t)},
                                         python);
}

}  // namespace noh_app
