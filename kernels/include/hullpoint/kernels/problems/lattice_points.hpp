#pragma once
// The most points one particle set of a problem setup may hold. Neighbour
// lists index with 32-bit offsets (build_neighbor_list refuses more than
// 2^31 entries); 2^31 / 64 points keep a run's lists below that at the 2-D
// candidate capacity of 64 and well inside int indices everywhere (3-D
// candidate lists, up to 256 a point, then rely on build_neighbor_list's
// check). Counts are taken as doubles: a too fine spacing is reported, not
// wrapped around.

#include <hullpoint/core/error.hpp>

#include <cstdio>
#include <string>

namespace hullpoint {

inline constexpr double max_lattice_points = 2147483648.0 / 64;  // 33,554,432

// count as an int; throws naming `what` (e.g. "Noh setup: stress points")
// when it exceeds max_lattice_points.
inline int checked_lattice_points(double count, const std::string& what) {
  if (!(count <= max_lattice_points)) {
    char text[96];
    std::snprintf(text, sizeof text, " would be %.4g, more than the %.0f allowed", count, max_lattice_points);
    throw Error(what + text);
  }
  return static_cast<int>(count);
}

}  // namespace hullpoint
