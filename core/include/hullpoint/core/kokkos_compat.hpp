#pragma once
// The one place that knows Kokkos 3.4 from 4.x and 5.x. Everything else in
// hullpoint calls hullpoint::math::*, hullpoint::ScopedRegion and
// HULLPOINT_PRINTF, never the version-specific spellings.

#include <Kokkos_Core.hpp>

#include <string>

#if KOKKOS_VERSION < 30400
#error "hullpoint needs Kokkos 3.4 or newer"
#endif

namespace hullpoint {
namespace math {

// Kokkos 3.x keeps its device-safe math in Kokkos::Experimental; 4.0 moved it
// into Kokkos and 4.x/5.x removed the old names.
#if KOKKOS_VERSION >= 40000
namespace kmath = ::Kokkos;
#else
namespace kmath = ::Kokkos::Experimental;
#endif

template <class T>
KOKKOS_INLINE_FUNCTION T sqrt(T x) { return kmath::sqrt(x); }
template <class T>
KOKKOS_INLINE_FUNCTION T cbrt(T x) { return kmath::cbrt(x); }
template <class T>
KOKKOS_INLINE_FUNCTION T abs(T x) { return kmath::fabs(x); }
template <class T>
KOKKOS_INLINE_FUNCTION T pow(T x, T y) { return kmath::pow(x, y); }
template <class T>
KOKKOS_INLINE_FUNCTION T log(T x) { return kmath::log(x); }
template <class T>
KOKKOS_INLINE_FUNCTION T exp(T x) { return kmath::exp(x); }
template <class T>
KOKKOS_INLINE_FUNCTION T atan2(T y, T x) { return kmath::atan2(y, x); }
template <class T>
KOKKOS_INLINE_FUNCTION T cos(T x) { return kmath::cos(x); }
template <class T>
KOKKOS_INLINE_FUNCTION T sin(T x) { return kmath::sin(x); }
template <class T>
KOKKOS_INLINE_FUNCTION T hypot(T x, T y) { return kmath::hypot(x, y); }
template <class T>
KOKKOS_INLINE_FUNCTION bool isfinite(T x) { return kmath::isfinite(x); }

template <class T>
KOKKOS_INLINE_FUNCTION constexpr T min(T a, T b) { return b < a ? b : a; }
template <class T>
KOKKOS_INLINE_FUNCTION constexpr T max(T a, T b) { return a < b ? b : a; }

}  // namespace math

// Profiling region that closes itself; Kokkos::Profiling::ScopedRegion only
// exists from 4.1 on, push/popRegion in every supported version.
class ScopedRegion {
 public:
  explicit ScopedRegion(const std::string& name) { Kokkos::Profiling::pushRegion(name); }
  ~ScopedRegion() { Kokkos::Profiling::popRegion(); }
  ScopedRegion(const ScopedRegion&) = delete;
  ScopedRegion& operator=(const ScopedRegion&) = delete;
};

}  // namespace hullpoint

// Device-side printf: Kokkos::printf since 4.2, a macro before.
#if KOKKOS_VERSION >= 40200
#define HULLPOINT_PRINTF(...) ::Kokkos::printf(__VA_ARGS__)
#else
#define HULLPOINT_PRINTF(...) KOKKOS_IMPL_DO_NOT_USE_PRINTF(__VA_ARGS__)
#endif
