// Restart files: bit-exact round trip (NaN payloads, -0, subnormals, integer
// extremes, Views of any layout, the whole Noh dual state), every kind of
// damage detected with a message naming the file, and atomic writes: a
// failure in the middle of a write leaves no file under the final name and
// an existing one intact.
#include <hullpoint/core/error.hpp>
#include <hullpoint/io/atomic_file.hpp>
#include <hullpoint/io/particle_restart.hpp>
#include <hullpoint/io/restart.hpp>
#include <hullpoint/kernels/problems/noh_setup.hpp>

#include <catch2/catch.hpp>

#include "io_test_support.hpp"

#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>

namespace fs = std::filesystem;
using hullpoint::io::read_restart;
using hullpoint::io::RestartData;
using hullpoint::io::write_restart;

namespace {

fs::path scratch(const std::string& name) { return hullpoint::test::scratch_dir("restart", name); }

std::vector<unsigned char> bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& p, const std::vector<unsigned char>& b) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Doubles whose bits a text or a careless copy would change.
std::vector<double> awkward_doubles() {
  const double nan_payload = [] {
    std::uint64_t bits = 0x7ff8dead0000beefull;
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }();
  return {0.0, -0.0, 1.0 / 3.0, 5.0 / 3.0, std::numeric_limits<double>::denorm_min(),
          -std::numeric_limits<double>::max(), std::numeric_limits<double>::infinity(), nan_payload, 1e-310, 0.1};
}

RestartData sample() {
  RestartData r;
  r.app = "hullpoint-noh";
  r.geometry = "axisymmetric2d";
  r.dim = 2;
  r.step = 1234567890123ll;
  r.time = 59.999999999999993;
  r.put("awkward", awkward_doubles());
  r.put("matrix", std::vector<double>{1, 2, 3, 4, 5, 6}, {3, 2});
  r.put("ints", std::vector<std::int64_t>{std::numeric_limits<std::int64_t>::min(), -1, 0,
                                          std::numeric_limits<std::int64_t>::max()});
  r.put("flags", std::vector<std::uint32_t>{0u, 1u, 0xffffffffu});
  r.put("empty", std::vector<double>{});
  r.put_scalar("dt", 0.012345678901234567);
  r.put_integer("counter", -42);
  return r;
}

// Size of the fixed header (restart.hpp).
constexpr std::size_t header_bytes = 32;

}  // namespace

TEST_CASE("restart round trip is bit exact", "[io][restart]") {
  const auto dir = scratch("roundtrip");
  const auto file = dir / "state.restart";
  const auto r = sample();
  write_restart(file, r);
  const auto back = read_restart(file, {"hullpoint-noh", "axisymmetric2d", 2});
  CHECK(back.app == r.app);
  CHECK(back.geometry == r.geometry);
  CHECK(back.dim == 2);
  CHECK(back.step == r.step);
  CHECK(same_bits(back.time, r.time));
  CHECK(back.names() == r.names());
  const auto a = back.get<double>("awkward");
  const auto expect = awkward_doubles();
  REQUIRE(a.size() == expect.size());
  for (std::size_t k = 0; k < a.size(); ++k) CHECK(same_bits(a[k], expect[k]));
  CHECK(back.array("matrix").shape == std::vector<std::uint64_t>{3, 2});
  CHECK(back.get<double>("matrix") == std::vector<double>{1, 2, 3, 4, 5, 6});
  CHECK(back.get<std::int64_t>("ints") == r.get<std::int64_t>("ints"));
  CHECK(back.get<std::uint32_t>("flags") == std::vector<std::uint32_t>{0u, 1u, 0xffffffffu});
  CHECK(back.get<double>("empty").empty());
  CHECK(same_bits(back.scalar("dt"), 0.012345678901234567));
  CHECK(back.integer("counter") == -42);
  // Writing what was read gives the same file, byte for byte.
  write_restart(dir / "again.restart", back);
  CHECK(bytes_of(file) == bytes_of(dir / "again.restart"));
}

