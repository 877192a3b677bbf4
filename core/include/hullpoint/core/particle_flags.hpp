#pragma once
// Per-particle membership bits: boundary layers and symmetry planes.

#include <Kokkos_Macros.hpp>

#include <cstdint>

namespace hullpoint {

namespace flags {
constexpr std::uint32_t none = 0u;
constexpr std::uint32_t boundary = 1u << 0;      // on a boundary layer (free surface, wall or plane)
constexpr std::uint32_t free_surface = 1u << 1;  // traction-free boundary
constexpr std::uint32_t symmetry_x = 1u << 2;    // on the plane x = 0 (the axis r = 0 in rz)
constexpr std::uint32_t symmetry_y = 1u << 3;    // on the plane y = 0 (z = 0 in rz)
constexpr std::uint32_t symmetry_z = 1u << 4;    // on the plane z = 0 (3D)

// Symmetry bit of the plane normal to axis a.
KOKKOS_INLINE_FUNCTION constexpr std::uint32_t symmetry(int a) { return symmetry_x << a; }
}  // namespace flags

}  // namespace hullpoint
