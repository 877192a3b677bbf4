#pragma once
// View aliases for structure-of-arrays particle data, and the accessibility
// check every kernel entry point makes on its arguments.

#include <Kokkos_Core.hpp>

#include <cstdint>
#include <type_traits>

namespace hullpoint {

template <class Mem>
using ScalarView = Kokkos::View<double*, Kokkos::LayoutLeft, Mem>;
// (n, Dim) positions or velocities; (n, ncomp) packed symmetric tensors.
template <class Mem>
using VectorView = Kokkos::View<double**, Kokkos::LayoutLeft, Mem>;
template <class Mem>
using TensorView = Kokkos::View<double**, Kokkos::LayoutLeft, Mem>;
template <class Mem>
using FlagView = Kokkos::View<std::uint32_t*, Kokkos::LayoutLeft, Mem>;
template <class Mem>
using IndexView = Kokkos::View<int*, Kokkos::LayoutLeft, Mem>;

// Host storage wrapped without a copy: what a host code hands in.
using UnmanagedHostVectorView =
    Kokkos::View<double**, Kokkos::LayoutLeft, Kokkos::HostSpace, Kokkos::MemoryTraits<Kokkos::Unmanaged>>;
using UnmanagedHostScalarView =
    Kokkos::View<double*, Kokkos::LayoutLeft, Kokkos::HostSpace, Kokkos::MemoryTraits<Kokkos::Unmanaged>>;

template <class ExecSpace, class View>
constexpr bool accessible_from() {
  return Kokkos::SpaceAccessibility<ExecSpace, typename View::memory_space>::accessible;
}

}  // namespace hullpoint

// Use at the top of every kernel entry point, once per View argument.
#define HULLPOINT_ASSERT_ACCESSIBLE(ExecSpace, View)                                   \
  static_assert(::hullpoint::accessible_from<ExecSpace, std::decay_t<View>>(),         \
                "hullpoint: View " #View " is not accessible from the execution space")
