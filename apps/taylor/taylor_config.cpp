#include "taylor_config.hpp"

#include <hullpoint/core/error.hpp>

#include <cmath>
#include <cstdio>

namespace taylor_app {

using hullpoint::io::Deck;

const std::vector<std::string>& deck_keys() {
  static const std::vector<std::string> keys = hullpoint::app::with_hydro_deck_keys({
        "problem.geometry", "problem.title",
        "rod.radius_cm", "rod.length_cm", "rod.impact_speed_m_s",
        "mesh.spacing_cm",
        "eos.rho0_g_cm3", "eos.c0_m_s", "eos.s", "eos.gamma0",
        "strength.shear_modulus_GPa", "strength.A_MPa", "strength.B_MPa", "strength.n", "strength.C",
        "strength.m", "strength.reference_strain_rate_per_s", "strength.room_temperature_K",
        "strength.melt_temperature_K", "strength.specific_heat_J_kg_K", "strength.taylor_quinney",
        "strength.return_mapping",
        "time.t_max_us", "time.rest_fraction", "time.dt_initial_us", "time.max_steps", "time.dt_floor_us",
        "output.snapshot_interval_us", "output.restart_interval_us", "output.rate_parts",
        "experiment.final_length_cm", "experiment.footprint_radius_cm"});
  return keys;
}

namespace {

// At least two lattice cells along an extent at the deck's spacing.
void require_cells(const Deck& deck, const std::string& extent_key, double extent, double spacing) {
  if (std::round(extent / spacing) < 2)
    deck.fail(extent_key, "must hold at least 2 lattice cells of " + deck.describe("mesh.spacing_cm"));
}

}  // namespace

Config read_config(const Deck& deck) {
  namespace io = hullpoint::io;
  deck.reject_unknown(deck_keys());  // first, so a misspelt key is named as such
  Config c;
  c.deck = deck.name();
  c.title = deck.string("problem.title", "");
  c.geometry_key = io::require_one_of(deck, "problem.geometry", {"rz", "3d"});
  c.geometry = c.geometry_key == "3d" ? Geometry::cartesian3d : Geometry::rz;

  c.setup.radius = io::require_positive(deck, "rod.radius_cm");
  c.setup.length = io::require_positive(deck, "rod.length_cm");
  c.setup.impact_speed = io::require_positive_in(deck, "rod.impact_speed_m_s", units::m_s);
  c.setup.spacing = io::require_positive(deck, "mesh.spacing_cm");
  require_cells(deck, "rod.radius_cm", c.setup.radius, c.setup.spacing);
  require_cells(deck, "rod.length_cm", c.setup.length, c.setup.spacing);
  hullpoint::app::require_lattice_fits(deck, "mesh.spacing_cm", [&] {
    return c.geometry == Geometry::cartesian3d ? hullpoint::taylor::stress_point_count<hullpoint::Cartesian3D>(c.setup)
                                               : hullpoint::taylor::stress_point_count<hullpoint::Axisymmetric2D>(c.setup);
  });

  // Mie-Grueneisen: s <= 1 has no compressive Hugoniot (p_H never stiffens).
  c.eos.rho0 = io::require_positive(deck, "eos.rho0_g_cm3");
  c.eos.c0 = io::require_positive_in(deck, "eos.c0_m_s", units::m_s);
  c.eos.s = io::require_greater(deck, "eos.s", 1.0);
  c.eos.gamma0 = io::require_nonnegative(deck, "eos.gamma0");
  c.setup.rho0 = c.eos.rho0;

  c.shear_modulus = io::require_positive_in(deck, "strength.shear_modulus_GPa", units::GPa);
  c.flow.A = io::require_positive_in(deck, "strength.A_MPa", units::MPa);
  c.flow.B = io::require_nonnegative(deck, "strength.B_MPa") * units::MPa;
  c.flow.n = io::require_positive(deck, "strength.n");
  c.flow.C = io::require_nonnegative(deck, "strength.C");
  c.flow.m = io::require_positive(deck, "strength.m");
  c.flow.rate0 = io::require_positive_in(deck, "strength.reference_strain_rate_per_s", units::per_s);
  c.flow.T_room = io::require_positive(deck, "strength.room_temperature_K");
  c.flow.T_melt = io::require_positive(deck, "strength.melt_temperature_K");
  if (!(c.flow.T_melt > c.flow.T_room))
    deck.fail("strength.melt_temperature_K",
              "must be above the room temperature " + deck.describe("strength.room_temperature_K"));
  c.setup.T_room = c.flow.T_room;
  c.c_p = io::require_positive_in(deck, "strength.specific_heat_J_kg_K", units::J_kg_K);
  c.chi = io::require_in_range(deck, "strength.taylor_quinney", 0.0, 1.0, c.chi);
  c.return_mapping =
      io::require_one_of(deck, "strength.return_mapping", {"implicit", "explicit_yield"}, c.return_mapping);

  c.hydro = hullpoint::app::read_hydro_deck(deck, c.hydro);
  c.t_max = io::require_positive(deck, "time.t_max_us");
  c.rest_fraction = io::require_in_range(deck, "time.rest_fraction", 0.0, 1.0, c.rest_fraction);
  if (!(c.rest_fraction > 0.0 && c.rest_fraction < 1.0)) deck.fail("time.rest_fraction", "must be in (0, 1)");
  c.dt_initial = io::require_positive(deck, "time.dt_initial_us", 0.0);
  c.max_steps = io::require_positive_integer(deck, "time.max_steps", c.max_steps);
  c.hydro.dt_floor = io::require_positive(deck, "time.dt_floor_us", c.hydro.dt_floor);
  if (c.dt_initial > 0.0 && c.dt_initial < c.hydro.dt_floor) {  // the first step would stop the run
    char floor[32];
    std::snprintf(floor, sizeof floor, "%g", c.hydro.dt_floor);
    deck.fail("time.dt_initial_us", "must be >= the time-step floor " + Deck::describe_key("time.dt_floor_us") +
                                        " = " + floor + (deck.has("time.dt_floor_us") ? "" : " (default)"));
  }

  c.snapshot_interval = io::require_nonnegative(deck, "output.snapshot_interval_us");
  c.restart_interval = io::require_nonnegative(deck, "output.restart_interval_us");
  c.rate_parts = deck.boolean("output.rate_parts", false);

  if (deck.has("experiment.final_length_cm"))
    c.measured_length = io::require_positive(deck, "experiment.final_length_cm");
  if (deck.has("experiment.footprint_radius_cm"))
    c.measured_footprint = io::require_positive(deck, "experiment.footprint_radius_cm");
  return c;
}

Config read_config(const std::filesystem::path& deck_path) { return read_config(Deck::from_file(deck_path)); }

}  // namespace taylor_app
