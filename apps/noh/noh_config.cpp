#include "noh_config.hpp"

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/geometry.hpp>

#include <cmath>
#include <cstdio>

namespace noh_app {

using hullpoint::io::Deck;

const std::vector<std::string>& deck_keys() {
  static const std::vector<std::string> keys = hullpoint::app::with_hydro_deck_keys(
      {"problem.geometry", "problem.title", "mesh.spacing", "mesh.extent", "gas.gamma", "gas.rho0",
       "gas.inflow_speed", "time.t_end", "time.dt_initial", "time.max_steps",
       "time.dt_floor", "output.snapshot_interval",
       "output.restart_interval", "output.rate_parts"});
  return keys;
}

int symmetry_factor(Geometry g) {
  switch (g) {
    case Geometry::cylindrical: return hullpoint::noh::symmetry_factor<hullpoint::Planar2D>();
    case Geometry::spherical: return hullpoint::noh::symmetry_factor<hullpoint::Cartesian3D>();
    default: return hullpoint::noh::symmetry_factor<hullpoint::Axisymmetric2D>();
  }
}

const char* geometry_tag_name(Geometry g) {
  switch (g) {
    case Geometry::cylindrical: return hullpoint::Planar2D::name;
    case Geometry::spherical: return hullpoint::Cartesian3D::name;
    default: return hullpoint::Axisymmetric2D::name;
  }
}

hullpoint::noh::Exact Config::exact() const {
  return {symmetry_factor(geometry), setup.gamma, setup.rho0, setup.inflow_speed};
}

Config read_config(const Deck& deck) {
  namespace io = hullpoint::io;
  deck.reject_unknown(deck_keys());  // first, so a misspelt key is named as such
  Config c;
  c.deck = deck.name();
  c.title = deck.string("problem.title", "");
  c.geometry_key = io::require_one_of(deck, "problem.geometry", {"rz", "cylindrical", "spherical"});
  c.geometry = c.geometry_key == "cylindrical" ? Geometry::cylindrical
               : c.geometry_key == "spherical" ? Geometry::spherical
                                               : Geometry::rz;

  c.setup.spacing = io::require_positive(deck, "mesh.spacing");
  c.setup.extent = io::require_positive(deck, "mesh.extent");
  const double cells = c.setup.extent / c.setup.spacing;
  if (std::abs(cells - std::round(cells)) > 1e-9 * cells || std::round(cells) < 2)
    deck.fail("mesh.extent", "must be a whole number (at least 2) of " + deck.describe("mesh.spacing"));
  hullpoint::app::require_lattice_fits(deck, "mesh.spacing", [&] {
    return c.geometry == Geometry::spherical ? hullpoint::noh::stress_point_count<hullpoint::Cartesian3D>(c.setup)
                                             : hullpoint::noh::stress_point_count<hullpoint::Planar2D>(c.setup);
  });

  c.setup.gamma = io::require_greater(deck, "gas.gamma", 1.0);
  c.setup.rho0 = io::require_positive(deck, "gas.rho0");
  c.setup.inflow_speed = io::require_positive(deck, "gas.inflow_speed");

  c.hydro = hullpoint::app::read_hydro_deck(deck, c.hydro);
  c.t_end = io::require_positive(deck, "time.t_end");
  c.dt_initial = io::require_positive(deck, "time.dt_initial", 0.0);
  c.max_steps = io::require_positive_integer(deck, "time.max_steps", c.max_steps);
  c.hydro.dt_floor = io::require_positive(deck, "time.dt_floor", c.hydro.dt_floor);
  if (c.dt_initial > 0.0 && c.dt_initial < c.hydro.dt_floor) {  // the first step would stop the run
    char floor[32];
    std::snprintf(floor, sizeof floor, "%g", c.hydro.dt_floor);
    deck.fail("time.dt_initial", "must be >= the time-step floor " + Deck::describe_key("time.dt_floor") + " = " +
                                 floor + (deck.has("time.dt_floor") ? "" : " (default)"));
  }

  c.snapshot_interval = io::require_nonnegative(deck, "output.snapshot_interval");
  c.restart_interval = io::require_nonnegative(deck, "output.restart_interval");
  c.rate_parts = deck.boolean("output.rate_parts", false);
  return c;
}

Config read_config(const std::filesystem::path& deck_path) { return read_config(Deck::from_file(deck_path)); }

}  // namespace noh_app
