#pragma once
// The output of hullpoint-neighbors: a header line "i,j", then one selected
// pair per line, sorted by i then j (0-based data rows of the input and of
// the sources), written atomically.

#include <hullpoint/core/neighbor_list.hpp>

#include <string>

namespace hullpoint::apps {

void write_pair_csv(const std::string& file, const NeighborList<Kokkos::HostSpace>& neighbors);

}  // namespace hullpoint::apps
