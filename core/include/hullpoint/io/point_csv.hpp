#pragma once
// Point sets as CSV, the input of hullpoint-neighbors: a header line naming
// the columns, then one point per line.
//
//   x,y[,z]        coordinates (required; z makes the set 3-D)
//   boundary       optional, 0 or 1: the point is on a boundary layer
//   nx,ny[,nz]     optional, all or none: outward normal of a boundary point
//
// Columns may come in any order, each at most once. Fields are separated by
// commas (no quoting), may carry surrounding blanks, and must be finite
// numbers. Blank lines are skipped, a trailing CR is ignored. Every error is
// a hullpoint::Error naming the file, and the line and column where there
// is one.

#include <cstddef>
#include <filesystem>
#include <istream>
#include <string>
#include <vector>

namespace hullpoint::io {

struct PointTable {
  int dim = 0;            // 2 or 3
  std::size_t rows = 0;   // number of points
  std::vector<double> x;  // column-major (rows, dim): x[a * rows + i], as a LayoutLeft View wants it
  std::vector<int> boundary;     // 0 or 1 per point; empty without a boundary column
  std::vector<double> normals;   // column-major (rows, dim); empty without nx,ny[,nz]
  std::vector<int> line;         // the file line (1-based) each point came from

  bool has_boundary() const { return !boundary.empty(); }
  bool has_normals() const { return !normals.empty(); }
  double coordinate(std::size_t i, int a) const { return x[static_cast<std::size_t>(a) * rows + i]; }
  double normal(std::size_t i, int a) const { return normals[static_cast<std::size_t>(a) * rows + i]; }
};

// Parses CSV text; `name` is what messages call the input.
PointTable parse_point_csv(std::istream& in, const std::string& name);

// Reads a CSV file; messages name it as given.
PointTable read_point_csv(const std::filesystem::path& file);

}  // namespace hullpoint::io
