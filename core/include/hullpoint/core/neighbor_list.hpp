#pragma once
// Compressed sparse row neighbor lists: neighbors of particle i are
// indices(offsets(i)) .. indices(offsets(i+1) - 1). The same type holds
// candidate sets and selected neighbors, with a status word per particle.

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/views.hpp>

#include <cstdint>
#include <string>

namespace hullpoint {

// Status bits; 0 is ok. Several may be set for one particle.
namespace neighbor_status {
constexpr std::uint32_t ok = 0u;
constexpr std::uint32_t too_few = 1u << 0;        // fewer neighbors than the fits need
constexpr std::uint32_t degenerate = 1u << 1;     // collinear/coplanar/coincident input
constexpr std::uint32_t fallback_used = 1u << 2;  // rank fallback added neighbors (METHOD 2.6)
constexpr std::uint32_t overflow = 1u << 3;       // more candidates than the fixed capacity
constexpr std::uint32_t not_finite = 1u << 4;     // NaN or Inf in the input
constexpr std::uint32_t surface = 1u << 5;        // i is not enclosed by its candidates (not an error)

// Bits that make a result unusable, as opposed to informative ones.
constexpr std::uint32_t errors = overflow | not_finite;

inline std::string describe(std::uint32_t s) {
  if (s == ok) return "ok";
  std::string r;
  auto add = [&](std::uint32_t bit, const char* name) {
    if (s & bit) r += (r.empty() ? "" : "|") + std::string(name);
  };
  add(too_few, "too_few");
  add(degenerate, "degenerate");
  add(fallback_used, "fallback_used");
  add(overflow, "overflow");
  add(not_finite, "not_finite");
  add(surface, "surface");
  return r;
}
}  // namespace neighbor_status

template <class Mem = Kokkos::DefaultExecutionSpace::memory_space>
struct NeighborList {
  using memory_space = Mem;
  Kokkos::View<int*, Mem> offsets;  // n + 1
  Kokkos::View<int*, Mem> indices;  // nnz
  Kokkos::View<std::uint32_t*, Mem> status;  // n

  int size() const { return offsets.extent(0) == 0 ? 0 : static_cast<int>(offsets.extent(0)) - 1; }
  int nnz() const { return static_cast<int>(indices.extent(0)); }

  KOKKOS_INLINE_FUNCTION int count(int i) const { return offsets(i + 1) - offsets(i); }
  KOKKOS_INLINE_FUNCTION int neighbor(int i, int k) const { return indices(offsets(i) + k); }
};

// Where fill writes the neighbors of one particle.
struct NeighborSlot {
  int* data;
  int count;
  KOKKOS_INLINE_FUNCTION int& operator[](int k) const { return data[k]; }
};

// Count, exclusive scan, fill. count(i) -> int; fill(i, NeighborSlot) writes
// exactly count(i) indices. Both must be callable on the execution space.
template <class ExecSpace, class CountFn, class FillFn>
NeighborList<typename ExecSpace::memory_space> build_neighbor_list(const ExecSpace& space, int n,
                                                                  const CountFn& count, const FillFn& fill,
                                                                  const std::string& label = "hullpoint::neighbors") {
  using Mem = typename ExecSpace::memory_space;
  ScopedRegion region("hullpoint::build_neighbor_list");
  if (n < 0) throw Error("build_neighbor_list: negative particle count " + std::to_string(n));
  NeighborList<Mem> list;
  list.offsets = Kokkos::View<int*, Mem>(Kokkos::view_alloc(space, label + "::offsets"), n + 1);
  list.status = Kokkos::View<std::uint32_t*, Mem>(Kokkos::view_alloc(space, label + "::status"), n);
  auto offsets = list.offsets;
  Kokkos::parallel_for(
      "hullpoint::build_neighbor_list::count", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i) { offsets(i + 1) = count(i); });
  long long total = 0;
  Kokkos::parallel_scan(
      "hullpoint::build_neighbor_list::scan", Kokkos::RangePolicy<ExecSpace>(space, 0, n + 1),
      KOKKOS_LAMBDA(int i, long long& partial, bool final) {
        const long long c = (i == 0) ? 0 : offsets(i);
        partial += c;
        if (final) offsets(i) = static_cast<int>(partial);
      },
      total);
  if (total > 2147483647LL) throw Error("build_neighbor_list: more than 2^31 neighbor entries (" + std::to_string(total) + ")");
  list.indices = Kokkos::View<int*, Mem>(Kokkos::view_alloc(space, Kokkos::WithoutInitializing, label + "::indices"),
                                         static_cast<std::size_t>(total));
  auto indices = list.indices;
  Kokkos::parallel_for(
      "hullpoint::build_neighbor_list::fill", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i) {
        fill(i, NeighborSlot{indices.data() + offsets(i), offsets(i + 1) - offsets(i)});
      });
  return list;
}

// Throws naming the first particle whose status has any of the given bits.
template <class Mem>
void require_status_clear(const NeighborList<Mem>& list, std::uint32_t bits, const std::string& what) {
  auto status = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.status);
  for (std::size_t i = 0; i < status.extent(0); ++i)
    if (status(i) & bits)
      throw Error(what + ": particle " + std::to_string(i) + " has status " + neighbor_status::describe(status(i)));
}

}  // namespace hullpoint
