#pragma once
// Checks that turn a bad particle into a clear error: the step, the particle
// and the quantity are named (kernels only flag; the host side reports).

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/core/particle_flags.hpp>

#include <cstdint>
#include <cstdio>
#include <string>

namespace hullpoint::detail {

// Smallest index i in [0, n) with bad(i), or -1.
template <class ExecSpace, class Pred>
int first_bad(const ExecSpace& space, int n, const Pred& bad) {
  int first = n;
  Kokkos::parallel_reduce(
      "hullpoint::first_bad", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, int& m) {
        if (bad(i) && i < m) m = i;
      },
      Kokkos::Min<int>(first));
  return first < n ? first : -1;
}

template <class ExecSpace, class Status>
void require_fit(const ExecSpace& space, const Status& status, const std::string& at, const char* who,
                 const char* what) {
  const int i = first_bad(space, static_cast<int>(status.extent(0)),
                          KOKKOS_LAMBDA(int k) { return (status(k) & neighbor_status::not_finite) != 0u; });
  if (i >= 0) throw Error(at + ": " + who + " " + std::to_string(i) + ": " + what + " is not finite");
}

template <class View>
double host_value(const View& v, int i) {
  double x = 0.0;
  Kokkos::deep_copy(Kokkos::View<double, Kokkos::HostSpace>(&x), Kokkos::subview(v, i));
  return x;
}

template <class ExecSpace, class View>
void require_positive(const ExecSpace& space, const View& v, const std::string& at, const char* who,
                      const char* what) {
  const int i = first_bad(space, static_cast<int>(v.extent(0)), KOKKOS_LAMBDA(int k) { return !(v(k) > 0.0); });
  if (i >= 0)
    throw Error(at + ": " + who + " " + std::to_string(i) + ": " + what + " = " + std::to_string(host_value(v, i)) +
                " is not positive");
}

template <class ExecSpace, class View>
void require_finite_rows(const ExecSpace& space, const View& v, const std::string& at, const char* who,
                         const char* what) {
  const int cols = static_cast<int>(v.extent(1));
  const int i = first_bad(
      space, static_cast<int>(v.extent(0)), KOKKOS_LAMBDA(int k) {
        bool ok = true;
        for (int a = 0; a < cols; ++a) ok = ok && math::isfinite(v(k, a));
        return !ok;
      });
  if (i >= 0) throw Error(at + ": " + who + " " + std::to_string(i) + ": " + what + " is not finite");
}

template <class ExecSpace, class View>
void require_finite(const ExecSpace& space, const View& v, const std::string& at, const char* who, const char* what) {
  const int i = first_bad(space, static_cast<int>(v.extent(0)), KOKKOS_LAMBDA(int k) { return !math::isfinite(v(k)); });
  if (i >= 0) throw Error(at + ": " + who + " " + std::to_string(i) + ": " + what + " is not finite");
}

// The fields a step evolves: finite everywhere, density positive.
template <class Geometry, class ExecSpace, class State>
void require_valid_state(const ExecSpace& space, const State& y, const std::string& at) {
  require_finite_rows(space, y.velocity.x, at, "velocity point", "position");
  require_finite_rows(space, y.velocity.u, at, "velocity point", "velocity");
  require_finite_rows(space, y.stress.x, at, "stress point", "position");
  require_positive(space, y.stress.rho, at, "stress point", "density");
  require_finite(space, y.stress.e, at, "stress point", "specific internal energy");
  require_finite_rows(space, y.stress.S, at, "stress point", "deviatoric stress");
}

// A symmetry plane x_a = 0 bounds the domain: the fits mirror neighbours
// across it assuming every point lies on the side x_a >= 0, so a point
// beyond it has left the domain. Points on a plane stay on it exactly (their
// u_a is set to 0), so the tolerance only absorbs the rounding of points
// that approach a plane: relative to the state's extent (the largest |x_a|,
// the scale of the coordinates' rounding), far above rounding and far below
// a spacing.
constexpr double plane_crossing_tolerance = 1e-9;

template <class ExecSpace, class View>
double max_abs_coordinate(const ExecSpace& space, const View& x) {
  const int cols = static_cast<int>(x.extent(1));
  double m = 0.0;
  Kokkos::parallel_reduce(
      "hullpoint::max_abs_coordinate", Kokkos::RangePolicy<ExecSpace>(space, 0, static_cast<int>(x.extent(0))),
      KOKKOS_LAMBDA(int k, double& v) {
        for (int a = 0; a < cols; ++a) v = math::max(v, math::abs(x(k, a)));
      },
      Kokkos::Max<double>(m));
  return m;
}

inline std::string short_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

template <class ExecSpace, class View>
void require_inside_planes(const ExecSpace& space, const View& x, std::uint32_t planes, double tol,
                           const std::string& at, const char* who) {
  const int cols = static_cast<int>(x.extent(1));
  for (int a = 0; a < cols; ++a) {
    if (!(planes & flags::symmetry(a))) continue;
    const int i = first_bad(space, static_cast<int>(x.extent(0)), KOKKOS_LAMBDA(int k) { return x(k, a) < -tol; });
    if (i < 0) continue;
    const std::string axis = "x_" + std::to_string(a);
    throw Error(at + ": " + who + " " + std::to_string(i) + ": position " + axis + " = " +
                short_number(host_value(Kokkos::subview(x, Kokkos::ALL, a), i)) +
                " left the domain through the symmetry plane " + axis + " = 0");
  }
}

// No point on the wrong side of a plane of `planes` (bits flags::symmetry(a)).
template <class ExecSpace, class State>
void require_inside_domain(const ExecSpace& space, const State& y, std::uint32_t planes, const std::string& at) {
  if (planes == flags::none) return;
  const double extent = math::max(max_abs_coordinate(space, y.velocity.x), max_abs_coordinate(space, y.stress.x));
  const double tol = plane_crossing_tolerance * extent;
  require_inside_planes(space, y.velocity.x, planes, tol, at, "velocity point");
  require_inside_planes(space, y.stress.x, planes, tol, at, "stress point");
}

// The smallest of the points' own limits: limit(i, dt) lowers dt to point
// i's limit (ViscousTimeStepKernel, HourglassStepLimit); points without one
// keep `none`, which is also the result for no points.
template <class ExecSpace, class Limit>
double least_limit(const ExecSpace& space, int n, const Limit& limit, double none) {
  double least = none;
  if (n == 0) return least;
  Kokkos::parallel_reduce(
      "hullpoint::least_limit", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int k, double& m) {
        double dt = none;
        limit(k, dt);
        m = math::min(m, dt);
      },
      Kokkos::Min<double>(least));
  return least;
}

// The smallest index of the points whose own limit is the least: the
// particle behind a collapsing time step.
template <class ExecSpace, class Limit>
int smallest_limit_point(const ExecSpace& space, int n, const Limit& limit, double none) {
  const double least = least_limit(space, n, limit, none);
  return first_bad(space, n, KOKKOS_LAMBDA(int k) {
    double dt = none;
    limit(k, dt);
    return dt <= least;
  });
}

}  // namespace hullpoint::detail
