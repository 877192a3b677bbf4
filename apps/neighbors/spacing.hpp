#pragma once
// The default candidate radius of hullpoint-neighbors.

#include <hullpoint/io/point_csv.hpp>

#include <string>

namespace hullpoint::apps {

// Default --radius = default_radius_factor x the median nearest spacing: on
// a square lattice of spacing h that reaches the second axial ring (2h) in
// collocated sets and the 12 nearest cell corners around a cell centre in
// staggered ones.
constexpr double default_radius_factor = 2.1;

// Median over the points of the distance to the nearest other point (the
// lower median for an even count). `what` names the set in messages.
// Throws hullpoint::Error when it is undefined (fewer than 2 points) or 0
// (more than half the points coincide with another).
double median_nearest_spacing(const io::PointTable& points, const std::string& what);

}  // namespace hullpoint::apps
