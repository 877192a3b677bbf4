#pragma once
// Checks that turn a bad particle into a clear error: the step, the particle
// and the quantity are named (kernels only flag; the host side reports).

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/neighbor_list.hpp>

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

}  // namespace hullpoint::detail
