#include <hullpoint/core/error.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/io/atomic_file.hpp>
#include <hullpoint/io/snapshot.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <sstream>
#include <utility>

#ifdef HULLPOINT_HAS_HDF5
#include <hdf5.h>
#endif

namespace hullpoint::io {

namespace {

bool valid_name(const std::string& name) {
  if (name.empty()) return false;
  return std::all_of(name.begin(), name.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_';
  });
}

// Shortest text that reads back as the same double.
std::string exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The component names of a tensor field: its own list, else 0, 1, ...
std::vector<std::string> component_list(const SnapshotField& f) {
  std::vector<std::string> names;
  std::string part;
  for (char ch : f.component_names + ",") {
    if (ch == ',') {
      names.push_back(part);
      part.clear();
    } else {
      part += ch;
    }
  }
  if (f.component_names.empty() || static_cast<int>(names.size()) != f.components) {
    names.clear();
    for (int c = 0; c < f.components; ++c) names.push_back(std::to_string(c));
  }
  return names;
}

}  // namespace

PointSetSnapshot::PointSetSnapshot(std::string name, int dim) : name_(std::move(name)), dim_(dim) {
  if (!valid_name(name_)) throw Error("snapshot point set name '" + name_ + "' must match [A-Za-z0-9_]+");
  if (dim_ != 2 && dim_ != 3) throw Error("snapshot point set " + name_ + ": dim " + std::to_string(dim_) + " is not 2 or 3");
}

PointSetSnapshot& PointSetSnapshot::set_positions(std::vector<double> x_row_major) {
  if (x_row_major.size() % static_cast<std::size_t>(dim_) != 0)
    throw Error("snapshot point set " + name_ + ": " + std::to_string(x_row_major.size()) +
                " position values are not a multiple of dim " + std::to_string(dim_));
  const int n = static_cast<int>(x_row_major.size() / static_cast<std::size_t>(dim_));
  for (const auto& f : fields_)
    if (f.values.size() != static_cast<std::size_t>(n) * static_cast<std::size_t>(f.components))
      throw Error("snapshot point set " + name_ + ": " + std::to_string(n) + " positions, but field " + f.name +
                  " was given for a different count");
  x_ = std::move(x_row_major);
  n_ = n;
  return *this;
}

PointSetSnapshot& PointSetSnapshot::add(SnapshotField field) {
  const std::string where = "snapshot point set " + name_ + ", field " + field.name;
  if (!valid_name(field.name) || field.name == "x")
    throw Error("snapshot point set " + name_ + ": field name '" + field.name + "' must match [A-Za-z0-9_]+ and not be 'x'");
  for (const auto& f : fields_)
    if (f.name == field.name) throw Error(where + " is given twice");
  if (field.components < 1) throw Error(where + ": " + std::to_string(field.components) + " components");
  if (field.kind == FieldKind::scalar && field.components != 1) throw Error(where + ": a scalar has 1 component");
  if (field.kind == FieldKind::vector && field.components != dim_)
    throw Error(where + ": a vector has dim = " + std::to_string(dim_) + " components, not " + std::to_string(field.components));
  if (field.values.size() % static_cast<std::size_t>(field.components) != 0)
    throw Error(where + ": " + std::to_string(field.values.size()) + " values are not a multiple of " +
                std::to_string(field.components) + " components");
  if (!field.component_names.empty()) {
    const auto names = component_list(field);
    const bool counted = std::count(field.component_names.begin(), field.component_names.end(), ',') + 1 == field.components;
    if (!counted || !std::all_of(names.begin(), names.end(), valid_name))
      throw Error(where + ": component names '" + field.component_names + "' are not " +
                  std::to_string(field.components) + " comma-separated [A-Za-z0-9_]+ names");
  }
  const auto n = static_cast<int>(field.values.size() / static_cast<std::size_t>(field.components));
  if (n_ >= 0 && n != n_)
    throw Error(where + " has " + std::to_string(n) + " points, the set " + std::to_string(n_));
  if (n_ < 0) {  // positions not set yet: every field must agree with the first
    for (const auto& f : fields_)
      if (f.values.size() / static_cast<std::size_t>(f.components) != static_cast<std::size_t>(n))
        throw Error(where + " has " + std::to_string(n) + " points, field " + f.name + " a different count");
  }
  fields_.push_back(std::move(field));
  return *this;
}

