#pragma once
// Geometry tags. Kernels take one as a template parameter, so the dimension
// and the axisymmetric hoop terms are fixed at compile time.

#include <hullpoint/core/sym_tensor.hpp>

#include <type_traits>

namespace hullpoint {

struct Planar2D {
  static constexpr int dim = 2;
  static constexpr bool axisymmetric = false;
  using Stress = SymTensor<2>;
  static constexpr int stress_components = 3;  // xx, yy, xy
  static constexpr int gradient_components = 4;  // L_ab = du_a/dx_b at a * 2 + b
  static constexpr const char* name = "planar2d";
};

// (r, z) plane, x[0] = r >= 0, x[1] = z; stress carries the hoop component.
struct Axisymmetric2D {
  static constexpr int dim = 2;
  static constexpr bool axisymmetric = true;
  using Stress = AxiSymTensor;
  static constexpr int stress_components = 4;  // rr, zz, rz, tt
  static constexpr int gradient_components = 5;  // in-plane L at a * 2 + b, then the hoop rate u_r / r
  static constexpr const char* name = "axisymmetric2d";
};

struct Cartesian3D {
  static constexpr int dim = 3;
  static constexpr bool axisymmetric = false;
  using Stress = SymTensor<3>;
  static constexpr int stress_components = 6;  // xx, yy, zz, yz, xz, xy
  static constexpr int gradient_components = 9;  // L_ab = du_a/dx_b at a * 3 + b
  static constexpr const char* name = "cartesian3d";
};

template <class G>
struct is_geometry : std::false_type {};
template <>
struct is_geometry<Planar2D> : std::true_type {};
template <>
struct is_geometry<Axisymmetric2D> : std::true_type {};
template <>
struct is_geometry<Cartesian3D> : std::true_type {};

}  // namespace hullpoint
