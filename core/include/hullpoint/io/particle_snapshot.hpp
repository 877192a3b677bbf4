#pragma once
// A snapshot of the dual particle sets, every field of StressPoints and
// VelocityPoints (any memory space): groups /stress_points and
// /velocity_points of write_snapshot's file.

#include <hullpoint/core/geometry.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/particles.hpp>
#include <hullpoint/io/snapshot.hpp>

#include <cstdint>

namespace hullpoint::io {

template <class Geometry, int Dim, class Mem>
Snapshot dual_snapshot(const StressPoints<Dim, Mem>& sp, const VelocityPoints<Dim, Mem>& vp, std::int64_t step,
                       double time) {
  static_assert(is_geometry<Geometry>::value && Geometry::dim == Dim, "hullpoint: geometry and point sets disagree");
  ScopedRegion region("hullpoint::io::dual_snapshot");
  Snapshot snap;
  snap.step = step;
  snap.time = time;
  snap.geometry = Geometry::name;
  PointSetSnapshot s("stress_points", Dim);
  s.positions(sp.x)
      .vector("u", sp.u)
      .scalar("rho", sp.rho)
      .scalar("e", sp.e)
      .scalar("p", sp.p)
      .scalar("c", sp.c)
      .tensor("S", sp.S, tensor_component_names<Geometry>())
      .scalar("eps_p", sp.eps_p)
      .scalar("T", sp.T)
      .scalar("volume", sp.volume)
      .scalar("mass", sp.mass)
      .scalar("flags", sp.flags);
  PointSetSnapshot v("velocity_points", Dim);
  v.positions(vp.x).vector("u", vp.u).scalar("mass", vp.mass).scalar("flags", vp.flags);
  snap.sets.push_back(std::move(s));
  snap.sets.push_back(std::move(v));
  return snap;
}

}  // namespace hullpoint::io
