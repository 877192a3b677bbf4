#pragma once
// hullpoint-neighbors without its command line: read the point CSVs, find
// radius candidates, select the Interior Hull neighbors, write the pairs.

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace hullpoint::apps {

enum class Scaling { anisotropic, isotropic };

struct NeighborsOptions {
  std::string input;    // targets (and sources when `sources` is empty)
  std::string output;   // CSV i,j
  std::string sources;  // dual sets; empty: collocated, one set with i itself excluded
  std::optional<double> radius;  // candidate radius; none: default_radius_factor x the median nearest spacing
  Scaling scaling = Scaling::anisotropic;
  std::optional<double> blend;   // weight of the anisotropic scales in the second pass (default 0.75)
};

struct NeighborsSummary {
  long points = 0;
  long sources = 0;
  bool collocated = true;
  int dim = 0;
  double radius = 0.0;
  bool default_radius = false;
  Scaling scaling = Scaling::anisotropic;
  double blend = 0.0;
  double candidates_mean = 0.0;
  double neighbors_mean = 0.0;
  int neighbors_min = 0;
  int neighbors_max = 0;
  long status_ok = 0;
  std::array<long, 6> status_bits{};  // particles with each neighbor_status bit, lowest bit first
  double seconds = 0.0;

  // The one-line key=value summary the program prints.
  std::string line() const;
};

// Throws hullpoint::Error for anything wrong with the inputs or options,
// naming the file (line, column) or the option; leaves no output behind then.
NeighborsSummary run_neighbors(const NeighborsOptions& options);

}  // namespace hullpoint::apps
