#include "neighbors.hpp"

#include "pair_csv.hpp"
#include "spacing.hpp"

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/core/particle_flags.hpp>
#include <hullpoint/core/views.hpp>
#include <hullpoint/io/atomic_file.hpp>
#include <hullpoint/io/point_csv.hpp>
#include <hullpoint/kernels/candidate_search.hpp>
#include <hullpoint/kernels/interior_hull.hpp>

#include <Kokkos_Core.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

namespace hullpoint::apps {

using Space = Kokkos::DefaultExecutionSpace;
using Mem = Space::memory_space;

// Candidate capacity of the hull selection; more candidates than this (a
// radius far beyond the spacing) is reported as an input error.
constexpr int max_candidates = 64;

namespace detail {

// Shielding list of (N8) for dual sets: for a boundary target, the other
// boundary targets within the candidate radius.
struct CountBoundaryNear {
  NeighborList<Mem> near;
  FlagView<Mem> target_flags;
  KOKKOS_INLINE_FUNCTION int operator()(int i) const {
    if (!(target_flags(i) & flags::boundary)) return 0;
    int n = 0;
    for (int k = near.offsets(i); k < near.offsets(i + 1); ++k) n += (target_flags(near.indices(k)) & flags::boundary) != 0;
    return n;
  }
};

struct FillBoundaryNear {
  NeighborList<Mem> near;
  FlagView<Mem> target_flags;
  KOKKOS_INLINE_FUNCTION void operator()(int i, NeighborSlot slot) const {
    if (!(target_flags(i) & flags::boundary)) return;
    int n = 0;
    for (int k = near.offsets(i); k < near.offsets(i + 1) && n < slot.count; ++k)
      if (target_flags(near.indices(k)) & flags::boundary) slot[n++] = near.indices(k);
  }
};

VectorView<Mem> to_device(const std::vector<double>& column_major, std::size_t rows, int dim, const std::string& label) {
  VectorView<Mem> d(Kokkos::view_alloc(Kokkos::WithoutInitializing, label), rows, dim);
  Kokkos::View<const double**, Kokkos::LayoutLeft, Kokkos::HostSpace, Kokkos::MemoryTraits<Kokkos::Unmanaged>> h(
      column_major.data(), rows, dim);
  Kokkos::deep_copy(d, h);
  return d;
}

void check_output_path(const std::string& output) {
  namespace fs = std::filesystem;
  const fs::path out(output);
  std::error_code ec;
  if (output.empty()) throw Error("--output: empty file name");
  if (fs::is_directory(out, ec)) throw Error("--output " + output + " is a directory");
  const fs::path parent = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  if (!fs::is_directory(parent, ec))
    throw Error("--output " + output + ": folder " + parent.string() + " does not exist");
}

std::string format(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

// Two rows of one set at the same point would make the pair coincident: the
// hull selection drops a candidate at the target's own position (METHOD
// 2.8), so the second row would silently lose the first as a neighbor and
// the fits would see a zero distance. Throws naming the first row that
// repeats an earlier one, and that earlier row.
void require_distinct(const io::PointTable& t, const std::string& what) {
  const auto n = t.rows;
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  const auto less = [&](std::size_t i, std::size_t j) {
    for (int a = 0; a < t.dim; ++a)
      if (t.coordinate(i, a) != t.coordinate(j, a)) return t.coordinate(i, a) < t.coordinate(j, a);
    return i < j;
  };
  std::sort(order.begin(), order.end(), less);
  const auto same = [&](std::size_t i, std::size_t j) {
    for (int a = 0; a < t.dim; ++a)
      if (t.coordinate(i, a) != t.coordinate(j, a)) return false;
    return true;
  };
  std::size_t first = n, repeat = n;  // the earliest repeating row and the row it repeats
  for (std::size_t k = 1; k < n; ++k) {
    if (!same(order[k - 1], order[k])) continue;
    std::size_t g = k - 1;  // the group's first row (smallest index: the sort breaks ties by index)
    while (g > 0 && same(order[g - 1], order[k])) --g;
    if (order[k] < repeat) {
      repeat = order[k];
      first = order[g];
    }
  }
  if (repeat == n) return;
  std::string point;
  for (int a = 0; a < t.dim; ++a) point += (a ? ", " : "") + format(t.coordinate(repeat, a));
  throw Error(what + ": line " + std::to_string(t.line[repeat]) + " repeats the point (" + point + ") of line " +
              std::to_string(t.line[first]) + " (duplicate points; remove one)");
}

}  // namespace detail

std::string NeighborsSummary::line() const {
  static const char* const bit_names[] = {"too_few", "degenerate", "fallback_used", "overflow", "not_finite", "surface"};
  std::string s = "hullpoint-neighbors: points=" + std::to_string(points) + " sources=" + std::to_string(sources) +
                  " mode=" + (collocated ? "collocated" : "dual") + " dim=" + std::to_string(dim) +
                  " radius=" + detail::format(radius) + (default_radius ? " radius_source=default" : " radius_source=option") +
                  " scaling=" + (scaling == Scaling::anisotropic ? "anisotropic" : "isotropic") +
                  " blend=" + detail::format(blend) + " candidates_mean=" + detail::format(candidates_mean) +
                  " neighbors_mean=" + detail::format(neighbors_mean) + " neighbors_min=" + std::to_string(neighbors_min) +
                  " neighbors_max=" + std::to_string(neighbors_max) + " status_ok=" + std::to_string(status_ok);
  for (std::size_t b = 0; b < status_bits.size(); ++b) s += " status_" + std::string(bit_names[b]) + "=" + std::to_string(status_bits[b]);
  return s + " backend=" + Space::name() + " seconds=" + detail::format(seconds);
}

NeighborsSummary run_neighbors(const NeighborsOptions& options) {
  Kokkos::Timer timer;
  NeighborsSummary summary;
  if (options.radius && (!(*options.radius > 0.0) || !std::isfinite(*options.radius)))
    throw Error("--radius must be positive and finite, got " + detail::format(*options.radius));
  if (options.blend && !(*options.blend >= 0.0 && *options.blend <= 1.0))
    throw Error("--blend must lie in [0, 1], got " + detail::format(*options.blend));
  if (options.blend && options.scaling == Scaling::isotropic)
    throw Error("--blend applies to --scaling anisotropic only");
  const double blend = options.blend.value_or(InteriorHullParams{}.blend);
  detail::check_output_path(options.output);

  const io::PointTable targets = io::read_point_csv(options.input);
  const bool collocated = options.sources.empty();
  io::PointTable sources_table;
  if (!collocated) {
    sources_table = io::read_point_csv(options.sources);
    if (sources_table.dim != targets.dim)
      throw Error("dimension mismatch: --input " + options.input + " has " + std::to_string(targets.dim) +
                  "-D points but --sources " + options.sources + " has " + std::to_string(sources_table.dim) + "-D points");
  }
  const io::PointTable& sources = collocated ? targets : sources_table;
  const int dim = targets.dim;
  const int nt = static_cast<int>(targets.rows);

  summary.points = nt;
  summary.sources = static_cast<long>(sources.rows);
  summary.collocated = collocated;
  summary.dim = dim;
  summary.scaling = options.scaling;
  summary.blend = options.scaling == Scaling::anisotropic ? blend : 0.0;
  summary.default_radius = !options.radius;
  summary.radius = summary.default_radius
                       ? default_radius_factor * median_nearest_spacing(sources, collocated ? "--input " + options.input
                                                                                          : "--sources " + options.sources)
                       : *options.radius;
  detail::require_distinct(targets, "--input " + options.input);
  if (!collocated) detail::require_distinct(sources, "--sources " + options.sources);

  Space space;
  const auto tx = detail::to_device(targets.x, targets.rows, dim, "hullpoint::neighbors::targets_x");
  const auto sx = collocated ? tx : detail::to_device(sources.x, sources.rows, dim, "hullpoint::neighbors::sources_x");
  const auto candidates = radius_candidates(space, tx, sx, summary.radius, collocated);

  int most = 0;
  {
    const auto offsets = candidates.offsets;
    Kokkos::parallel_reduce(
        "hullpoint::neighbors::most_candidates", Kokkos::RangePolicy<Space>(space, 0, nt),
        KOKKOS_LAMBDA(int i, int& m) { m = offsets(i + 1) - offsets(i) > m ? offsets(i + 1) - offsets(i) : m; },
        Kokkos::Max<int>(most));
  }
  if (most > max_candidates) {
    const auto offsets = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), candidates.offsets);
    int i = 0;
    while (offsets(i + 1) - offsets(i) != most) ++i;
    throw Error(std::string(summary.default_radius ? "the default radius " : "--radius ") +
                detail::format(summary.radius) + " is too large: point " + std::to_string(i) + " (line " +
                std::to_string(targets.line[i]) + " of " + options.input + ") has " + std::to_string(most) +
                " candidates, the hull selection takes at most " + std::to_string(max_candidates) +
                " (pass a smaller --radius)");
  }
  summary.candidates_mean = nt ? static_cast<double>(candidates.nnz()) / nt : 0.0;