void validate_snapshot(const Snapshot& snapshot) {
  std::set<std::string> names;
  if (snapshot.sets.empty()) throw Error("snapshot at step " + std::to_string(snapshot.step) + " holds no point set");
  for (const auto& s : snapshot.sets) {
    if (!names.insert(s.name()).second) throw Error("snapshot point set " + s.name() + " is given twice");
    if (s.size() < 0) throw Error("snapshot point set " + s.name() + " has no positions");
    // XDMF attribute names: a tensor T adds T_<component> for each component.
    std::set<std::string> attributes;
    for (const auto& f : s.fields()) {
      std::vector<std::string> names = {f.name};
      if (f.kind == FieldKind::tensor) {
        names.clear();
        for (const auto& c : component_list(f)) names.push_back(f.name + "_" + c);
      }
      for (const auto& a : names)
        if (!attributes.insert(a).second)
          throw Error("snapshot point set " + s.name() + ": two fields would both appear as " + a + " in XDMF");
    }
    if (s.dim() != snapshot.sets.front().dim())
      throw Error("snapshot point set " + s.name() + " has dim " + std::to_string(s.dim()) + ", set " +
                  snapshot.sets.front().name() + " dim " + std::to_string(snapshot.sets.front().dim()));
  }
}

std::string xdmf_snapshot_grid(const Snapshot& snapshot, const std::string& h5_reference) {
  validate_snapshot(snapshot);
  std::ostringstream x;
  const std::string time = exact(snapshot.time);
  x << "    <Grid Name=\"step_" << snapshot.step << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n";
  x << "      <Time Value=\"" << time << "\"/>\n";
  for (const auto& s : snapshot.sets) {
    if (s.size() == 0) continue;  // XDMF readers reject zero-sized data items
    const int n = s.size();
    const auto item = [&](const std::string& dims, const std::string& dataset) {
      return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" +
             h5_reference + ":/" + s.name() + "/" + dataset + "</DataItem>";
    };
    x << "      <Grid Name=\"" << s.name() << "\" GridType=\"Uniform\">\n";
    x << "        <Time Value=\"" << time << "\"/>\n";
    x << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\"/>\n";
    x << "        <Geometry GeometryType=\"" << (s.dim() == 3 ? "XYZ" : "XY") << "\">\n";
    x << "          " << item(std::to_string(n) + " " + std::to_string(s.dim()), "x") << "\n";
    x << "        </Geometry>\n";
    for (const auto& f : s.fields()) {
      if (f.kind != FieldKind::tensor) {
        const char* type = f.kind == FieldKind::scalar ? "Scalar" : "Vector";
        const std::string dims =
            f.kind == FieldKind::scalar ? std::to_string(n) : std::to_string(n) + " " + std::to_string(f.components);
        x << "        <Attribute Name=\"" << f.name << "\" AttributeType=\"" << type << "\" Center=\"Node\">\n";
        x << "          " << item(dims, f.name) << "\n";
        x << "        </Attribute>\n";
        continue;
      }
      // Packed symmetric tensors (3, 4 or 6 components in hullpoint's order)
      // fit no XDMF 2 type that ParaView reads: Tensor6 has another order
      // and Matrix arrives as one component. One Scalar per component, a
      // hyperslab column of the (n, ncomp) dataset, reads everywhere.
      const auto names = component_list(f);
      for (int c = 0; c < f.components; ++c) {
        x << "        <Attribute Name=\"" << f.name << "_" << names[c] << "\" AttributeType=\"Scalar\" Center=\"Node\">\n";
        x << "          <DataItem ItemType=\"HyperSlab\" Dimensions=\"" << n << " 1\" Type=\"HyperSlab\">\n";
        x << "            <DataItem Dimensions=\"3 2\" Format=\"XML\">0 " << c << " 1 1 " << n << " 1</DataItem>\n";
        x << "            " << item(std::to_string(n) + " " + std::to_string(f.components), f.name) << "\n";
        x << "          </DataItem>\n";
        x << "        </Attribute>\n";
      }
    }
    x << "      </Grid>\n";
  }
  x << "    </Grid>\n";
  return x.str();
}

