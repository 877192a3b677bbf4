#include "spacing.hpp"

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/views.hpp>
#include <hullpoint/kernels/candidate_search.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace hullpoint::apps {

double median_nearest_spacing(const io::PointTable& points, const std::string& what) {
  const int n = static_cast<int>(points.rows);
  const int dim = points.dim;
  if (n < 2)
    throw Error("cannot derive a default --radius from " + what + ": it has " + std::to_string(n) +
                " point; the nearest spacing needs 2 or more (pass --radius)");

  // Guess of the spacing from the bounding box, over the axes it spans.
  double log_volume = 0.0;  // in logs: a box of 1e200 per side must not overflow
  int spanned = 0;
  for (int a = 0; a < dim; ++a) {
    const auto begin = points.x.begin() + static_cast<long>(a) * n;
    const auto [lo, hi] = std::minmax_element(begin, begin + n);
    if (*hi > *lo) {
      log_volume += std::log(*hi - *lo);
      ++spanned;
    }
  }
  if (spanned == 0)
    throw Error("cannot derive a default --radius from " + what + ": all its points coincide (pass --radius)");
  double radius = 0.25 * std::exp((log_volume - std::log(static_cast<double>(n))) / spanned);

  // The host search runs on the table's own storage (no copy). Grow the
  // radius until more than half the points see another: the lower median
  // of the nearest distances is then exact.
  using Host = Kokkos::DefaultHostExecutionSpace;
  Kokkos::View<const double**, Kokkos::LayoutLeft, Kokkos::HostSpace, Kokkos::MemoryTraits<Kokkos::Unmanaged>> x(
      points.x.data(), n, dim);
  const std::size_t median = static_cast<std::size_t>(n - 1) / 2;
  std::vector<double> nearest(n);
  for (int attempt = 0; attempt < 2100; ++attempt, radius *= 2.0) {
    // The box's side, the search radius or the squared distances overflow.
    if (!std::isfinite(radius))
      throw Error("cannot derive a default --radius from " + what +
                  ": its points spread past the range of doubles (pass --radius)");
    const auto candidates = radius_candidates(Host(), x, x, radius, true);
    std::size_t found = 0;
    for (int i = 0; i < n; ++i) {
      double best = std::numeric_limits<double>::infinity();
      for (int k = candidates.offsets(i); k < candidates.offsets(i + 1); ++k) {
        const int j = candidates.indices(k);
        double d2 = 0.0;
        for (int a = 0; a < dim; ++a) d2 += (x(j, a) - x(i, a)) * (x(j, a) - x(i, a));
        best = std::min(best, std::sqrt(d2));
      }
      nearest[i] = best;
      found += std::isfinite(best);
    }
    if (found > median) {
      std::nth_element(nearest.begin(), nearest.begin() + static_cast<long>(median), nearest.end());
      const double spacing = nearest[median];
      if (!(spacing > 0.0))
        throw Error("cannot derive a default --radius from " + what +
                    ": the median nearest spacing is 0 (most points coincide with another; pass --radius)");
      return spacing;
    }
  }
  throw Error("cannot derive a default --radius from " + what + " (pass --radius)");
}

}  // namespace hullpoint::apps
