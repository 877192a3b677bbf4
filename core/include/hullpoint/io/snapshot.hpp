#pragma once
// Particle snapshots that ParaView opens: one HDF5 file per output time with
// a group per point set (/stress_points/x (n, dim), /stress_points/rho (n),
// /stress_points/S (n, ncomp), ...), an XDMF 2 sidecar beside it (Polyvertex
// topology, Geometry XY or XYZ, one Grid per set, the time value) and a
// time-series XDMF file listing every snapshot. Scalars and vectors are XDMF
// Scalar and Vector attributes; a packed symmetric tensor S becomes one
// Scalar per component (S_xx, S_yy, S_xy, ...: hyperslab columns of the one
// (n, ncomp) dataset), since neither Tensor6 (another component order) nor
// Matrix (read as one component) arrives whole in ParaView's XDMF reader.
// Every file is written under a temporary name and renamed, so an
// interrupted run never leaves a truncated file.
//
// Fields are copied out of host arrays or Views of any memory space and
// layout (a device View is mirrored to the host first), into row-major
// storage: what HDF5, XDMF and h5py expect.

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/geometry.hpp>

#include <Kokkos_Core.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <type_traits>
#include <vector>

namespace hullpoint::io {

enum class FieldKind { scalar, vector, tensor };

// One named per-point field, row-major (n, components).
struct SnapshotField {
  std::string name;
  FieldKind kind = FieldKind::scalar;
  int components = 1;           // 1 (scalar), dim (vector), packed count (tensor)
  std::vector<double> values;   // values[i * components + c]
  std::string component_names;  // e.g. "xx,yy,xy"; stored as an HDF5 attribute
};

// Packed component order of a Geometry's symmetric tensors (sym_tensor.hpp).
template <class Geometry>
std::string tensor_component_names() {
  static_assert(is_geometry<Geometry>::value, "hullpoint: not a geometry tag");
  if constexpr (std::is_same_v<Geometry, Axisymmetric2D>) return "rr,zz,rz,tt";
  else if constexpr (Geometry::dim == 2) return "xx,yy,xy";
  else return "xx,yy,zz,yz,xz,xy";
}

// One point set (stress points, velocity points, ...) of a snapshot.
// Names are [A-Za-z0-9_]+; "x" is the positions.
class PointSetSnapshot {
 public:
  PointSetSnapshot(std::string name, int dim);

  const std::string& name() const { return name_; }
  int dim() const { return dim_; }
  int size() const { return n_; }
  const std::vector<double>& positions() const { return x_; }
  const std::vector<SnapshotField>& fields() const { return fields_; }

  // Row-major (n, dim) positions; fixes the set's size.
  PointSetSnapshot& set_positions(std::vector<double> x_row_major);
  // A field with values.size() == size() * components; throws on a clash.
  PointSetSnapshot& add(SnapshotField field);

  // From Views: x (n, dim); scalar (n); vector (n, dim); tensor (n, ncomp).
  template <class View>
  PointSetSnapshot& positions(const View& x) {
    return set_positions(row_major(x, "positions"));
  }
  template <class View>
  PointSetSnapshot& scalar(const std::string& field, const View& v) {
    static_assert(Kokkos::is_view<View>::value && View::rank == 1, "hullpoint: scalar field needs a rank-1 View");
    return add({field, FieldKind::scalar, 1, row_major(v, field), ""});
  }
  PointSetSnapshot& scalar(const std::string& field, std::vector<double> v) {
    return add({field, FieldKind::scalar, 1, std::move(v), ""});
  }
  template <class View>
  PointSetSnapshot& vector(const std::string& field, const View& v) {
    static_assert(Kokkos::is_view<View>::value && View::rank == 2, "hullpoint: vector field needs a rank-2 View");
    return add({field, FieldKind::vector, static_cast<int>(v.extent(1)), row_major(v, field), ""});
  }
  template <class View>
  PointSetSnapshot& tensor(const std::string& field, const View& v, std::string component_names = "") {
    static_assert(Kokkos::is_view<View>::value && View::rank == 2, "hullpoint: tensor field needs a rank-2 View");
    return add({field, FieldKind::tensor, static_cast<int>(v.extent(1)), row_major(v, field), std::move(component_names)});
  }