namespace {

const char* const xdmf_head =
    "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"2.0\">\n  <Domain>\n";
const char* const xdmf_tail = "  </Domain>\n</Xdmf>\n";

#ifdef HULLPOINT_HAS_HDF5

// Owns one HDF5 identifier.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t), const std::string& what) : id_(id), close_(close) {
    if (id_ < 0) throw Error(what);
  }
  ~Handle() { close_(id_); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// HDF5 prints its error stack to stderr by default; hullpoint reports its
// own Error instead, so printing is off while a snapshot is written.
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietHdf5(const QuietHdf5&) = delete;
  QuietHdf5& operator=(const QuietHdf5&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

std::string kind_name(FieldKind kind) {
  switch (kind) {
    case FieldKind::scalar: return "scalar";
    case FieldKind::vector: return "vector";
    default: return "tensor";
  }
}

void check(herr_t status, const std::string& what) {
  if (status < 0) throw Error(what);
}

void string_attribute(hid_t object, const char* name, const std::string& value, const std::string& file) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "HDF5 string type for " + file);
  check(H5Tset_size(type.get(), std::max<std::size_t>(value.size(), 1)), "HDF5 string size for " + file);
  check(H5Tset_strpad(type.get(), H5T_STR_NULLPAD), "HDF5 string padding for " + file);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "HDF5 dataspace for " + file);
  Handle attr(H5Acreate2(object, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
              "cannot create attribute " + std::string(name) + " in " + file);
  const std::string padded = value.empty() ? std::string(1, '\0') : value;
  check(H5Awrite(attr.get(), type.get(), padded.data()), "cannot write attribute " + std::string(name) + " in " + file);
}

template <class T>
void number_attribute(hid_t object, const char* name, T value, hid_t type, const std::string& file) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "HDF5 dataspace for " + file);
  Handle attr(H5Acreate2(object, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
              "cannot create attribute " + std::string(name) + " in " + file);
  check(H5Awrite(attr.get(), type, &value), "cannot write attribute " + std::string(name) + " in " + file);
}

// A double dataset of shape (n) or (n, m), row-major values; dcpl: its
// creation properties.
hid_t write_dataset(hid_t group, const std::string& name, const std::vector<double>& values, hsize_t n, hsize_t m,
                    bool rank2, hid_t dcpl, const std::string& file) {
  const hsize_t dims[2] = {n, m};
  Handle space(H5Screate_simple(rank2 ? 2 : 1, dims, nullptr), H5Sclose, "HDF5 dataspace for " + name + " in " + file);
  const hid_t set = H5Dcreate2(group, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, dcpl, H5P_DEFAULT);
  if (set < 0) throw Error("cannot create dataset " + name + " in " + file);
  if (!values.empty() && H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
    H5Dclose(set);
    throw Error("cannot write dataset " + name + " in " + file);
  }
  return set;
}

// The HDF5 file image of a snapshot, built in memory (core driver, no
// backing store): HDF5 itself never touches the disk, so a full disk cannot
// leave a half-closed file inside the library, and the image is written
// atomically like any other file.
std::vector<char> hdf5_image(const std::filesystem::path& file_path, const Snapshot& snapshot) {
  const std::string file = file_path.string();
  QuietHdf5 quiet;
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "HDF5 file access list for " + file);
  check(H5Pset_fapl_core(fapl.get(), 1 << 20, 0), "HDF5 core driver for " + file);
  Handle h5(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose, "cannot create " + file);
  string_attribute(h5.get(), "format", "hullpoint-snapshot-1", file);
  string_attribute(h5.get(), "geometry", snapshot.geometry, file);
  number_attribute(h5.get(), "time", snapshot.time, H5T_NATIVE_DOUBLE, file);
  number_attribute(h5.get(), "step", static_cast<long long>(snapshot.step), H5T_NATIVE_LLONG, file);
  number_attribute(h5.get(), "dim", snapshot.sets.front().dim(), H5T_NATIVE_INT, file);
  // HDF5 stamps each object with its creation time unless told not to:
  // without the stamps the same snapshot is the same bytes (determinism).
  Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose, "HDF5 group creation list for " + file);
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "HDF5 dataset creation list for " + file);
  check(H5Pset_obj_track_times(gcpl.get(), 0), "HDF5 group times for " + file);
  check(H5Pset_obj_track_times(dcpl.get(), 0), "HDF5 dataset times for " + file);
  for (const auto& s : snapshot.sets) {
    Handle group(H5Gcreate2(h5.get(), s.name().c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), H5Gclose,
                 "cannot create group " + s.name() + " in " + file);
    const auto n = static_cast<hsize_t>(s.size());
    number_attribute(group.get(), "n", static_cast<long long>(n), H5T_NATIVE_LLONG, file);
    H5Dclose(write_dataset(group.get(), "x", s.positions(), n, static_cast<hsize_t>(s.dim()), true, dcpl.get(), file));
    for (const auto& f : s.fields()) {
      const std::string where = s.name() + "/" + f.name;
      Handle set(write_dataset(group.get(), f.name, f.values, n, static_cast<hsize_t>(f.components),
                               f.kind != FieldKind::scalar, dcpl.get(), file),
                 H5Dclose, where);
      string_attribute(set.get(), "kind", kind_name(f.kind), file);
      if (!f.component_names.empty()) string_attribute(set.get(), "components", f.component_names, file);
    }
  }
  check(H5Fflush(h5.get(), H5F_SCOPE_GLOBAL), "cannot flush the HDF5 image of " + file);
  const ssize_t size = H5Fget_file_image(h5.get(), nullptr, 0);
  if (size <= 0) throw Error("cannot size the HDF5 image of " + file);
  std::vector<char> image(static_cast<std::size_t>(size));
  if (H5Fget_file_image(h5.get(), image.data(), image.size()) != size) throw Error("cannot copy the HDF5 image of " + file);
  return image;
}

