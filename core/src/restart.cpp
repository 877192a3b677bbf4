#include <hullpoint/core/error.hpp>
#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/io/atomic_file.hpp>
#include <hullpoint/io/restart.hpp>

#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

namespace hullpoint::io {

namespace {

constexpr char magic[8] = {'H', 'U', 'L', 'L', 'P', 'T', 'R', 'S'};
constexpr char trailer[8] = {'H', 'P', 'R', 'S', 'T', 'E', 'N', 'D'};
constexpr std::uint32_t byte_order_tag = 0x01020304u;
constexpr std::size_t header_bytes = 32;
// Generous bounds that only a corrupted file exceeds.
constexpr std::uint32_t max_rank = 8;
constexpr std::uint32_t max_name = 4096;

std::size_t element_size(RestartType type) { return type == RestartType::u32 ? 4 : 8; }

// FNV-1a 64: each byte step is a bijection of the state, so any one changed
// byte changes the sum.
std::uint64_t fnv1a(const unsigned char* data, std::size_t n) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::size_t k = 0; k < n; ++k) {
    h ^= data[k];
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string shape_text(const std::vector<std::uint64_t>& shape) {
  std::string s = "(";
  for (std::size_t k = 0; k < shape.size(); ++k) s += (k ? ", " : "") + std::to_string(shape[k]);
  return s + ")";
}

const char* type_name(RestartType t) {
  switch (t) {
    case RestartType::f64: return "float64";
    case RestartType::i64: return "int64";
    default: return "uint32";
  }
}

class Writer {
 public:
  template <class T>
  void put(const T& v) {
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  void put_string(const std::string& s) {
    put(static_cast<std::uint32_t>(s.size()));
    bytes.insert(bytes.end(), s.begin(), s.end());
  }
  std::vector<unsigned char> bytes;
};

// Bounds-checked reads from the payload; a short read means corruption
// (the checksum matched, so the writer was not hullpoint's).
class Reader {
 public:
  Reader(const unsigned char* data, std::size_t n, std::string file) : data_(data), n_(n), file_(std::move(file)) {}
  template <class T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, data_ + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  std::string get_string(const char* what) {
    const auto len = get<std::uint32_t>(what);
    if (len > max_name) fail(std::string(what) + " length " + std::to_string(len));
    need(len, what);
    std::string s(reinterpret_cast<const char*>(data_ + at_), len);
    at_ += len;
    return s;
  }
  const unsigned char* take(std::size_t n, const std::string& what) {
    need(n, what.c_str());
    const auto* p = data_ + at_;
    at_ += n;
    return p;
  }
  bool done() const { return at_ == n_; }
  [[noreturn]] void fail(const std::string& what) const {
    throw Error("restart " + file_ + ": malformed payload (" + what + ")");
  }

 private:
  void need(std::size_t n, const char* what) const {
    if (n > n_ - at_) fail(std::string("payload ends inside ") + what);
  }
  const unsigned char* data_;
  std::size_t n_;
  std::size_t at_ = 0;
  std::string file_;
};

}  // namespace

std::uint64_t RestartArray::count() const {
  std::uint64_t c = 1;
  for (auto e : shape) c *= e;
  return c;
}

std::string RestartData::where() const { return source.empty() ? std::string("restart data") : "restart " + source; }

std::vector<std::string> RestartData::names() const {
  std::vector<std::string> out;
  for (const auto& [name, a] : arrays_) out.push_back(name);
  return out;
}

const RestartArray& RestartData::array(const std::string& name) const {
  auto it = arrays_.find(name);
  if (it == arrays_.end()) throw Error(where() + ": no array '" + name + "'");
  return it->second;
}

const RestartArray& RestartData::typed(const std::string& name, RestartType type) const {
  const auto& a = array(name);
  if (a.type != type)
    throw Error(where() + ": array '" + name + "' holds " + type_name(a.type) + ", not " + type_name(type));
  return a;
}

double RestartData::scalar(const std::string& name) const {
  const auto& a = typed(name, RestartType::f64);
  if (a.count() != 1) throw Error(where() + ": '" + name + "' has shape " + shape_text(a.shape) + ", not one value");
  double v;
  std::memcpy(&v, a.bytes.data(), sizeof v);
  return v;
}

std::int64_t RestartData::integer(const std::string& name) const {
  const auto& a = typed(name, RestartType::i64);
  if (a.count() != 1) throw Error(where() + ": '" + name + "' has shape " + shape_text(a.shape) + ", not one value");
  std::int64_t v;
  std::memcpy(&v, a.bytes.data(), sizeof v);
  return v;
}

void RestartData::require_shape(const std::string& name, const std::vector<std::uint64_t>& shape) const {
  const auto& a = array(name);
  if (a.shape != shape)
    throw Error(where() + ": array '" + name + "' has shape " + shape_text(a.shape) + ", expected " + shape_text(shape));
}

void RestartData::put_raw(const std::string& name, RestartType type, std::vector<std::uint64_t> shape, const void* data,
                          std::size_t bytes) {
  if (name.empty() || name.size() > max_name) throw Error("restart array name '" + name + "' is empty or too long");
  if (shape.size() > max_rank) throw Error("restart array '" + name + "' has rank " + std::to_string(shape.size()));
  RestartArray a;
  a.type = type;
  a.shape = std::move(shape);
  if (a.count() * element_size(type) != bytes)
    throw Error("restart array '" + name + "': " + std::to_string(bytes) + " bytes do not fill shape " + shape_text(a.shape));
  const auto* p = static_cast<const unsigned char*>(data);
  a.bytes.assign(p, p + bytes);
  arrays_[name] = std::move(a);
}

void write_restart(const std::filesystem::path& path, const RestartData& data) {
  ScopedRegion region("hullpoint::io::write_restart");
  Writer payload;
  payload.put_string(data.app);
  payload.put_string(data.geometry);
  payload.put(static_cast<std::int32_t>(data.dim));
  payload.put(static_cast<std::int64_t>(data.step));
  payload.put(data.time);
  payload.put(static_cast<std::uint32_t>(data.arrays().size()));
  for (const auto& [name, a] : data.arrays()) {
    payload.put_string(name);
    payload.put(static_cast<std::uint8_t>(a.type));
    payload.put(static_cast<std::uint32_t>(a.shape.size()));
    for (auto e : a.shape) payload.put(static_cast<std::uint64_t>(e));
    payload.bytes.insert(payload.bytes.end(), a.bytes.begin(), a.bytes.end());
  }
  unsigned char header[header_bytes];
  const std::uint64_t payload_size = payload.bytes.size();
  const std::uint64_t checksum = fnv1a(payload.bytes.data(), payload.bytes.size());
  std::memcpy(header, magic, 8);
  std::memcpy(header + 8, &restart_format_version, 4);
  std::memcpy(header + 12, &byte_order_tag, 4);
  std::memcpy(header + 16, &payload_size, 8);
  std::memcpy(header + 24, &checksum, 8);
  write_file_atomically(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(header), static_cast<std::streamsize>(header_bytes));
    out.write(reinterpret_cast<const char*>(payload.bytes.data()), static_cast<std::streamsize>(payload.bytes.size()));
    out.write(trailer, 8);
  });
}

