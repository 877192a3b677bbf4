#pragma once
// What one hull pass reports besides the per-point on-hull flags.

namespace hullpoint::detail::hull {

struct Outcome {
  bool surface;     // the mapped origin is not strictly inside the hull (within tolerance): i is not enclosed
  bool degenerate;  // the points span less than the full dimension (collinear / coplanar input)
  bool failed;      // numerical breakdown of the hull; the caller keeps every candidate and flags it
};

// Hull points are merged into the hull only when they lie farther than this
// (times max|y|) outside it; points within it are picked up by the on-facet
// tolerance. Far below any sensible tau, far above rounding of O(1) values.
constexpr double merge_eps = 1e-12;

}  // namespace hullpoint::detail::hull