TEST_CASE("restart arrays from Views keep their logical order", "[io][restart]") {
  Kokkos::View<double**, Kokkos::LayoutLeft, Kokkos::HostSpace> left("hullpoint::test::left", 3, 2);
  Kokkos::View<double**, Kokkos::LayoutRight, Kokkos::HostSpace> right("hullpoint::test::right", 3, 2);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j) left(i, j) = right(i, j) = 10 * i + j + 0.5;
  RestartData r;
  r.put_view("left", left);
  r.put_view("right", right);
  CHECK(r.get<double>("left") == r.get<double>("right"));
  CHECK(r.get<double>("left") == std::vector<double>{0.5, 1.5, 10.5, 11.5, 20.5, 21.5});
  Kokkos::View<double**, Kokkos::LayoutLeft, Kokkos::HostSpace> back("hullpoint::test::back", 3, 2);
  r.get_view("right", back);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j) CHECK(back(i, j) == left(i, j));
  Kokkos::View<double**, Kokkos::LayoutLeft, Kokkos::HostSpace> wrong("hullpoint::test::wrong", 2, 3);
  CHECK_THROWS_WITH(r.get_view("left", wrong), Catch::Contains("'left' has shape (3, 2), expected (2, 3)"));
  CHECK_THROWS_WITH(r.get<std::int64_t>("left"), Catch::Contains("'left' holds float64, not int64"));
  CHECK_THROWS_WITH(r.array("nothing"), Catch::Contains("no array 'nothing'"));
}

TEST_CASE("restart of the Noh dual state is bit exact", "[io][restart]") {
  using G = hullpoint::Axisymmetric2D;
  hullpoint::noh::Setup setup;
  setup.spacing = 10.0;
  auto state = hullpoint::noh::initial_state<G>(Kokkos::DefaultHostExecutionSpace(), setup);
  // Give every field distinct non-trivial bits.
  auto& sp = state.stress;
  for (int i = 0; i < sp.size(); ++i) {
    sp.e(i) = 1.0 / (i + 3);
    sp.T(i) = -0.0;
    for (int c = 0; c < 4; ++c) sp.S(i, c) = (c + 1) * 1e-7 / (i + 1);
  }
  const auto dir = scratch("dual");
  RestartData r;
  r.app = "hullpoint-noh";
  r.step = 17;
  r.time = 12.5;
  hullpoint::io::put_particles<G>(r, state.stress, state.velocity);
  write_restart(dir / "noh.restart", r);

  const auto back = read_restart(dir / "noh.restart", {"hullpoint-noh", G::name, 2});
  decltype(state.stress) sp2;
  decltype(state.velocity) vp2;
  hullpoint::io::get_particles<G>(back, sp2, vp2);
  REQUIRE(sp2.size() == sp.size());
  REQUIRE(vp2.size() == state.velocity.size());
  const auto same = [](const auto& a, const auto& b) {
    REQUIRE(a.span() == b.span());
    return std::memcmp(a.data(), b.data(), a.span() * sizeof(*a.data())) == 0;
  };
  CHECK(same(sp.x, sp2.x));
  CHECK(same(sp.u, sp2.u));
  CHECK(same(sp.rho, sp2.rho));
  CHECK(same(sp.e, sp2.e));
  CHECK(same(sp.S, sp2.S));
  CHECK(same(sp.T, sp2.T));
  CHECK(same(sp.volume, sp2.volume));
  CHECK(same(sp.mass, sp2.mass));
  CHECK(same(sp.flags, sp2.flags));
  CHECK(same(state.velocity.x, vp2.x));
  CHECK(same(state.velocity.u, vp2.u));
  CHECK(same(state.velocity.mass, vp2.mass));
  CHECK(same(state.velocity.flags, vp2.flags));

  // Another geometry's state is refused, naming the file.
  hullpoint::StressPoints<2, Kokkos::HostSpace> sp3;
  hullpoint::VelocityPoints<2, Kokkos::HostSpace> vp3;
  CHECK_THROWS_WITH(hullpoint::io::get_particles<hullpoint::Planar2D>(back, sp3, vp3),
                    Catch::Contains("noh.restart") && Catch::Contains("geometry axisymmetric2d, expected planar2d"));
}

