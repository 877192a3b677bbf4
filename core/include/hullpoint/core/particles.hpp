#pragma once
// The dual particle sets as structure-of-arrays Views (LayoutLeft).
// Velocity points carry the motion, stress points the material state
// (METHOD.md section 1); a collocated set carries everything on one set.

#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/views.hpp>

#include <string>

namespace hullpoint {

template <int Dim, class Mem = Kokkos::DefaultExecutionSpace::memory_space>
struct VelocityPoints {
  static constexpr int dim = Dim;
  using memory_space = Mem;

  VectorView<Mem> x;  // (n, Dim) position
  VectorView<Mem> u;  // (n, Dim) velocity
  ScalarView<Mem> mass;
  FlagView<Mem> flags;

  VelocityPoints() = default;
  explicit VelocityPoints(int n, const std::string& prefix = "hullpoint::velocity_points")
      : x(prefix + "::x", n, Dim),
        u(prefix + "::u", n, Dim),
        mass(prefix + "::mass", n),
        flags(prefix + "::flags", n) {}

  int size() const { return static_cast<int>(x.extent(0)); }
};

template <int Dim, class Mem = Kokkos::DefaultExecutionSpace::memory_space>
struct StressPoints {
  static constexpr int dim = Dim;
  using memory_space = Mem;

  VectorView<Mem> x;    // (n, Dim) position
  VectorView<Mem> u;    // (n, Dim) velocity interpolated from velocity points
  ScalarView<Mem> rho;  // density
  ScalarView<Mem> e;    // specific internal energy
  ScalarView<Mem> p;    // pressure
  ScalarView<Mem> c;    // sound speed
  TensorView<Mem> S;    // (n, stress components) deviatoric stress, packed
  ScalarView<Mem> eps_p;  // equivalent plastic strain
  ScalarView<Mem> T;      // temperature
  ScalarView<Mem> volume;
  ScalarView<Mem> mass;
  FlagView<Mem> flags;

  StressPoints() = default;
  // stress_components: Geometry::stress_components (3 planar, 4 rz, 6 in 3D).
  StressPoints(int n, int stress_components, const std::string& prefix = "hullpoint::stress_points")
      : x(prefix + "::x", n, Dim),
        u(prefix + "::u", n, Dim),
        rho(prefix + "::rho", n),
        e(prefix + "::e", n),
        p(prefix + "::p", n),
        c(prefix + "::c", n),
        S(prefix + "::S", n, stress_components),
        eps_p(prefix + "::eps_p", n),
        T(prefix + "::T", n),
        volume(prefix + "::volume", n),
        mass(prefix + "::mass", n),
        flags(prefix + "::flags", n) {}

  int size() const { return static_cast<int>(x.extent(0)); }
};

template <class Geometry, class Mem = Kokkos::DefaultExecutionSpace::memory_space>
StressPoints<Geometry::dim, Mem> make_stress_points(int n, const std::string& prefix = "hullpoint::stress_points") {
  return StressPoints<Geometry::dim, Mem>(n, Geometry::stress_components, prefix);
}

// Both sets of the dual scheme, as a problem's setup makes them.
template <class Geometry, class Mem = Kokkos::DefaultExecutionSpace::memory_space>
struct DualPoints {
  using geometry = Geometry;
  static constexpr int dim = Geometry::dim;
  StressPoints<Geometry::dim, Mem> stress;
  VelocityPoints<Geometry::dim, Mem> velocity;
};

// One set carrying every field: the collocation variant.
template <int Dim, class Mem = Kokkos::DefaultExecutionSpace::memory_space>
struct CollocatedPoints : StressPoints<Dim, Mem> {
  CollocatedPoints() = default;
  CollocatedPoints(int n, int stress_components, const std::string& prefix = "hullpoint::collocated_points")
      : StressPoints<Dim, Mem>(n, stress_components, prefix) {}
};

}  // namespace hullpoint
