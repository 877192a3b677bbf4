#pragma once
// Shielding points of boundary stress points (METHOD.md N8): the boundary
// stress points reached by the walk s -> v -> s', as stress-point indices.
// Interior stress points get an empty row.

#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/core/particle_flags.hpp>

namespace hullpoint::detail {

template <class Mem, class Flags>
struct ShieldingWalk {
  NeighborList<Mem> s2v, v2s;
  Flags flags;

  // Calls f(s') once per distinct boundary stress point s' != s reached
  // through the velocity neighbors of s. Distinctness by a linear scan over
  // earlier visits: rows are short (a few dozen).
  template <class F>
  KOKKOS_INLINE_FUNCTION void for_each(int s, F&& f) const {
    if (!(flags(s) & flags::boundary)) return;
    for (int a = s2v.offsets(s); a < s2v.offsets(s + 1); ++a) {
      const int v = s2v.indices(a);
      for (int b = v2s.offsets(v); b < v2s.offsets(v + 1); ++b) {
        const int t = v2s.indices(b);
        if (t == s || !(flags(t) & flags::boundary) || seen_before(s, a, b, t)) continue;
        f(t);
      }
    }
  }

 private:
  KOKKOS_INLINE_FUNCTION bool seen_before(int s, int a_now, int b_now, int t) const {
    for (int a = s2v.offsets(s); a <= a_now; ++a) {
      const int v = s2v.indices(a);
      const int b_end = (a == a_now) ? b_now : v2s.offsets(v + 1);
      for (int b = v2s.offsets(v); b < b_end; ++b)
        if (v2s.indices(b) == t) return true;
    }
    return false;
  }
};

template <class ExecSpace, class Mem, class Flags>
NeighborList<Mem> boundary_shielding(const ExecSpace& space, const NeighborList<Mem>& s2v,
                                     const NeighborList<Mem>& v2s, const Flags& flags) {
  const ShieldingWalk<Mem, Flags> walk{s2v, v2s, flags};
  return build_neighbor_list(
      space, s2v.size(),
      KOKKOS_LAMBDA(int s) {
        int n = 0;
        walk.for_each(s, [&](int) { ++n; });
        return n;
      },
      KOKKOS_LAMBDA(int s, NeighborSlot slot) {
        int k = 0;
        walk.for_each(s, [&](int t) { slot[k++] = t; });
      },
      "hullpoint::boundary_shielding");
}

}  // namespace hullpoint::detail
