#pragma once
// Totals over the two point sets of a dual state, on the host: masses and
// internal energy on the stress points, kinetic energy and axial momentum on
// the velocity points (which carry the motion). The apps' summaries and the
// conservation checks read them.

#include <hullpoint/core/particles.hpp>

#include <Kokkos_Core.hpp>

#include <cstddef>

namespace hullpoint {

// The sum of a rank-1 View's entries.
template <class View>
double sum_of(const View& v) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  double sum = 0.0;
  for (std::size_t i = 0; i < h.extent(0); ++i) sum += h(i);
  return sum;
}

template <int Dim, class Mem>
double total_mass(const StressPoints<Dim, Mem>& sp) {
  return sum_of(sp.mass);
}

// sum m e over the stress points.
template <int Dim, class Mem>
double internal_energy(const StressPoints<Dim, Mem>& sp) {
  auto m = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sp.mass);
  auto e = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sp.e);
  double sum = 0.0;
  for (std::size_t i = 0; i < m.extent(0); ++i) sum += m(i) * e(i);
  return sum;
}

// sum m |u|^2 / 2 over the velocity points.
template <int Dim, class Mem>
double kinetic_energy(const VelocityPoints<Dim, Mem>& vp) {
  auto m = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), vp.mass);
  auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), vp.u);
  double sum = 0.0;
  for (std::size_t i = 0; i < m.extent(0); ++i) {
    double u2 = 0.0;
    for (int a = 0; a < Dim; ++a) u2 += u(i, a) * u(i, a);
    sum += 0.5 * m(i) * u2;
  }
  return sum;
}

template <int Dim, class Mem>
double total_energy(const StressPoints<Dim, Mem>& sp, const VelocityPoints<Dim, Mem>& vp) {
  return internal_energy(sp) + kinetic_energy(vp);
}

// sum m u_z over the velocity points (z the last axis).
template <int Dim, class Mem>
double axial_momentum(const VelocityPoints<Dim, Mem>& vp) {
  auto m = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), vp.mass);
  auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), vp.u);
  double sum = 0.0;
  for (std::size_t i = 0; i < m.extent(0); ++i) sum += m(i) * u(i, Dim - 1);
  return sum;
}

}  // namespace hullpoint
