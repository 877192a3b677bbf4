#pragma once
// The state and parameters of the dual-particle Lagrangian scheme (METHOD.md
// 1, 6): velocity points carry x and u, stress points the material state;
// the two neighbor lists connect them. Materials are compile-time types:
// an equation of state and a strength model copied by value into kernels.

#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/core/particle_flags.hpp>
#include <hullpoint/core/particles.hpp>
#include <hullpoint/kernels/interior_hull_params.hpp>
#include <hullpoint/kernels/materials/j2_plasticity.hpp>
#include <hullpoint/kernels/mls_weights.hpp>
#include <hullpoint/kernels/viscosity_params.hpp>

#include <cstdint>
#include <type_traits>

namespace hullpoint {

// Eos: pressure(rho, e), sound_speed(rho, e); Strength: NoStrength (a fluid)
// or J2Plasticity<Flow>.
template <class Eos, class Strength = NoStrength>
struct Material {
  Eos eos;
  Strength strength{};
};

template <class Strength>
constexpr double shear_modulus(const Strength& s) {
  if constexpr (std::is_same<Strength, NoStrength>::value) {
    (void)s;
    return 0.0;
  } else {
    return s.G;
  }
}

// Hourglass damping (detail/hourglass_damping.hpp): the residual r_sj of
// each stress point's linear velocity fit at its neighbours is the pattern
// that neither sigma nor Q resists (METHOD.md 4.5). Forces against it, at
// the rate nu = (linear c + quadratic |r|) / l (l: mean neighbour distance),
// carry no net momentum, leave linear fields alone and heat the stress point
// by exactly the work they do. Zero for both turns the damping off; the
// default, linear = 1, is what the Noh runs need to stay stable to 60 us
// (without it velocity points pair up behind the shock and dt collapses).
struct HourglassParams {
  double linear = 1.0;
  double quadratic = 0.0;
};

// How the acting stress moves the velocity points: the MLS divergence at
// each velocity point (M5, M13: the paper's scheme), or the exact transpose
// of the stress points' velocity gradient (detail/compatible_stress_force.hpp),
// whose work equals the stress points' heating, so that total energy and
// momentum are kept by the semi-discrete scheme.
enum class StressForce { divergence, compatible };

struct DualHydroParams {
  StressForce stress_force = StressForce::divergence;
  ViscosityParams viscosity{};
  HourglassParams hourglass{};
  MlsParams mls{};
  InteriorHullParams hull{};
  double cfl = 0.8;          // (V9)
  double growth_cap = 1.1;   // dt may grow by at most this factor per step
  double dt_floor = 1e-9;    // us; a step below it stops the run (a collapsing step)
  double dt_max = 1e300;     // us; an upper bound, e.g. for cold gas at rest where (V9) sets none
  // First-step candidates: the other set's points within this many initial
  // spacings (METHOD 2.1, kappa_0).
  double initial_radius_factor = 3.0;
  // Planes x_a = 0 that are symmetry planes (bits flags::symmetry(a)): the
  // hull mirrors candidates across them; stress points flagged on them get
  // u_a = 0 and no shear across the plane (METHOD 7).
  std::uint32_t symmetry_planes = flags::none;
  // Free-surface stress points get velocity neighbours for an affine fit
  // (InteriorHullParams::affine_target_flags): u_s is the intercept of the
  // unconstrained fit (M10), which needs dim + 1 affinely independent
  // points, and a surface's first layer alone (all at one depth) leaves the
  // surface unable to strain along its normal. Also counts mirror images in
  // the rank check only for points on a plane, as the fits do
  // (InteriorHullParams::rank_images_on_plane_only). Needed by a solid's
  // free surface (the Taylor rod). The 2-D Noh runs are off: it destabilises
  // their cold outer layer and the points near the planes; the 3-D octant
  // runs longer with it (15 us instead of 1).
  bool free_surface_affine = false;
};

template <class Geometry, class Mem>
struct DualHydroState {
  using geometry = Geometry;
  using memory_space = Mem;
  static constexpr int dim = Geometry::dim;

  StressPoints<Geometry::dim, Mem> stress;
  VelocityPoints<Geometry::dim, Mem> velocity;
  NeighborList<Mem> stress_to_vel;  // N(s) in the velocity points
  NeighborList<Mem> vel_to_stress;  // N(v) in the stress points
  double t = 0.0;
  long steps = 0;
  double dt_last = 0.0;  // the previous step, for the growth cap (0: none yet)
};

}  // namespace hullpoint
