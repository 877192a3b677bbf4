#pragma once
// Copies of whole point sets into another memory space: a problem set-up
// fills host sets point by point, then moves them where the kernels run.

#include <hullpoint/core/particles.hpp>

#include <Kokkos_Core.hpp>

#include <string>

namespace hullpoint {

// A new set in memory space Mem holding every field of `from`; the copies
// are queued on `space` (fence before `from` goes away).
template <class Mem, class ExecSpace, int Dim, class FromMem>
StressPoints<Dim, Mem> copy_points(const ExecSpace& space, const StressPoints<Dim, FromMem>& from,
                                   const std::string& prefix) {
  StressPoints<Dim, Mem> to(from.size(), static_cast<int>(from.S.extent(1)), prefix);
  Kokkos::deep_copy(space, to.x, from.x);
  Kokkos::deep_copy(space, to.u, from.u);
  Kokkos::deep_copy(space, to.rho, from.rho);
  Kokkos::deep_copy(space, to.e, from.e);
  Kokkos::deep_copy(space, to.p, from.p);
  Kokkos::deep_copy(space, to.c, from.c);
  Kokkos::deep_copy(space, to.S, from.S);
  Kokkos::deep_copy(space, to.eps_p, from.eps_p);
  Kokkos::deep_copy(space, to.T, from.T);
  Kokkos::deep_copy(space, to.volume, from.volume);
  Kokkos::deep_copy(space, to.mass, from.mass);
  Kokkos::deep_copy(space, to.flags, from.flags);
  return to;
}

template <class Mem, class ExecSpace, int Dim, class FromMem>
VelocityPoints<Dim, Mem> copy_points(const ExecSpace& space, const VelocityPoints<Dim, FromMem>& from,
                                     const std::string& prefix) {
  VelocityPoints<Dim, Mem> to(from.size(), prefix);
  Kokkos::deep_copy(space, to.x, from.x);
  Kokkos::deep_copy(space, to.u, from.u);
  Kokkos::deep_copy(space, to.mass, from.mass);
  Kokkos::deep_copy(space, to.flags, from.flags);
  return to;
}

}  // namespace hullpoint