  InteriorHullInputs<Mem> inputs;
  if (targets.has_boundary()) {
    inputs.target_flags = FlagView<Mem>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "hullpoint::neighbors::flags"), nt);
    auto h = Kokkos::create_mirror_view(inputs.target_flags);
    for (int i = 0; i < nt; ++i) h(i) = targets.boundary[i] ? flags::boundary : flags::none;
    Kokkos::deep_copy(inputs.target_flags, h);
    // Collocation has no shielding: boundary particles are ordinary
    // candidates there (METHOD 2.5).
    if (!collocated) {
      const auto near = radius_candidates(space, tx, tx, summary.radius, true);
      inputs.shielding = build_neighbor_list(space, nt, detail::CountBoundaryNear{near, inputs.target_flags},
                                             detail::FillBoundaryNear{near, inputs.target_flags},
                                             "hullpoint::neighbors::shielding");
    }
  }
  if (targets.has_normals())
    inputs.outward_normals = detail::to_device(targets.normals, targets.rows, dim, "hullpoint::neighbors::normals");

  // First selection isotropic; the anisotropic mode repeats it once with
  // the anisotropy tensor of that first result (METHOD 2.2, first step).
  InteriorHullParams params;
  params.blend = 0.0;
  NeighborList<Mem> neighbors;
  select_interior_hull<max_candidates>(space, tx, sx, candidates, params, inputs, neighbors);
  if (options.scaling == Scaling::anisotropic) {
    params.blend = blend;
    inputs.previous = neighbors;
    NeighborList<Mem> second;
    select_interior_hull<max_candidates>(space, tx, sx, candidates, params, inputs, second);
    neighbors = second;
  }

  const auto host = NeighborList<Kokkos::HostSpace>{
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), neighbors.offsets),
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), neighbors.indices),
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), neighbors.status)};
  for (int i = 0; i < nt; ++i)
    if (host.status(i) & neighbor_status::errors)
      throw Error("point " + std::to_string(i) + " (line " + std::to_string(targets.line[i]) + " of " + options.input +
                  "): neighbor selection failed with status " + neighbor_status::describe(host.status(i)));

  summary.neighbors_min = nt ? host.count(0) : 0;
  for (int i = 0; i < nt; ++i) {
    summary.neighbors_min = std::min(summary.neighbors_min, host.count(i));
    summary.neighbors_max = std::max(summary.neighbors_max, host.count(i));
    const std::uint32_t s = host.status(i);
    summary.status_ok += s == neighbor_status::ok;
    for (std::size_t b = 0; b < summary.status_bits.size(); ++b) summary.status_bits[b] += (s >> b) & 1u;
  }
  summary.neighbors_mean = nt ? static_cast<double>(host.nnz()) / nt : 0.0;

  // A killed earlier run's half-written output, under its temporary name.
  const auto folder = std::filesystem::path(options.output).parent_path();
  io::remove_stale_temporaries(folder.empty() ? std::filesystem::path(".") : folder);
  write_pair_csv(options.output, host);
  summary.seconds = timer.seconds();
  return summary;
}

}  // namespace hullpoint::apps
