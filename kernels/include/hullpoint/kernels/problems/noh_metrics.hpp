#pragma once
// Figures of merit of a Noh run (METHOD.md 8.2, acceptance metrics), as host
// functions over a per-stress-point profile:
//   shock radius: where the computed density crosses the mean of the exact
//     plateau and pre-shock densities (40 for the spherical gamma = 5/3 case),
//     over all points and along each symmetry axis and the diagonal;
//   plateau density: mean over 0.25 r_s < R < 0.75 r_s (r_s exact);
//   density L1 / L2 / Linf errors against the exact solution over R < 1.5 r_s.
// Mass and energy of a dual state: dual_totals.hpp.
// Host only; a profile is built from the stress points (any memory space).

#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/particles.hpp>
#include <hullpoint/kernels/problems/noh_exact.hpp>

#include <Kokkos_Core.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <string>
#include <type_traits>
#include <vector>

namespace hullpoint::noh {

// Per stress point, host, row-major positions.
struct Profile {
  int dim = 0;
  std::vector<double> x;         // (n, dim) row-major
  std::vector<double> radius;    // R = |x|
  std::vector<double> density;
  std::vector<double> pressure;
  std::vector<double> energy;    // specific internal energy
  std::vector<double> velocity;  // radial component u . x / |x| (0 at the origin)
  std::vector<double> volume;    // weights of the error norms; empty: uniform
  std::size_t size() const { return radius.size(); }
};

template <int Dim, class Mem>
Profile make_profile(const StressPoints<Dim, Mem>& sp) {
  ScopedRegion region("hullpoint::noh::make_profile");
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sp.x);
  auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sp.u);
  auto rho = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sp.rho);
  auto p = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sp.p);
  auto e = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sp.e);
  auto vol = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sp.volume);
  const std::size_t n = x.extent(0);
  Profile out;
  out.dim = Dim;
  out.x.resize(n * Dim);
  for (std::size_t i = 0; i < n; ++i) {
    double r2 = 0.0, ur = 0.0;
    for (int a = 0; a < Dim; ++a) {
      out.x[i * Dim + a] = x(i, a);
      r2 += x(i, a) * x(i, a);
      ur += u(i, a) * x(i, a);
    }
    const double R = std::sqrt(r2);
    out.radius.push_back(R);
    out.velocity.push_back(R > 0.0 ? ur / R : 0.0);
    out.density.push_back(rho(i));
    out.pressure.push_back(p(i));
    out.energy.push_back(e(i));
    out.volume.push_back(vol(i));
  }
  return out;
}

// Density midway between the exact plateau and the exact pre-shock density.
inline double shock_threshold(const Exact& exact) {
  return 0.5 * (exact.post_shock_density() + exact.pre_shock_density());
}

// Radius of the crossing of `threshold` by density(radius): the r that
// misclassifies the fewest points (density >= threshold counted as inside r,
// below it as outside), the midpoint between the two points around it. One
// stray point moves it by at most one neighbour gap, and a low-density dip
// at the origin (wall heating) does not move it. 0 when no point is above
// the threshold; NaN for an empty profile.
inline double shock_radius(const std::vector<double>& radius, const std::vector<double>& density, double threshold) {
  const std::size_t n = radius.size();
  if (n == 0 || density.size() != n) return std::numeric_limits<double>::quiet_NaN();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return radius[a] < radius[b]; });
  // cost(k): points below the threshold among the k innermost, plus points
  // above it among the rest; the boundary sits after the k innermost.
  std::size_t above_total = 0;
  for (std::size_t i = 0; i < n; ++i) above_total += density[i] >= threshold;
  std::size_t best = above_total, best_first = 0, best_last = 0;
  std::size_t below_in = 0, above_in = 0;
  for (std::size_t k = 1; k <= n; ++k) {
    if (density[order[k - 1]] >= threshold) ++above_in;
    else ++below_in;
    const std::size_t cost = below_in + (above_total - above_in);
    if (cost < best) {
      best = cost;
      best_first = best_last = k;
    } else if (cost == best) {
      best_last = k;
    }
  }
  const auto gap_radius = [&](std::size_t k) {
    if (k == 0) return 0.0;
    if (k == n) return radius[order[n - 1]];
    return 0.5 * (radius[order[k - 1]] + radius[order[k]]);
  };
  return 0.5 * (gap_radius(best_first) + gap_radius(best_last));
}

inline double shock_radius(const Profile& profile, const Exact& exact) {
  return shock_radius(profile.radius, profile.density, shock_threshold(exact));
}

