#pragma once
// Host-side checks of the stress-update entry points: View ranks, extents
// and writability, the time step and the strength parameters, with messages
// that name the argument.

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/format_number.hpp>
#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/views.hpp>
#include <hullpoint/kernels/materials/j2_plasticity.hpp>

#include <cmath>
#include <cstddef>
#include <string>
#include <type_traits>

namespace hullpoint::detail {

// v must be (n) or (n, ncomp); an optional View may also be empty.
template <class View>
void check_stress_update_view(const View& v, std::size_t n, std::size_t ncomp, const std::string& what,
                              const char* name, bool optional = false) {
  if (optional && v.extent(0) == 0) return;
  if (v.extent(0) != n || (View::rank > 1 && v.extent(1) != ncomp))
    throw Error(what + ": " + name + " is (" + std::to_string(v.extent(0)) +
                (View::rank > 1 ? ", " + std::to_string(v.extent(1)) : std::string()) + "), expected (" +
                std::to_string(n) + (View::rank > 1 ? ", " + std::to_string(ncomp) : std::string()) + ")" +
                (optional ? " or empty" : ""));
}

template <class View>
constexpr bool writable_view() {
  return !std::is_const<typename View::value_type>::value;
}

inline void check_time_step(double dt, const std::string& what) {
  if (!(std::isfinite(dt) && dt > 0.0)) throw Error(what + ": dt = " + format_number(dt) + " must be finite and > 0");
}

template <class Flow>
void check_strength(const J2Plasticity<Flow>& m, const std::string& what) {
  auto positive = [&](const char* name, double v) {
    if (!(std::isfinite(v) && v > 0.0))
      throw Error(what + ": J2Plasticity::" + name + " = " + format_number(v) + " must be finite and > 0");
  };
  positive("G", m.G);
  positive("c_p", m.c_p);
  positive("tolerance", m.tolerance);
  if (!(std::isfinite(m.chi) && m.chi >= 0.0))
    throw Error(what + ": J2Plasticity::chi = " + format_number(m.chi) + " must be finite and >= 0");
  if (m.max_iterations < 1)
    throw Error(what + ": J2Plasticity::max_iterations = " + std::to_string(m.max_iterations) + " must be >= 1");
}

inline void check_strength(const NoStrength&, const std::string&) {}

template <class Flow>
bool needs_velocity_gradient(const J2Plasticity<Flow>& m) {
  return m.mapping == ReturnMapping::explicit_yield;
}
inline bool needs_velocity_gradient(const NoStrength&) { return false; }

}  // namespace hullpoint::detail
