#include "taylor_output.hpp"

#include <hullpoint/core/particle_flags.hpp>
#include <hullpoint/io/atomic_file.hpp>

#include <cmath>
#include <vector>

namespace taylor_app {

using hullpoint::app::exact_text;

void write_outline_csv(const std::filesystem::path& path, const hullpoint::taylor::Outline& o) {
  const bool three_d = o.dim == 3;
  hullpoint::io::write_file_atomically(path, [&](std::ostream& out) {
    out << "set,r,z,eps_p,density,pressure,temperature,wall,free_surface" << (three_d ? ",x,y" : "") << '\n';
    for (std::size_t i = 0; i < o.n_stress(); ++i) {
      out << "stress," << exact_text(o.radius(i)) << ',' << exact_text(o.z(i)) << ',' << exact_text(o.eps_p[i])
          << ',' << exact_text(o.rho[i]) << ',' << exact_text(o.pressure[i]) << ',' << exact_text(o.temperature[i])
          << ',' << (o.on_wall(i) ? 1 : 0) << ',' << ((o.flags[i] & hullpoint::flags::free_surface) ? 1 : 0);
      if (three_d) out << ',' << exact_text(o.stress_x[3 * i]) << ',' << exact_text(o.stress_x[3 * i + 1]);
      out << '\n';
    }
    for (std::size_t i = 0; i < o.n_velocity(); ++i) {
      out << "velocity," << exact_text(o.velocity_radius(i)) << ',' << exact_text(o.velocity_z(i)) << ",,,,,,";
      if (three_d) out << ',' << exact_text(o.velocity_x[3 * i]) << ',' << exact_text(o.velocity_x[3 * i + 1]);
      out << '\n';
    }
  });
}

hullpoint::app::PlotOutcome plot_outline(const std::filesystem::path& script, const std::filesystem::path& csv,
                                         const std::filesystem::path& png, const OutlinePlot& p) {
  std::vector<std::string> args = {"--outline",      csv.string(),
                                   "--out",          png.string(),
                                   "--title",        p.title,
                                   "--time",         exact_text(p.t),
                                   "--radius",       exact_text(p.radius),
                                   "--length",       exact_text(p.length),
                                   "--final-length", exact_text(p.final_length),
                                   "--footprint",    exact_text(p.footprint)};
  if (p.measured_length) args.insert(args.end(), {"--measured-length", exact_text(*p.measured_length)});
  if (p.measured_footprint) args.insert(args.end(), {"--measured-footprint", exact_text(*p.measured_footprint)});
  return hullpoint::app::run_plot_script(script, png, args);
}

}  // namespace taylor_app