// Names of the coordinate axes of a geometry: "r", "z" in rz.
template <class Geometry>
std::vector<std::string> axis_names() {
  static_assert(is_geometry<Geometry>::value, "hullpoint: not a geometry tag");
  if constexpr (std::is_same_v<Geometry, Axisymmetric2D>) return {"r", "z"};
  else if constexpr (Geometry::dim == 2) return {"x", "y"};
  else return {"x", "y", "z"};
}

struct RayShock {
  std::string name;                // axis name, or "diagonal"
  std::vector<double> direction;   // unit vector
  double radius = 0.0;             // shock radius along the ray (NaN: no points)
  int points = 0;                  // stress points on the ray
};

// Shock radius along each axis and the diagonal (1, 1[, 1]) / sqrt(dim),
// from the stress points within `tolerance` of the ray (on the lattice,
// half a spacing picks exactly the points on it). Coordinate: x . n.
inline std::vector<RayShock> shock_radius_rays(const Profile& profile, double threshold, double tolerance,
                                               const std::vector<std::string>& axes) {
  const int d = profile.dim;
  std::vector<RayShock> rays;
  for (int a = 0; a <= d; ++a) {
    RayShock ray;
    ray.direction.assign(d, a < d ? 0.0 : 1.0 / std::sqrt(static_cast<double>(d)));
    if (a < d) ray.direction[a] = 1.0;
    ray.name = a < d ? (a < static_cast<int>(axes.size()) ? axes[a] : "axis" + std::to_string(a)) : "diagonal";
    std::vector<double> s, rho;
    for (std::size_t i = 0; i < profile.size(); ++i) {
      double along = 0.0, r2 = 0.0;
      for (int b = 0; b < d; ++b) {
        along += profile.x[i * d + b] * ray.direction[b];
        r2 += profile.x[i * d + b] * profile.x[i * d + b];
      }
      const double off = std::sqrt(std::max(r2 - along * along, 0.0));
      if (along >= 0.0 && off <= tolerance) {
        s.push_back(along);
        rho.push_back(profile.density[i]);
      }
    }
    ray.points = static_cast<int>(s.size());
    ray.radius = shock_radius(s, rho, threshold);
    rays.push_back(ray);
  }
  return rays;
}

struct PlateauDensity {
  double mean = 0.0;   // arithmetic mean of the computed density (NaN: no points)
  double exact = 0.0;  // exact plateau density
  int points = 0;
};

// Over 0.25 r_s < R < 0.75 r_s with the exact r_s(t): inside the plateau,
// away from the origin's wall heating and from the shock's smearing.
inline PlateauDensity plateau_density(const Profile& profile, const Exact& exact, double t) {
  const double rs = exact.shock_radius(t);
  PlateauDensity out;
  out.exact = exact.post_shock_density();
  double sum = 0.0;
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const double R = profile.radius[i];
    if (R > 0.25 * rs && R < 0.75 * rs) {
      sum += profile.density[i];
      ++out.points;
    }
  }
  out.mean = out.points > 0 ? sum / out.points : std::numeric_limits<double>::quiet_NaN();
  return out;
}

struct DensityErrors {
  double l1 = 0.0;    // sum w |err| / sum w
  double l2 = 0.0;    // sqrt(sum w err^2 / sum w)
  double linf = 0.0;  // max |err|
  int points = 0;
};

// Density error against the exact solution over R < radius_factor r_s(t),
// weighted by profile.volume (uniform when it is empty). NaN without points.
inline DensityErrors density_errors(const Profile& profile, const Exact& exact, double t, double radius_factor = 1.5) {
  const double limit = radius_factor * exact.shock_radius(t);
  const bool weighted = !profile.volume.empty();
  DensityErrors out;
  double w_sum = 0.0, l1 = 0.0, l2 = 0.0;
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const double R = profile.radius[i];
    if (!(R < limit)) continue;
    const double w = weighted ? profile.volume[i] : 1.0;
    const double err = std::abs(profile.density[i] - exact.density(R, t));
    w_sum += w;
    l1 += w * err;
    l2 += w * err * err;
    out.linf = std::max(out.linf, err);
    ++out.points;
  }
  if (out.points == 0 || !(w_sum > 0)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.l1 = out.l2 = out.linf = nan;
    return out;
  }
  out.l1 = l1 / w_sum;
  out.l2 = std::sqrt(l2 / w_sum);
  return out;
}

}  // namespace hullpoint::noh
