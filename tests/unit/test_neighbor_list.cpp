// CSR builder: count / exclusive scan / fill on random counts, including
// particles with no neighbors, on every backend.
#include <hullpoint/core/neighbor_list.hpp>

#include <backends.hpp>
#include <catch2/catch.hpp>

#include <random>

TEMPLATE_LIST_TEST_CASE("build_neighbor_list matches a serial CSR reference", "[core][neighbor_list]", Backends) {
  using Space = TestType;
  std::mt19937 rng(7);
  for (int n : {0, 1, 17, 1000, 20000}) {
    std::vector<int> counts(n);
    for (int i = 0; i < n; ++i) counts[i] = (rng() % 4 == 0) ? 0 : static_cast<int>(rng() % 40);
    auto d_counts = hullpoint::test::to_device<Space>(counts, "hullpoint::test::counts");
    auto list = hullpoint::build_neighbor_list(
        Space(), n, KOKKOS_LAMBDA(int i) { return d_counts(i); },
        KOKKOS_LAMBDA(int i, hullpoint::NeighborSlot slot) {
          for (int k = 0; k < slot.count; ++k) slot[k] = 1000 * i + k;  // encodes owner and rank
        });
    REQUIRE(list.size() == n);
    auto off = hullpoint::test::to_host(list.offsets);
    auto idx = hullpoint::test::to_host(list.indices);
    auto st = hullpoint::test::to_host(list.status);
    long long expected = 0;
    for (int i = 0; i < n; ++i) {
      REQUIRE(off(i) == expected);
      for (int k = 0; k < counts[i]; ++k) REQUIRE(idx(off(i) + k) == 1000 * i + k);
      REQUIRE(st(i) == hullpoint::neighbor_status::ok);
      expected += counts[i];
    }
    REQUIRE(off(n) == expected);
    REQUIRE(list.nnz() == expected);
  }
}

TEMPLATE_LIST_TEST_CASE("require_status_clear names the first flagged particle", "[core][neighbor_list]", Backends) {
  using Space = TestType;
  auto list = hullpoint::build_neighbor_list(
      Space(), 5, KOKKOS_LAMBDA(int) { return 1; }, KOKKOS_LAMBDA(int i, hullpoint::NeighborSlot s) { s[0] = i; });
  auto status = list.status;
  Kokkos::parallel_for(
      "hullpoint::test::flag", Kokkos::RangePolicy<Space>(0, 5), KOKKOS_LAMBDA(int i) {
        if (i == 3) status(i) = hullpoint::neighbor_status::overflow;
      });
  REQUIRE_NOTHROW(hullpoint::require_status_clear(list, hullpoint::neighbor_status::not_finite, "test"));
  REQUIRE_THROWS_WITH(hullpoint::require_status_clear(list, hullpoint::neighbor_status::errors, "select"),
                      Catch::Contains("particle 3") && Catch::Contains("overflow"));
}
