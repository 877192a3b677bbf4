#pragma once
// The hullpoint-taylor deck (TOML). Every key is checked before anything is
// written; an unknown, mistyped, missing or non-physical key stops the run
// with a message naming the deck and the key. Units are in the key names
// and converted to code units (cm, g, us; Mbar; K) here.
//
//   [problem]    geometry = "rz" | "3d"                          required
//                title = "..."                                   optional
//   [rod]        radius_cm > 0, length_cm > 0                    required
//                impact_speed_m_s > 0 (toward the wall z = 0)    required
//   [mesh]       spacing_cm > 0, at least 2 cells across the radius and along the rod,
//                at most 33554432 stress points (lattice_points.hpp)
//   [eos]        Mie-Grueneisen: rho0_g_cm3 > 0, c0_m_s > 0, s > 1, gamma0 >= 0   required
//   [strength]   J2 + Johnson-Cook: shear_modulus_GPa > 0, A_MPa > 0, B_MPa >= 0,
//                n > 0, C >= 0, m > 0, reference_strain_rate_per_s > 0,
//                room_temperature_K > 0, melt_temperature_K > room_temperature_K,
//                specific_heat_J_kg_K > 0                        required
//                taylor_quinney in [0, 1]                        optional (0.9)
//                return_mapping = "implicit" | "explicit_yield"  optional ("implicit")
//   [viscosity], [stabilization], [neighbors], [time] cfl and growth_cap: apps/common/hydro_deck.hpp
//                (here a1 0.16, a2 2, hourglass_linear 3 and free_surface_affine true by default)
//   [time]       t_max_us > 0                                    required
//                rest_fraction in (0, 1): stop when the kinetic energy is below
//                  this fraction of its initial value            optional (0.005)
//                dt_initial_us > 0                               optional (automatic)
//                max_steps > 0                                   optional (10000000)
//                dt_floor_us > 0, <= dt_initial_us: a step below it stops the run   optional (1e-9)
//   [output]     snapshot_interval_us >= 0, restart_interval_us >= 0   required
//                rate_parts = true: the snapshots also hold the rates by cause,
//                  a_pressure, a_deviator, a_viscosity, a_hourglass on the
//                  velocity points and de_* alike on the stress points; the run
//                  is unchanged                                   optional (false)
//   [experiment] final_length_cm > 0, footprint_radius_cm > 0    optional (for comparison)
//
// geometry: "rz" runs the rod in the (r, z) half-section (Axisymmetric2D),
// "3d" a quarter rod x, y >= 0 (Cartesian3D) with symmetry planes x = 0 and
// y = 0; in both the wall z = 0 is a symmetry plane.

#include "hydro_deck.hpp"

#include <hullpoint/io/deck.hpp>
#include <hullpoint/kernels/dual_hydro.hpp>
#include <hullpoint/kernels/materials/johnson_cook.hpp>
#include <hullpoint/kernels/materials/mie_gruneisen.hpp>
#include <hullpoint/kernels/problems/taylor_setup.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace taylor_app {

enum class Geometry { rz, cartesian3d };

// SI and engineering units of the deck to code units.
namespace units {
constexpr double m_s = 1e-4;           // 1 m/s in cm/us
constexpr double GPa = 1e-2;           // in Mbar
constexpr double MPa = 1e-5;           // in Mbar
constexpr double per_s = 1e-6;         // 1/s in 1/us
constexpr double J_kg_K = 1e-8;        // J/(kg K) in (cm/us)^2/K
}  // namespace units

// The paper's viscosity for the rod, affine fits at its free surface,
// which must strain along its normal ([neighbors] free_surface_affine),
// and three times the Noh app's hourglass damping: next to the wall the
// first velocity row can zigzag in z, which the mirrored fits of the
// on-wall stress points cannot see and which plastic flow does not resist
// (at 1 the 2x and 3D decks stop at 24 and 31 us). The damping is explicit
// at rate c / l: at CFL 0.8 it is unstable from 5 in 3D and 6 in rz.
inline hullpoint::app::HydroDeck hydro_defaults() {
  hullpoint::app::HydroDeck h{0.16, 2.0};
  h.free_surface_affine = true;
  h.hourglass_linear = 3.0;
  return h;
}

struct Config {
  std::string deck;  // the deck's file name, for messages
  std::string title;
  Geometry geometry = Geometry::rz;
  std::string geometry_key = "rz";
  hullpoint::taylor::Setup setup;  // code units
  hullpoint::MieGruneisen eos{8.93, 0.394, 1.489, 2.02};
  double shear_modulus = 0.477;  // Mbar
  hullpoint::JohnsonCook flow{9.0e-4, 2.92e-3, 0.31, 0.025, 1.09, 1.0e-6, 294.0, 1356.0};
  double c_p = 3.83e-6;
  double chi = 0.9;
  std::string return_mapping = "implicit";
  hullpoint::app::HydroDeck hydro = hydro_defaults();  // [viscosity], [stabilization], [neighbors], time.cfl, time.growth_cap
  double t_max = 150.0;  // us
  double rest_fraction = 0.005;
  double dt_initial = 0.0;  // 0: automatic
  std::int64_t max_steps = 10000000;
  double snapshot_interval = 0.0;
  double restart_interval = 0.0;
  bool rate_parts = false;
  std::optional<double> measured_length;     // cm
  std::optional<double> measured_footprint;  // cm
};

// Every key the deck may hold, dotted ("rod.radius_cm").
const std::vector<std::string>& deck_keys();

Config read_config(const hullpoint::io::Deck& deck);
Config read_config(const std::filesystem::path& deck_path);

}  // namespace taylor_app
