#pragma once
// Parameters and optional inputs of select_interior_hull (METHOD 2.2-2.6).
// Defaults are the project defaults of METHOD's table; every [A] choice is
// a field here.

#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/core/particle_flags.hpp>
#include <hullpoint/core/views.hpp>

#include <cstdint>

namespace hullpoint {

// How the principal scales s_k and their mean s_mean combine into the
// divisors f_k of (N4); `blend` is the weight of s_k.
enum class BlendMean : int {
  arithmetic = 0,  // f_k = b s_k + (1 - b) s_mean            (default)
  geometric = 1,   // f_k = s_k^b s_mean^(1 - b)
  harmonic = 2     // 1/f_k = b/s_k + (1 - b)/s_mean
};

// Which fit the selected set must support (METHOD 2.6), in the W1 weights
// w = 1/r^2 of the default MLS weight.
enum class RankRequirement : int {
  none = 0,     // no rank check, no fallback
  linear = 1,   // the x_ij span R^d (velocity gradient at a stress point, M8/M9)
  affine = 2    // d+1 affinely independent neighbors (stress divergence, M1-M5)
};

struct InteriorHullParams {
  double blend = 0.75;       // 0: isotropic, 1: full normalisation (f_k = s_k)
  BlendMean blend_mean = BlendMean::arithmetic;
  double power = 2.0;        // inversion y = xi/|xi|^p, p > 1 (2: Kelvin)
  double tolerance = 1e-9;   // relative on-facet tolerance tau of (N7)
  double ghost_distance_factor = 1.0;  // beta of (N9)
  bool ghost_distance_literal = false; // d_g = beta*lambda_max (coordinates in spacing units) instead of beta*sqrt(lambda_max)
  bool shield_boundary = true;         // boundary augmentation (N8-N11) for flagged or surface targets
  bool add_ghost = true;               // the ghost point of (N9) in the augmentation (false: shielding points only)
  double coincident_tolerance = 1e-8;  // eps_c of METHOD 2.8, relative to the largest candidate distance
  double scale_floor = 1e-3;           // eps_f of METHOD 2.2: f_k >= eps_f s_mean
  double symmetry_distance_factor = 2.0;  // a symmetry plane applies when it passes within this many l_i
  RankRequirement rank = RankRequirement::linear;  // affine for velocity-point targets (stress divergence)
  double max_condition = 1e8;          // kappa_max of METHOD 2.6
  // Targets whose InteriorHullInputs::target_flags hold any of these bits
  // are checked for RankRequirement::affine with kappa_max
  // affine_target_max_condition instead: a free-surface stress point whose
  // hull keeps one layer (all at one depth) has a gradient (linear rank) but
  // no intercept, and an intercept extrapolated through a nearly flat set
  // amplifies the velocity noise by ~sqrt(kappa). The bound admits a
  // surface's regular two-layer stencils (kappa 1.8 in 2D, 4.3 in 3D on the
  // Taylor rod's lattices); at 1e4, nearly one-layer sets that a deforming
  // surface drifts into passed, and the refined rz and the 3D rods blew up
  // within 1 us (at 5 they run 25 and 15 us).
  std::uint32_t affine_target_flags = 0u;
  double affine_target_max_condition = 5.0;
  // The rank check counts mirror images only across the planes the target
  // lies on (|x_a| <= tolerance * l_i), for fits that mirror only on-plane
  // points (the dual stepper's detail/symmetry_mirrors.hpp).
  bool rank_images_on_plane_only = false;
};

// Optional per-call Views; an empty View means absent.
template <class Mem>
struct InteriorHullInputs {
  NeighborList<Mem> previous;       // N_old(i), target -> source: the anisotropy tensor (N2); empty: isotropic
  FlagView<Mem> target_flags;       // flags::boundary marks targets that get the augmentation
  // Nearby boundary particles of the target's own type, as target indices
  // (N8). In collocated use one that is also a candidate stays an ordinary
  // candidate (METHOD 2.5: no special status in collocation mode).
  NeighborList<Mem> shielding;
  VectorView<Mem> outward_normals;  // (n_targets, Dim); rows of zeros or non-finite rows fall back to (N10)
  // Planes x_a = 0 (bits flags::symmetry(a)) across which candidates and the
  // ghost are mirrored for targets within symmetry_distance_factor * l_i
  // (l_i = sqrt(lambda_max(A)), else the nearest candidate distance); images
  // beyond the farthest candidate are left out. Images count as candidates
  // for the surface test and the rank check (the fit uses them), and are
  // never selected.
  std::uint32_t symmetry_planes = flags::none;
};

}  // namespace hullpoint
