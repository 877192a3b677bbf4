#pragma once
// The hullpoint-noh deck (TOML). Every key is checked before anything is
// written; an unknown, mistyped, missing or non-physical key stops the run
// with a message naming the deck and the key.
//
//   [problem]   geometry = "rz" | "cylindrical" | "spherical"   required
//               title = "..."                                    optional
//   [mesh]      spacing  > 0 (cm)                                required
//               extent   > 0 (cm), a whole number (>= 2) of spacings;
//                        at most 33554432 stress points (lattice_points.hpp)
//   [gas]       gamma > 1, rho0 > 0 (g/cm^3), inflow_speed > 0 (cm/us)   required
//   [viscosity], [stabilization], [neighbors], [time] cfl and growth_cap:
//               apps/common/hydro_deck.hpp (free_surface_affine defaults to false)
//   [time]      t_end > 0 (us)                                   required
//               dt_initial > 0 (us)                              optional (automatic)
//               max_steps > 0                                    optional (10000000)
//               dt_floor > 0 (us), <= dt_initial: a step below it stops the run   optional (1e-9)
//   [output]    snapshot_interval >= 0 (us; 0: first and last only)   required
//               restart_interval  >= 0 (us; 0: at the end only)       required
//               rate_parts = true: the snapshots also hold the rates by cause,
//                 the velocity points' a_pressure, a_viscosity, a_hourglass and
//                 the stress points' de_pressure, de_viscosity, de_hourglass
//                 (DualHydroStepper::rate_parts; a gas has no deviator part);
//                 the run itself is unchanged                     optional (false)
//
// geometry: "rz" runs the spherical Noh in the (r, z) quadrant
// (Axisymmetric2D), "cylindrical" the cylindrical Noh in an x-y quadrant
// (Planar2D), "spherical" the spherical Noh in a 3D octant (Cartesian3D).

#include "hydro_deck.hpp"

#include <hullpoint/io/deck.hpp>
#include <hullpoint/kernels/problems/noh_exact.hpp>
#include <hullpoint/kernels/problems/noh_setup.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace noh_app {

enum class Geometry { rz, cylindrical, spherical };

struct Config {
  std::string deck;   // the deck's file name, for messages
  std::string title;
  Geometry geometry = Geometry::rz;
  std::string geometry_key = "rz";  // as the deck spells it
  hullpoint::noh::Setup setup;      // [mesh] and [gas]
  hullpoint::app::HydroDeck hydro;  // [viscosity], [stabilization], [neighbors], time.cfl, time.growth_cap
  double t_end = 60.0;
  double dt_initial = 0.0;  // 0: automatic
  std::int64_t max_steps = 10000000;
  double snapshot_interval = 0.0;
  double restart_interval = 0.0;
  bool rate_parts = false;

  hullpoint::noh::Exact exact() const;  // the exact solution this deck runs
};

// Every key the deck may hold, dotted ("gas.gamma").
const std::vector<std::string>& deck_keys();

Config read_config(const hullpoint::io::Deck& deck);
Config read_config(const std::filesystem::path& deck_path);

// Symmetry factor k and the library's geometry tag name.
int symmetry_factor(Geometry g);
const char* geometry_tag_name(Geometry g);

}  // namespace noh_app
