#pragma once
// The dual particle sets in a restart file, bit for bit: every field of
// StressPoints and VelocityPoints as arrays "stress/<field>" and
// "velocity/<field>". An app adds its own scalars (dt, counters, ...) to
// the same RestartData.

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/core/particles.hpp>
#include <hullpoint/io/restart.hpp>

#include <string>

namespace hullpoint::io {

template <class Geometry, int Dim, class Mem>
void put_particles(RestartData& r, const StressPoints<Dim, Mem>& sp, const VelocityPoints<Dim, Mem>& vp) {
  static_assert(is_geometry<Geometry>::value && Geometry::dim == Dim, "hullpoint: geometry and point sets disagree");
  ScopedRegion region("hullpoint::io::put_particles");
  r.geometry = Geometry::name;
  r.dim = Dim;
  r.put_view("stress/x", sp.x);
  r.put_view("stress/u", sp.u);
  r.put_view("stress/rho", sp.rho);
  r.put_view("stress/e", sp.e);
  r.put_view("stress/p", sp.p);
  r.put_view("stress/c", sp.c);
  r.put_view("stress/S", sp.S);
  r.put_view("stress/eps_p", sp.eps_p);
  r.put_view("stress/T", sp.T);
  r.put_view("stress/volume", sp.volume);
  r.put_view("stress/mass", sp.mass);
  r.put_view("stress/flags", sp.flags);
  r.put_view("velocity/x", vp.x);
  r.put_view("velocity/u", vp.u);
  r.put_view("velocity/mass", vp.mass);
  r.put_view("velocity/flags", vp.flags);
}

// Allocates sp and vp at the stored sizes and reads every field; throws
// hullpoint::Error naming the file on a geometry, dimension or shape mismatch.
template <class Geometry, int Dim, class Mem>
void get_particles(const RestartData& r, StressPoints<Dim, Mem>& sp, VelocityPoints<Dim, Mem>& vp) {
  static_assert(is_geometry<Geometry>::value && Geometry::dim == Dim, "hullpoint: geometry and point sets disagree");
  ScopedRegion region("hullpoint::io::get_particles");
  const std::string where = r.source.empty() ? std::string("restart data") : "restart " + r.source;
  if (r.geometry != Geometry::name)
    throw Error(where + ": geometry " + r.geometry + ", expected " + std::string(Geometry::name));
  if (r.dim != Dim) throw Error(where + ": dimension " + std::to_string(r.dim) + ", expected " + std::to_string(Dim));
  const auto& sx = r.array("stress/x");
  const auto& vx = r.array("velocity/x");
  if (sx.shape.size() != 2 || vx.shape.size() != 2)
    throw Error(where + ": positions are not (n, dim) arrays");
  sp = make_stress_points<Geometry, Mem>(static_cast<int>(sx.shape[0]));
  vp = VelocityPoints<Dim, Mem>(static_cast<int>(vx.shape[0]));
  r.get_view("stress/x", sp.x);
  r.get_view("stress/u", sp.u);
  r.get_view("stress/rho", sp.rho);
  r.get_view("stress/e", sp.e);
  r.get_view("stress/p", sp.p);
  r.get_view("stress/c", sp.c);
  r.get_view("stress/S", sp.S);
  r.get_view("stress/eps_p", sp.eps_p);
  r.get_view("stress/T", sp.T);
  r.get_view("stress/volume", sp.volume);
  r.get_view("stress/mass", sp.mass);
  r.get_view("stress/flags", sp.flags);
  r.get_view("velocity/x", vp.x);
  r.get_view("velocity/u", vp.u);
  r.get_view("velocity/mass", vp.mass);
  r.get_view("velocity/flags", vp.flags);
}

// Neighbor lists are part of the state: each step's candidates come from
// the previous lists, so a restart that rebuilt them would not repeat the
// original run bit for bit.
template <class Mem>
void put_neighbor_list(RestartData& r, const std::string& name, const NeighborList<Mem>& list) {
  r.put_view(name + "/offsets", list.offsets);
  r.put_view(name + "/indices", list.indices);
  r.put_view(name + "/status", list.status);
}

template <class Mem>
NeighborList<Mem> get_neighbor_list(const RestartData& r, const std::string& name, int n) {
  const auto offsets = r.get<int>(name + "/offsets");
  const auto indices = r.get<int>(name + "/indices");
  if (static_cast<int>(offsets.size()) != n + 1 || offsets.front() != 0 ||
      offsets.back() != static_cast<int>(indices.size()))
    throw Error("restart " + r.source + ": neighbor list " + name + " does not fit " + std::to_string(n) +
                " particles");
  NeighborList<Mem> list;
  list.offsets = Kokkos::View<int*, Mem>("hullpoint::restart::" + name + "::offsets", offsets.size());
  list.indices = Kokkos::View<int*, Mem>("hullpoint::restart::" + name + "::indices", indices.size());
  list.status = Kokkos::View<std::uint32_t*, Mem>("hullpoint::restart::" + name + "::status", n);
  r.get_view(name + "/offsets", list.offsets);
  r.get_view(name + "/indices", list.indices);
  r.get_view(name + "/status", list.status);
  return list;
}

}  // namespace hullpoint::io
