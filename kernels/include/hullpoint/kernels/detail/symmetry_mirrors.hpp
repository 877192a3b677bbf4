#pragma once
// Mirror images of the velocity neighbours of stress points that lie on
// symmetry planes (METHOD.md 2.5, 2.6 fallback 1, 7): the hull selects with
// the mirrored candidates but stores only real points, and "mirror images
// are used in the fit of (3) but are not stored as neighbours". Without them
// a stress point on a plane fits its velocity from one side only; the corner
// of two (three) planes keeps a single velocity neighbour, whose rank-1 fit
// gives a wrong L (a spurious shear and half the compression), and so a
// wrong density next to the planes that drives a transverse flow.
//
// The augmented velocity set holds the n_v real points, then one slot per
// (stress point, reflection, real neighbour): x_a -> -x_a and u_a -> -u_a
// for each reflected axis a (the planes are x_a = 0). The augmented list is
// the real stress -> velocity list with those slots appended to the rows of
// the stress points flagged on a plane (every nonempty subset of its planes,
// so a corner gets the 3 (7) images of the symmetric extension). Rows of
// other stress points are unchanged, so interior results do not change.

#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/core/particle_flags.hpp>
#include <hullpoint/core/views.hpp>

#include <cstdint>
#include <string>

namespace hullpoint::detail {

template <class Mem>
struct SymmetryMirrors {
  NeighborList<Mem> list;         // stress -> augmented velocity set
  Kokkos::View<int*, Mem> source; // mirror slot -> real velocity point
  Kokkos::View<int*, Mem> axes;   // mirror slot -> reflected axes (bit a: x_a -> -x_a)
  VectorView<Mem> x, u;           // augmented positions and velocities (n_v + n_m, dim)
  int n_v = 0;
  int n_m = 0;
};

// Axes a with a symmetry plane x_a = 0 that stress point flag f lies on.
template <int Dim>
KOKKOS_INLINE_FUNCTION int mirror_axes(std::uint32_t f, std::uint32_t planes) {
  int m = 0;
  for (int a = 0; a < Dim; ++a)
    if (f & planes & flags::symmetry(a)) m |= 1 << a;
  return m;
}

KOKKOS_INLINE_FUNCTION int reflections(int axes) {
  int k = 0;
  for (int g = 1; g < 8; ++g)
    if ((g & ~axes) == 0 && (g & axes)) ++k;
  return k;  // 2^popcount(axes) - 1
}

// Builds the augmented list from the real one; positions and velocities
// are filled by update_symmetry_mirrors.
template <int Dim, class ExecSpace, class Mem, class Flags>
void build_symmetry_mirrors(const ExecSpace& space, const NeighborList<Mem>& real, const Flags& flags,
                            std::uint32_t planes, int n_v, SymmetryMirrors<Mem>& m) {
  const int n_s = real.size();
  const std::string l = "hullpoint::dual_hydro::mirrors";
  NeighborList<Mem> aug;
  aug.offsets = Kokkos::View<int*, Mem>(Kokkos::view_alloc(space, l + "::offsets"), n_s + 1);
  aug.status = real.status;
  const auto off = aug.offsets, roff = real.offsets, ridx = real.indices;
  Kokkos::parallel_for(
      "hullpoint::dual_hydro::mirrors::count", Kokkos::RangePolicy<ExecSpace>(space, 0, n_s), KOKKOS_LAMBDA(int i) {
        const int deg = roff(i + 1) - roff(i);
        off(i + 1) = deg * (1 + reflections(mirror_axes<Dim>(flags(i), planes)));
      });
  int total = 0;
  Kokkos::parallel_scan(
      "hullpoint::dual_hydro::mirrors::scan", Kokkos::RangePolicy<ExecSpace>(space, 0, n_s + 1),
      KOKKOS_LAMBDA(int i, int& partial, bool final) {
        partial += (i == 0) ? 0 : off(i);
        if (final) off(i) = partial;
      },
      total);
  const int n_m = total - real.nnz();
  aug.indices = Kokkos::View<int*, Mem>(Kokkos::view_alloc(space, Kokkos::WithoutInitializing, l + "::indices"),
                                        static_cast<std::size_t>(total));
  if (m.source.extent(0) != static_cast<std::size_t>(n_m)) {
    m.source = Kokkos::View<int*, Mem>(Kokkos::view_alloc(space, Kokkos::WithoutInitializing, l + "::source"), n_m);
    m.axes = Kokkos::View<int*, Mem>(Kokkos::view_alloc(space, Kokkos::WithoutInitializing, l + "::axes"), n_m);
  }
  if (m.x.extent(0) != static_cast<std::size_t>(n_v + n_m)) {
    m.x = VectorView<Mem>(Kokkos::view_alloc(space, Kokkos::WithoutInitializing, l + "::x"), n_v + n_m, Dim);
    m.u = VectorView<Mem>(Kokkos::view_alloc(space, Kokkos::WithoutInitializing, l + "::u"), n_v + n_m, Dim);
  }
  const auto idx = aug.indices, source = m.source, axes_out = m.axes;
  Kokkos::parallel_for(
      "hullpoint::dual_hydro::mirrors::fill", Kokkos::RangePolicy<ExecSpace>(space, 0, n_s), KOKKOS_LAMBDA(int i) {
        const int deg = roff(i + 1) - roff(i);
        const int base = off(i);
        const int mirror_base = off(i) - roff(i);  // mirror slots of the rows before i
        for (int k = 0; k < deg; ++k) idx(base + k) = ridx(roff(i) + k);
        const int axes = mirror_axes<Dim>(flags(i), planes);
        int r = 0;
        for (int g = 1; g < 8; ++g) {
          if ((g & ~axes) != 0 || !(g & axes)) continue;
          for (int k = 0; k < deg; ++k) {
            const int slot = mirror_base + r * deg + k;
            idx(base + (r + 1) * deg + k) = n_v + slot;
            source(slot) = ridx(roff(i) + k);
            axes_out(slot) = g;
          }
          ++r;
        }
      });
  m.list = aug;
  m.n_v = n_v;
  m.n_m = n_m;
}

// Positions and velocities of the augmented set from the real points.
template <int Dim, class ExecSpace, class Mem, class VX, class VU>
void update_symmetry_mirrors(const ExecSpace& space, SymmetryMirrors<Mem>& m, const VX& vx, const VU& vu) {
  const auto x = m.x, u = m.u;  // (one auto per type: nvcc insists)
  const auto source = m.source, axes = m.axes;
  const int n_v = m.n_v;
  Kokkos::parallel_for(
      "hullpoint::dual_hydro::mirrors::update", Kokkos::RangePolicy<ExecSpace>(space, 0, n_v + m.n_m),
      KOKKOS_LAMBDA(int p) {
        const int j = p < n_v ? p : source(p - n_v);
        const int g = p < n_v ? 0 : axes(p - n_v);
        for (int a = 0; a < Dim; ++a) {
          const double s = (g & (1 << a)) ? -1.0 : 1.0;
          x(p, a) = s * vx(j, a);
          u(p, a) = s * vu(j, a);
        }
      });
}

// A velocity-point tensor field (n_v, ncomp; L layout, a * Dim + b) on the
// augmented set (n_v + n_m, ncomp): a reflection of the axes g maps T_ab to
// s_a s_b T_ab; the rz hoop entry (index Dim * Dim) is unchanged.
template <int Dim, class ExecSpace, class Mem, class TV, class TA>
void mirror_tensor_field(const ExecSpace& space, const SymmetryMirrors<Mem>& m, const TV& real,
                         const TA& augmented) {
  const auto source = m.source, axes = m.axes;
  const int n_v = m.n_v, ncomp = static_cast<int>(real.extent(1));
  Kokkos::parallel_for(
      "hullpoint::dual_hydro::mirrors::tensor", Kokkos::RangePolicy<ExecSpace>(space, 0, n_v + m.n_m),
      KOKKOS_LAMBDA(int p) {
        const int j = p < n_v ? p : source(p - n_v);
        const int g = p < n_v ? 0 : axes(p - n_v);
        for (int k = 0; k < ncomp; ++k) {
          const int a = k / Dim, b = k % Dim;
          const bool flip = k < Dim * Dim && (((g >> a) ^ (g >> b)) & 1);
          augmented(p, k) = flip ? -real(j, k) : real(j, k);
        }
      });
}

}  // namespace hullpoint::detail