TEST_CASE("damaged restart files are refused with the reason", "[io][restart]") {
  const auto dir = scratch("damage");
  const auto good = dir / "good.restart";
  write_restart(good, sample());
  const auto bytes = bytes_of(good);
  const auto bad = dir / "bad.restart";
  const auto refused = [&](const std::vector<unsigned char>& b, const std::string& reason) {
    write_bytes(bad, b);
    CHECK_THROWS_WITH(read_restart(bad), Catch::Contains(bad.string()) && Catch::Contains(reason));
  };

  SECTION("truncated at any length") {
    for (std::size_t keep : {std::size_t{0}, std::size_t{5}, std::size_t{8}, std::size_t{31}, header_bytes + 1,
                             bytes.size() / 2, bytes.size() - 9, bytes.size() - 1}) {
      INFO("kept " << keep << " of " << bytes.size() << " bytes");
      refused({bytes.begin(), bytes.begin() + static_cast<long>(keep)}, "truncated");
    }
  }
  SECTION("one flipped bit anywhere in the payload") {
    for (std::size_t at = header_bytes; at < bytes.size() - 8; at += 7) {
      auto b = bytes;
      b[at] ^= 0x10;
      INFO("byte " << at);
      refused(b, "checksum mismatch");
    }
  }
  SECTION("wrong magic, version, byte order, trailer, extra bytes") {
    auto b = bytes;
    b[0] = 'X';
    refused(b, "not a hullpoint restart file");
    b = bytes;
    b[8] = 7;  // version 7
    refused(b, "format version 7, this build reads version 1");
    b = bytes;
    std::swap(b[12], b[15]);
    refused(b, "other byte order");
    b = bytes;
    b[b.size() - 1] ^= 1;
    refused(b, "trailer missing");
    b = bytes;
    b.push_back(0);
    refused(b, "1 unexpected bytes after the end");
  }
  SECTION("a different app, geometry or dimension than expected") {
    CHECK_THROWS_WITH(read_restart(good, {"hullpoint-taylor", "", 0}),
                      Catch::Contains("written by hullpoint-noh, not hullpoint-taylor"));
    CHECK_THROWS_WITH(read_restart(good, {"", "cartesian3d", 0}),
                      Catch::Contains("geometry axisymmetric2d, expected cartesian3d"));
    CHECK_THROWS_WITH(read_restart(good, {"", "", 3}), Catch::Contains("dimension 2, expected 3"));
  }
  SECTION("a missing file") {
    CHECK_THROWS_WITH(read_restart(dir / "absent.restart"), Catch::Contains("absent.restart: cannot open"));
  }
}

TEST_CASE("a failed write leaves no file under the final name and keeps an old one", "[io][atomic]") {
  const auto dir = scratch("atomic");
  SECTION("the writer throws half way") {
    const auto target = dir / "out.txt";
    CHECK_THROWS(hullpoint::io::write_file_atomically(target, [](std::ostream& out) {
      out << "half of it";
      throw hullpoint::Error("interrupted");
    }));
    CHECK_FALSE(fs::exists(target));
    hullpoint::io::write_file_atomically(target, [](std::ostream& out) { out << "complete"; });
    CHECK_THROWS(hullpoint::io::write_file_atomically(target, [](std::ostream& out) {
      out << "replacement, half";
      throw hullpoint::Error("interrupted");
    }));
    std::ifstream in(target);
    CHECK(std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()) == "complete");
    CHECK(hullpoint::test::partial_files(dir) == 0);
  }
  SECTION("the disk fills up during a restart write") {
    RestartData big = sample();
    big.put("bulk", std::vector<double>(1 << 17, 0.25));  // 1 MiB
    const auto target = dir / "big.restart";
    {
      hullpoint::test::FileSizeLimit limit(64 * 1024);
      CHECK_THROWS_WITH(write_restart(target, big), Catch::Contains("big.restart"));
    }
    CHECK_FALSE(fs::exists(target));
    write_restart(target, sample());
    const auto before = bytes_of(target);
    {
      hullpoint::test::FileSizeLimit limit(64 * 1024);
      CHECK_THROWS(write_restart(target, big));
    }
    CHECK(bytes_of(target) == before);
    CHECK_NOTHROW(read_restart(target));
    CHECK(hullpoint::test::partial_files(dir) == 0);
  }
}