#endif  // HULLPOINT_HAS_HDF5

}  // namespace

bool snapshots_supported() {
#ifdef HULLPOINT_HAS_HDF5
  return true;
#else
  return false;
#endif
}

void write_snapshot(const std::filesystem::path& h5_path, const Snapshot& snapshot) {
  ScopedRegion region("hullpoint::io::write_snapshot");
  validate_snapshot(snapshot);
#ifdef HULLPOINT_HAS_HDF5
  const auto image = hdf5_image(h5_path, snapshot);
  write_file_atomically(h5_path, [&](std::ostream& out) { out.write(image.data(), static_cast<std::streamsize>(image.size())); });
  auto sidecar = h5_path;
  sidecar.replace_extension(".xmf");
  const std::string grid = xdmf_snapshot_grid(snapshot, h5_path.filename().string());
  write_file_atomically(sidecar, [&](std::ostream& out) { out << xdmf_head << grid << xdmf_tail; });
#else
  (void)h5_path;
  throw Error("cannot write snapshot " + h5_path.string() + ": hullpoint was built without HDF5 (HULLPOINT_ENABLE_HDF5=OFF)");
#endif
}

SnapshotSeries::SnapshotSeries(std::filesystem::path dir, std::string prefix)
    : dir_(std::move(dir)), prefix_(std::move(prefix)) {
  if (!valid_name(prefix_)) throw Error("snapshot series prefix '" + prefix_ + "' must match [A-Za-z0-9_]+");
}

std::filesystem::path SnapshotSeries::series_path() const { return dir_ / (prefix_ + ".xmf"); }

std::filesystem::path SnapshotSeries::snapshot_path(std::int64_t step) const {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%08lld", static_cast<long long>(step));
  return dir_ / (prefix_ + "_" + digits + ".h5");
}

std::filesystem::path SnapshotSeries::write(const Snapshot& snapshot) {
  ScopedRegion region("hullpoint::io::SnapshotSeries::write");
  if (!entries_.empty() && snapshot.step <= entries_.back().step)
    throw Error("snapshot series " + series_path().string() + ": step " + std::to_string(snapshot.step) +
                " does not follow step " + std::to_string(entries_.back().step));
  const auto path = snapshot_path(snapshot.step);
  write_snapshot(path, snapshot);
  entries_.push_back({snapshot.step, snapshot.time, xdmf_snapshot_grid(snapshot, path.filename().string())});
  write_series();
  return path;
}

void SnapshotSeries::resume(std::int64_t step) {
  ScopedRegion region("hullpoint::io::SnapshotSeries::resume");
  entries_.clear();
  std::error_code ec;
  const std::regex pattern(prefix_ + "_([0-9]+)\\.xmf");
  for (const auto& item : std::filesystem::directory_iterator(dir_, ec)) {
    std::smatch m;
    const std::string name = item.path().filename().string();
    if (!std::regex_match(name, m, pattern)) continue;
    const std::int64_t s = std::stoll(m[1].str());
    if (s > step) continue;
    std::ifstream in(item.path());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // The sidecar is ours: its one top-level Grid sits between the Domain tags.
    const auto begin = text.find("    <Grid ");
    const auto end = text.rfind("  </Domain>");
    const auto time_at = text.find("<Time Value=\"");
    if (begin == std::string::npos || end == std::string::npos || time_at == std::string::npos || end < begin)
      throw Error("snapshot sidecar " + item.path().string() + " is not one hullpoint wrote");
    const double time = std::stod(text.substr(time_at + 13));
    entries_.push_back({s, time, text.substr(begin, end - begin)});
  }
  std::sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) { return a.step < b.step; });
  write_series();
}

std::size_t SnapshotSeries::clear() {
  entries_.clear();
  return remove_files_matching(dir_, std::regex(prefix_ + "(_[0-9]+\\.(h5|xmf)|\\.xmf)"));
}

void SnapshotSeries::write_series() const {
  write_file_atomically(series_path(), [&](std::ostream& out) {
    out << xdmf_head;
    out << "    <Grid Name=\"" << prefix_ << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& e : entries_) out << e.grid;
    out << "    </Grid>\n";
    out << xdmf_tail;
  });
}

}  // namespace hullpoint::io
