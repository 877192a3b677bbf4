// Tensor artificial viscosity Q = Q1 + Q2 (default ViscosityParams: (V2) and
// (V5)) on jittered staggered lattices: about 1e6 stress points at the cell
// centres, each with its 4 (2-D, rz) or 8 (3-D) corner velocity points.
//
// bytes_per_second counts the compulsory traffic, every array touched once:
//   per stress point  x_s, u_s (2 dim doubles), rho, c, the packed Q written
//                     (stress_components doubles), offsets and k indices
//                     (4 (k + 1) bytes)
//   per velocity point  x_v, u_v (2 dim doubles), read once (each is shared
//                     by up to 2^dim stress points, so a cache is assumed to
//                     keep it between them; lattice order keeps them close)
// Divided by stream_triad's bytes_per_second from the same run it gives the
// fraction of attainable bandwidth.
#include "common.hpp"

#include <hullpoint/kernels/tensor_viscosity.hpp>

#include <cmath>
#include <random>
#include <vector>

namespace {

using Space = Kokkos::DefaultExecutionSpace;
using Mem = Space::memory_space;
using View2 = Kokkos::View<double**, Kokkos::LayoutLeft, Mem>;
using View1 = Kokkos::View<double*, Mem>;

struct Lattice {
  View2 sx, su, vx, vu;
  View1 rho, c;
  hullpoint::NeighborList<Mem> list;
  long ns = 0, nv = 0;
  int k = 0;
};

// m^dim cells of side delta (m chosen for about target stress points), every
// point jittered by up to 0.1 delta, u = -eps x plus noise of the same size
// per velocity point, so that pairs approach and recede in a mixed pattern.
template <int Dim>
Lattice make_lattice(long target) {
  const int m = static_cast<int>(std::lround(std::pow(static_cast<double>(target), 1.0 / Dim)));
  const int mv = m + 1;
  const long ns = Dim == 2 ? long(m) * m : long(m) * m * m;
  const long nv = Dim == 2 ? long(mv) * mv : long(mv) * mv * mv;
  const double delta = 1.0 / m, eps = 0.5, r0 = 0.25;  // r0 keeps rz off the axis
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  Lattice l;
  l.ns = ns;
  l.nv = nv;
  l.k = 1 << Dim;
  l.sx = View2("hullpoint::bench::sx", ns, Dim);
  l.su = View2("hullpoint::bench::su", ns, Dim);
  l.vx = View2("hullpoint::bench::vx", nv, Dim);
  l.vu = View2("hullpoint::bench::vu", nv, Dim);
  l.rho = View1("hullpoint::bench::rho", ns);
  l.c = View1("hullpoint::bench::c", ns);
  auto hvx = Kokkos::create_mirror_view(l.vx), hvu = Kokkos::create_mirror_view(l.vu);
  auto hsx = Kokkos::create_mirror_view(l.sx), hsu = Kokkos::create_mirror_view(l.su);
  for (long p = 0; p < nv; ++p) {
    long rest = p;
    for (int a = 0; a < Dim; ++a) {
      const double x = r0 + delta * (static_cast<double>(rest % mv) + 0.1 * uni(rng));
      rest /= mv;
      hvx(p, a) = x;
      hvu(p, a) = -eps * x + eps * delta * uni(rng);
    }
  }
  for (long p = 0; p < ns; ++p) {
    long rest = p;
    for (int a = 0; a < Dim; ++a) {
      const double x = r0 + delta * (static_cast<double>(rest % m) + 0.5 + 0.1 * uni(rng));
      rest /= m;
      hsx(p, a) = x;
      hsu(p, a) = -eps * x;
    }
  }
  Kokkos::deep_copy(l.vx, hvx);
  Kokkos::deep_copy(l.vu, hvu);
  Kokkos::deep_copy(l.sx, hsx);
  Kokkos::deep_copy(l.su, hsu);
  Kokkos::deep_copy(l.rho, 8.93);
  Kokkos::deep_copy(l.c, 0.394);
  const int k = l.k;
  l.list = hullpoint::build_neighbor_list(
      Space(), static_cast<int>(ns), KOKKOS_LAMBDA(int) { return k; },
      KOKKOS_LAMBDA(int s, hullpoint::NeighborSlot slot) {
        int cell[3] = {0, 0, 0}, rest = s;
        for (int a = 0; a < Dim; ++a) {
          cell[a] = rest % m;
          rest /= m;
        }
        for (int corner = 0; corner < (1 << Dim); ++corner) {
          int v = 0, stride = 1;
          for (int a = 0; a < Dim; ++a) {
            v += (cell[a] + ((corner >> a) & 1)) * stride;
            stride *= mv;
          }
          slot[corner] = v;
        }
      },
      "hullpoint::bench::stress_to_vel");
  return l;
}

template <class Geometry>
void tensor_viscosity(benchmark::State& state) {
  constexpr int dim = Geometry::dim;
  const Lattice l = make_lattice<dim>(hullpoint::bench::problem_size(1000000L));
  View2 q("hullpoint::bench::Q", l.ns, Geometry::stress_components);
  const hullpoint::ViscosityParams params;
  for (auto _ : state) {
    hullpoint::bench::time_iteration(state, [&] {
      hullpoint::tensor_viscosity<Geometry>(Space(), l.sx, l.su, l.rho, l.c, l.vx, l.vu, l.list, params, q);
    });
  }
  const double per_stress = (2.0 * dim + 2.0 + Geometry::stress_components) * sizeof(double) + 4.0 * (l.k + 1);
  const double per_velocity = 2.0 * dim * sizeof(double);
  hullpoint::bench::set_rates(state, static_cast<double>(l.ns), per_stress * l.ns + per_velocity * l.nv);
}

}  // namespace

BENCHMARK(tensor_viscosity<hullpoint::Planar2D>)->Name("tensor_viscosity/2d")->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(tensor_viscosity<hullpoint::Axisymmetric2D>)->Name("tensor_viscosity/rz")->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(tensor_viscosity<hullpoint::Cartesian3D>)->Name("tensor_viscosity/3d")->UseManualTime()->Unit(benchmark::kMillisecond);