 private:
  // Host copy of a rank-1 or rank-2 View in row-major order.
  template <class View>
  static std::vector<double> row_major(const View& v, const std::string& what) {
    static_assert(Kokkos::is_view<View>::value, "hullpoint: snapshot fields come from Kokkos Views");
    static_assert(View::rank == 1 || View::rank == 2, "hullpoint: snapshot fields are rank 1 or 2");
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
    std::vector<double> out;
    if constexpr (View::rank == 1) {
      out.resize(h.extent(0));
      for (std::size_t i = 0; i < h.extent(0); ++i) out[i] = static_cast<double>(h(i));
    } else {
      const std::size_t m = h.extent(1);
      if (m == 0) throw Error("snapshot field " + what + " has no components");
      out.resize(h.extent(0) * m);
      for (std::size_t i = 0; i < h.extent(0); ++i)
        for (std::size_t c = 0; c < m; ++c) out[i * m + c] = static_cast<double>(h(i, c));
    }
    return out;
  }

  std::string name_;
  int dim_;
  int n_ = -1;  // unknown until positions are set
  std::vector<double> x_;
  std::vector<SnapshotField> fields_;
};

struct Snapshot {
  std::int64_t step = 0;
  double time = 0.0;     // code units (us)
  std::string geometry;  // Geometry::name, stored as a root attribute
  std::vector<PointSetSnapshot> sets;
};

// Throws hullpoint::Error naming the set and field when a snapshot is
// inconsistent (missing positions, wrong sizes, bad or duplicate names).
void validate_snapshot(const Snapshot& snapshot);

// Writes h5_path and its XDMF sidecar (same stem, ".xmf"), each atomically.
// Throws hullpoint::Error (also when hullpoint was built without HDF5).
void write_snapshot(const std::filesystem::path& h5_path, const Snapshot& snapshot);

// The XDMF <Grid> element of one snapshot: a spatial collection holding one
// Polyvertex grid per non-empty set, whose data items read `h5_reference`
// (a path relative to the XDMF file, normally the HDF5 file's name).
std::string xdmf_snapshot_grid(const Snapshot& snapshot, const std::string& h5_reference);

// True when this build writes HDF5 snapshots.
bool snapshots_supported();

// A sequence of snapshots in one folder: DIR/<prefix>_<step>.h5 + .xmf, and
// DIR/<prefix>.xmf, a temporal collection of all of them, rewritten
// (atomically) after each snapshot.
class SnapshotSeries {
 public:
  explicit SnapshotSeries(std::filesystem::path dir, std::string prefix = "snapshot");

  // Writes the snapshot and the updated series file; returns the HDF5 path.
  std::filesystem::path write(const Snapshot& snapshot);

  // After a restart from `step`: adopts the sidecars already in the folder
  // with step <= `step` (in step order) and forgets later ones, so the series
  // lists one consistent history. Rewrites the series file.
  void resume(std::int64_t step);

  // Before a fresh run: removes the folder's <prefix>_<step>.h5 and .xmf,
  // an earlier run's, which the new series would not list, and its series
  // file <prefix>.xmf. Returns how many files went.
  std::size_t clear();

  std::filesystem::path series_path() const;
  std::filesystem::path snapshot_path(std::int64_t step) const;
  std::size_t size() const { return entries_.size(); }
  // The step of the series' last snapshot, -1 when it has none.
  std::int64_t last_step() const { return entries_.empty() ? -1 : entries_.back().step; }

 private:
  struct Entry {
    std::int64_t step;
    double time;
    std::string grid;  // XDMF <Grid> element
  };
  void write_series() const;

  std::filesystem::path dir_;
  std::string prefix_;
  std::vector<Entry> entries_;
};

}  // namespace hullpoint::io
