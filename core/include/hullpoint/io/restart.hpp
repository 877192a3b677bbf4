#pragma once
// Restart files: the complete state of a run as named raw arrays, read back
// bit for bit. A small versioned binary format, independent of HDF5:
//
//   offset  0  magic "HULLPTRS"            8 bytes
//           8  format version (1)          uint32
//          12  byte-order tag 0x01020304   uint32 (native order; a foreign-order file is refused)
//          16  payload size P              uint64
//          24  FNV-1a 64 of the payload    uint64
//          32  payload                     P bytes
//      32 + P  trailer "HPRSTEND"          8 bytes
//
// payload: app, geometry (each uint32 length + bytes), dim (int32),
// step (int64), time (float64), array count (uint32), then per array:
// name, type (uint8: 1 float64, 2 int64, 3 uint32), rank (uint32),
// extents (uint64 each), raw values in row-major order.
//
// The file is written under a temporary name and renamed; reading checks
// everything and throws hullpoint::Error naming the file and what is wrong.

#include <hullpoint/core/error.hpp>

#include <Kokkos_Core.hpp>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

namespace hullpoint::io {

constexpr std::uint32_t restart_format_version = 1;

enum class RestartType : std::uint8_t { f64 = 1, i64 = 2, u32 = 3 };

struct RestartArray {
  RestartType type = RestartType::f64;
  std::vector<std::uint64_t> shape;  // extents; empty for a single value
  std::vector<unsigned char> bytes;  // raw row-major values
  std::uint64_t count() const;
};

namespace detail {
template <class T>
constexpr RestartType restart_type_of() {
  if constexpr (std::is_same_v<T, double>) return RestartType::f64;
  else if constexpr (std::is_same_v<T, std::uint32_t>) return RestartType::u32;
  else {
    static_assert(std::is_integral_v<T> && std::is_signed_v<T> && sizeof(T) <= 8,
                  "hullpoint: restart arrays hold double, signed integers or uint32");
    return RestartType::i64;
  }
}
// Storage type of T in the file.
template <class T>
using restart_storage_t =
    std::conditional_t<std::is_same_v<T, double>, double, std::conditional_t<std::is_same_v<T, std::uint32_t>, std::uint32_t, std::int64_t>>;
}  // namespace detail

class RestartData {
 public:
  // Identity, checked when the file is read back.
  std::string app;       // e.g. "hullpoint-noh"
  std::string geometry;  // Geometry::name
  int dim = 0;
  std::int64_t step = 0;
  double time = 0.0;
  std::string source;  // file it was read from (for messages); empty when built in memory

  bool has(const std::string& name) const { return arrays_.count(name) != 0; }
  std::vector<std::string> names() const;
  const RestartArray& array(const std::string& name) const;  // throws naming the file and the array
  const std::map<std::string, RestartArray>& arrays() const { return arrays_; }

  // Stores values (row-major) of the given shape (default: one axis).
  template <class T>
  void put(const std::string& name, const std::vector<T>& values, std::vector<std::uint64_t> shape = {}) {
    using S = detail::restart_storage_t<T>;
    if (shape.empty()) shape = {static_cast<std::uint64_t>(values.size())};
    std::vector<S> stored(values.begin(), values.end());
    put_raw(name, detail::restart_type_of<T>(), std::move(shape), stored.data(), stored.size() * sizeof(S));
  }
  void put_scalar(const std::string& name, double value) {
    put_raw(name, RestartType::f64, {}, &value, sizeof value);
  }
  void put_integer(const std::string& name, std::int64_t value) {
    put_raw(name, RestartType::i64, {}, &value, sizeof value);
  }

  // A rank-1 or rank-2 View of any memory space and layout.
  template <class View>
  void put_view(const std::string& name, const View& v) {
    static_assert(Kokkos::is_view<View>::value && (View::rank == 1 || View::rank == 2),
                  "hullpoint: put_view takes a rank-1 or rank-2 View");
    using T = std::remove_const_t<typename View::value_type>;
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
    std::vector<T> values;
    std::vector<std::uint64_t> shape;
    if constexpr (View::rank == 1) {
      shape = {h.extent(0)};
      for (std::size_t i = 0; i < h.extent(0); ++i) values.push_back(h(i));
    } else {
      shape = {h.extent(0), h.extent(1)};
      for (std::size_t i = 0; i < h.extent(0); ++i)
        for (std::size_t j = 0; j < h.extent(1); ++j) values.push_back(h(i, j));
    }
    put(name, values, std::move(shape));
  }

  // Values of an array stored as T's storage type; throws on a type mismatch.
  template <class T>
  std::vector<T> get(const std::string& name) const {
    using S = detail::restart_storage_t<T>;
    const auto& a = typed(name, detail::restart_type_of<T>());
    std::vector<S> stored(a.count());
    if (!stored.empty()) std::memcpy(stored.data(), a.bytes.data(), a.bytes.size());
    return std::vector<T>(stored.begin(), stored.end());
  }
  double scalar(const std::string& name) const;
  std::int64_t integer(const std::string& name) const;

  // Copies an array into a View whose extents must match the stored shape.
  template <class View>
  void get_view(const std::string& name, const View& v) const {
    static_assert(Kokkos::is_view<View>::value && (View::rank == 1 || View::rank == 2),
                  "hullpoint: get_view takes a rank-1 or rank-2 View");
    using T = std::remove_const_t<typename View::value_type>;
    std::vector<std::uint64_t> want = {v.extent(0)};
    if constexpr (View::rank == 2) want.push_back(v.extent(1));
    require_shape(name, want);
    const auto values = get<T>(name);
    auto h = Kokkos::create_mirror_view(v);
    std::size_t k = 0;
    if constexpr (View::rank == 1) {
      for (std::size_t i = 0; i < h.extent(0); ++i) h(i) = values[k++];
    } else {
      for (std::size_t i = 0; i < h.extent(0); ++i)
        for (std::size_t j = 0; j < h.extent(1); ++j) h(i, j) = values[k++];
    }
    Kokkos::deep_copy(v, h);
  }

  // Throws unless the array exists with exactly this shape.
  void require_shape(const std::string& name, const std::vector<std::uint64_t>& shape) const;

  void put_raw(const std::string& name, RestartType type, std::vector<std::uint64_t> shape, const void* data,
               std::size_t bytes);

 private:
  const RestartArray& typed(const std::string& name, RestartType type) const;
  std::string where() const;

  std::map<std::string, RestartArray> arrays_;
};

// What the reader insists on; empty / 0 fields accept anything.
struct RestartExpectation {
  std::string app;
  std::string geometry;
  int dim = 0;
};

void write_restart(const std::filesystem::path& path, const RestartData& data);
RestartData read_restart(const std::filesystem::path& path, const RestartExpectation& expect = {});

}  // namespace hullpoint::io