RestartData read_restart(const std::filesystem::path& path, const RestartExpectation& expect) {
  ScopedRegion region("hullpoint::io::read_restart");
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("restart " + file + ": cannot open for reading");
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw Error("restart " + file + ": read error");
  const auto size = bytes.size();

  if (size == 0) throw Error("restart " + file + ": empty file (truncated)");
  if (size < 8 || std::memcmp(bytes.data(), magic, 8) != 0) {
    if (size < 8 && std::memcmp(bytes.data(), magic, size) == 0)
      throw Error("restart " + file + ": truncated (" + std::to_string(size) + " bytes, not even a header)");
    throw Error("restart " + file + ": not a hullpoint restart file (bad magic)");
  }
  if (size < header_bytes)
    throw Error("restart " + file + ": truncated (" + std::to_string(size) + " bytes, the header alone is " +
                std::to_string(header_bytes) + ")");
  std::uint32_t version, order;
  std::uint64_t payload_size, checksum;
  std::memcpy(&version, bytes.data() + 8, 4);
  std::memcpy(&order, bytes.data() + 12, 4);
  std::memcpy(&payload_size, bytes.data() + 16, 8);
  std::memcpy(&checksum, bytes.data() + 24, 8);
  if (order != byte_order_tag) throw Error("restart " + file + ": written on a machine of the other byte order");
  if (version != restart_format_version)
    throw Error("restart " + file + ": format version " + std::to_string(version) + ", this build reads version " +
                std::to_string(restart_format_version));
  const std::uint64_t expected = header_bytes + payload_size + 8;
  if (payload_size > size || size < expected)
    throw Error("restart " + file + ": truncated (" + std::to_string(size) + " bytes, the header announces " +
                std::to_string(expected) + ")");
  if (size > expected)
    throw Error("restart " + file + ": " + std::to_string(size - expected) + " unexpected bytes after the end");
  if (std::memcmp(bytes.data() + header_bytes + payload_size, trailer, 8) != 0)
    throw Error("restart " + file + ": trailer missing (file corrupted)");
  const unsigned char* payload = bytes.data() + header_bytes;
  if (fnv1a(payload, payload_size) != checksum) throw Error("restart " + file + ": checksum mismatch (file corrupted)");

  Reader r(payload, payload_size, file);
  RestartData data;
  data.source = file;
  data.app = r.get_string("app");
  data.geometry = r.get_string("geometry");
  data.dim = r.get<std::int32_t>("dim");
  data.step = r.get<std::int64_t>("step");
  data.time = r.get<double>("time");
  const auto count = r.get<std::uint32_t>("array count");
  for (std::uint32_t k = 0; k < count; ++k) {
    const std::string name = r.get_string("array name");
    const auto type = r.get<std::uint8_t>("array type");
    if (type < 1 || type > 3) r.fail("array '" + name + "' type " + std::to_string(type));
    const auto rank = r.get<std::uint32_t>("array rank");
    if (rank > max_rank) r.fail("array '" + name + "' rank " + std::to_string(rank));
    std::vector<std::uint64_t> shape(rank);
    std::uint64_t n = 1;
    for (auto& e : shape) {
      e = r.get<std::uint64_t>("array extents");
      if (e != 0 && n > payload_size / e) r.fail("array '" + name + "' extents exceed the file");
      n *= e;
    }
    const auto t = static_cast<RestartType>(type);
    if (n > payload_size / element_size(t)) r.fail("array '" + name + "' extents exceed the file");
    const std::size_t nbytes = static_cast<std::size_t>(n) * element_size(t);
    if (data.has(name)) r.fail("array '" + name + "' appears twice");
    data.put_raw(name, t, std::move(shape), r.take(nbytes, "array '" + name + "'"), nbytes);
  }
  if (!r.done()) r.fail("bytes after the last array");

  if (!expect.app.empty() && data.app != expect.app)
    throw Error("restart " + file + ": written by " + data.app + ", not " + expect.app);
  if (!expect.geometry.empty() && data.geometry != expect.geometry)
    throw Error("restart " + file + ": geometry " + data.geometry + ", expected " + expect.geometry);
  if (expect.dim != 0 && data.dim != expect.dim)
    throw Error("restart " + file + ": dimension " + std::to_string(data.dim) + ", expected " + std::to_string(expect.dim));
  return data;
}

}  // namespace hullpoint::io
