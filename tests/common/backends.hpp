#pragma once
// The execution spaces every kernel test runs on: those in CMake's
// HULLPOINT_TEST_BACKENDS (default: every one Kokkos enables), in the order
// Serial, OpenMP, Cuda (tests/CMakeLists.txt relies on it to name the ctest
// entries). Use as
//   TEMPLATE_LIST_TEST_CASE("what it checks", "[kernel]", Backends) { using Space = TestType; ... }

#include <Kokkos_Core.hpp>

#include <string>
#include <tuple>
#include <vector>

using Backends = decltype(std::tuple_cat(
#ifdef HULLPOINT_TEST_BACKEND_SERIAL
    std::tuple<Kokkos::Serial>{},
#endif
#ifdef HULLPOINT_TEST_BACKEND_OPENMP
    std::tuple<Kokkos::OpenMP>{},
#endif
#ifdef HULLPOINT_TEST_BACKEND_CUDA
    std::tuple<Kokkos::Cuda>{},
#endif
    std::tuple<>{}));

namespace hullpoint::test {

// Device copy of host data, as a View of the space's memory.
template <class Space, class T>
Kokkos::View<T*, typename Space::memory_space> to_device(const std::vector<T>& host, const char* label = "hullpoint::test") {
  Kokkos::View<T*, typename Space::memory_space> d(Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string(label)), host.size());
  auto h = Kokkos::create_mirror_view(d);
  for (std::size_t k = 0; k < host.size(); ++k) h(k) = host[k];
  Kokkos::deep_copy(d, h);
  return d;
}

// (n, dim) LayoutLeft device View from row-major host data.
template <class Space>
Kokkos::View<double**, Kokkos::LayoutLeft, typename Space::memory_space> to_device_2d(const std::vector<double>& rows,
                                                                                   int n, int dim,
                                                                                   const char* label = "hullpoint::test") {
  Kokkos::View<double**, Kokkos::LayoutLeft, typename Space::memory_space> d(
      Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string(label)), n, dim);
  auto h = Kokkos::create_mirror_view(d);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < dim; ++a) h(i, a) = rows[static_cast<std::size_t>(i) * dim + a];
  Kokkos::deep_copy(d, h);
  return d;
}

// Host-accessible View of d's data (d itself where d is host memory).
template <class View>
auto to_host(const View& d) {
  return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), d);
}

// Independent host copy of d, e.g. to keep a state for later comparison.
template <class View>
auto host_copy(const View& d) {
  auto h = Kokkos::create_mirror(Kokkos::HostSpace(), d);
  Kokkos::deep_copy(h, d);
  return h;
}

}  // namespace hullpoint::test
