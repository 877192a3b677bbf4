#pragma once
// The deck keys of the dual-particle scheme that every simulation app
// reads the same way, and the stepper parameters they make:
//
//   [viscosity]  a1 >= 0, a2 >= 0                                required
//                q1_form = "symmetrized"  optional ("symmetrized"; "literal",
//                  the non-symmetric (V4), is refused: the stepper's Q is symmetric)
//                q2_form = "normalized" | "continuous" | "plain_sum"   optional ("normalized")
//                hoop_q1, hoop_q2 = true | false (rz hoop viscosity, METHOD 5.7)   optional (true)
//                q2_limiter = true | false (ViscosityParams::q2_limiter; needs
//                  q2_form "normalized")                        optional (false)
//                q1_limiter = true | false (ViscosityParams::q1_limiter)   optional (false)
//   [scheme]     stress_force = "divergence" | "compatible"
//                  (DualHydroParams::stress_force)              optional ("divergence")
//   [stabilization] hourglass_linear >= 0, hourglass_quadratic >= 0   optional (1, 0; 0, 0: off)
//   [neighbors]  blend in [0, 1]                                 optional (0.75)
//                initial_radius >= 1 (in spacings): the first step's
//                  candidates, the other set's points within this many
//                  spacings (DualHydroParams::initial_radius_factor)   optional (3)
//                free_surface_affine = true | false: free-surface stress
//                  points get neighbours for an affine fit
//                  (DualHydroParams::free_surface_affine)   optional (the app's)
//   [time]       cfl in (0, 1], growth_cap >= 1                  required
//
// An app reads its own time-step floor key (DualHydroParams::dt_floor) into
// HydroDeck::dt_floor. An initial_radius whose circle holds more candidates
// than the hull selection's fixed capacity (64 in 2D, 256 in 3D: about 4.5
// spacings in 2D, 3.9 in 3D) stops the run before step 1 with a message
// naming the particle and "overflow" (exit_run_failed).

#include <hullpoint/core/error.hpp>
#include <hullpoint/io/deck.hpp>
#include <hullpoint/kernels/dual_hydro.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace hullpoint::app {

struct HydroDeck {
  double a1 = 0.75;
  double a2 = 4.0;
  std::string q1_form = "symmetrized";
  std::string q2_form = "normalized";
  // ViscosityParams::hoop_q1, hoop_q2 (rz only): without a hoop Q the
  // in-plane Q pulls the gas onto the axis and the Noh rz run fails.
  bool hoop_q1 = true;
  bool hoop_q2 = true;
  bool q2_limiter = false;  // ViscosityParams::q2_limiter
  bool q1_limiter = false;  // ViscosityParams::q1_limiter
  double hourglass_linear = 1.0;  // HourglassParams
  double hourglass_quadratic = 0.0;
  double blend = 0.75;
  double initial_radius = DualHydroParams{}.initial_radius_factor;  // spacings
  bool free_surface_affine = false;
  double cfl = 0.8;
  double growth_cap = 1.1;
  double dt_floor = DualHydroParams{}.dt_floor;  // us; the app's own key
  std::string stress_force = "divergence";  // DualHydroParams::stress_force
};

// The dotted keys above, for Deck::reject_unknown.
const std::vector<std::string>& hydro_deck_keys();
// An app's own keys followed by the keys above.
std::vector<std::string> with_hydro_deck_keys(std::vector<std::string> app_keys);

// Reads and checks the keys; `defaults` holds the optional keys' values.
HydroDeck read_hydro_deck(const io::Deck& deck, const HydroDeck& defaults = {});

// Fails on `key` (the spacing) when count() throws: a lattice too large to
// index (kernels/problems/lattice_points.hpp), caught before any allocation.
template <class Count>
void require_lattice_fits(const io::Deck& deck, const std::string& key, const Count& count) {
  try {
    (void)count();
  } catch (const Error& e) {
    deck.fail(key, "is too fine (" + e.message() + ")");
  }
}

// Every plane x_a = 0 as a symmetry plane: the Noh quadrant / octant; the
// axis and the wall (rz), or x = 0, y = 0 and the wall (3D) of the Taylor rod.
template <class Geometry>
std::uint32_t every_symmetry_plane() {
  std::uint32_t planes = flags::none;
  for (int a = 0; a < Geometry::dim; ++a) planes |= flags::symmetry(a);
  return planes;
}

// Stepper parameters with the planes x_a = 0 (bits flags::symmetry(a)) as
// symmetry planes.
DualHydroParams hydro_params(const HydroDeck& h, std::uint32_t symmetry_planes);

}  // namespace hullpoint::app
