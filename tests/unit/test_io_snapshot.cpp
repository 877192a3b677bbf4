// Snapshots: point sets from Views of either layout come out row-major,
// inconsistent snapshots are refused naming the set and field, the XDMF
// grid holds what ParaView needs, series steps must increase, and a write
// that fails half way (full disk) leaves no file under the final name and
// the previous snapshot intact. (tests/verification reads the files with
// h5py.)
#include <hullpoint/core/error.hpp>
#include <hullpoint/core/geometry.hpp>
#include <hullpoint/io/snapshot.hpp>

#include <catch2/catch.hpp>

#include "io_test_support.hpp"

#include <fstream>
#include <iterator>

namespace fs = std::filesystem;
using hullpoint::io::FieldKind;
using hullpoint::io::PointSetSnapshot;
using hullpoint::io::Snapshot;
using Catch::Contains;

namespace {

// A 3-point rz set: positions, one scalar, one vector, the 4-component stress.
PointSetSnapshot small_set(int n = 3) {
  Kokkos::View<double**, Kokkos::LayoutLeft, Kokkos::HostSpace> x("hullpoint::test::x", n, 2);
  Kokkos::View<double**, Kokkos::LayoutRight, Kokkos::HostSpace> S("hullpoint::test::S", n, 4);
  Kokkos::View<double*, Kokkos::HostSpace> rho("hullpoint::test::rho", n);
  for (int i = 0; i < n; ++i) {
    x(i, 0) = i;
    x(i, 1) = 10 + i;
    rho(i) = 0.5 * i;
    for (int c = 0; c < 4; ++c) S(i, c) = 10 * i + c;
  }
  PointSetSnapshot s("stress_points", 2);
  s.positions(x).scalar("rho", rho).vector("u", x).tensor("S", S, hullpoint::io::tensor_component_names<hullpoint::Axisymmetric2D>());
  return s;
}

}  // namespace

TEST_CASE("point sets copy Views of any layout in row-major order", "[io][snapshot]") {
  const auto s = small_set();
  CHECK(s.size() == 3);
  CHECK(s.positions() == std::vector<double>{0, 10, 1, 11, 2, 12});
  REQUIRE(s.fields().size() == 3);
  CHECK(s.fields()[0].values == std::vector<double>{0, 0.5, 1});
  CHECK(s.fields()[1].kind == FieldKind::vector);
  CHECK(s.fields()[2].components == 4);
  CHECK(s.fields()[2].values[4] == 10);  // point 1, component 0
  CHECK(s.fields()[2].component_names == "rr,zz,rz,tt");
  CHECK(hullpoint::io::tensor_component_names<hullpoint::Planar2D>() == "xx,yy,xy");
  CHECK(hullpoint::io::tensor_component_names<hullpoint::Cartesian3D>() == "xx,yy,zz,yz,xz,xy");
}

TEST_CASE("inconsistent snapshots are refused naming the set and field", "[io][snapshot]") {
  CHECK_THROWS_WITH(PointSetSnapshot("stress points", 2), Contains("name 'stress points' must match"));
  CHECK_THROWS_WITH(PointSetSnapshot("s", 4), Contains("dim 4 is not 2 or 3"));
  auto s = small_set();
  CHECK_THROWS_WITH(s.scalar("rho", std::vector<double>{1, 2, 3}), Contains("field rho is given twice"));
  CHECK_THROWS_WITH(s.scalar("e", std::vector<double>{1, 2}), Contains("field e has 2 points, the set 3"));
  CHECK_THROWS_WITH(s.scalar("x", std::vector<double>{1, 2, 3}), Contains("not be 'x'"));
  CHECK_THROWS_WITH(s.add({"v", FieldKind::vector, 3, std::vector<double>(9, 0.0), ""}),
                    Contains("field v: a vector has dim = 2 components, not 3"));
  CHECK_THROWS_WITH(s.add({"T", FieldKind::tensor, 3, std::vector<double>(9, 0.0), "xx,yy"}),
                    Contains("component names 'xx,yy' are not 3 comma-separated"));
  CHECK_THROWS_WITH(s.set_positions(std::vector<double>(8, 0.0)), Contains("4 positions, but field rho"));

  Snapshot snap;
  CHECK_THROWS_WITH(hullpoint::io::validate_snapshot(snap), Contains("holds no point set"));
  snap.sets.push_back(small_set());
  snap.sets.push_back(small_set());
  CHECK_THROWS_WITH(hullpoint::io::validate_snapshot(snap), Contains("stress_points is given twice"));
  snap.sets.pop_back();
  PointSetSnapshot nopos("velocity_points", 2);
  nopos.scalar("mass", std::vector<double>{1, 2});
  snap.sets.push_back(nopos);
  CHECK_THROWS_WITH(hullpoint::io::validate_snapshot(snap), Contains("velocity_points has no positions"));
  snap.sets.pop_back();
  PointSetSnapshot three("velocity_points", 3);
  three.set_positions({0, 0, 0});
  snap.sets.push_back(three);
  CHECK_THROWS_WITH(hullpoint::io::validate_snapshot(snap), Contains("has dim 3, set stress_points dim 2"));
  snap.sets.pop_back();
  // A scalar that would collide with a tensor component's XDMF name.
  auto clash = small_set();
  clash.scalar("S_rz", std::vector<double>{1, 2, 3});
  snap.sets[0] = clash;
  CHECK_THROWS_WITH(hullpoint::io::validate_snapshot(snap), Contains("both appear as S_rz"));
}

TEST_CASE("the XDMF grid of a snapshot", "[io][snapshot]") {
  Snapshot snap;
  snap.step = 12;
  snap.time = 1.0 / 3.0;
  snap.geometry = hullpoint::Axisymmetric2D::name;
  snap.sets.push_back(small_set());
  PointSetSnapshot empty("velocity_points", 2);
  empty.set_positions({});
  snap.sets.push_back(empty);
  const auto xml = hullpoint::io::xdmf_snapshot_grid(snap, "a.h5");
  CHECK_THAT(xml, Contains("CollectionType=\"Spatial\""));
  CHECK_THAT(xml, Contains("<Time Value=\"0.33333333333333331\"/>"));  // reads back as the same double
  CHECK_THAT(xml, Contains("TopologyType=\"Polyvertex\" NumberOfElements=\"3\""));
  CHECK_THAT(xml, Contains("GeometryType=\"XY\""));
  CHECK_THAT(xml, Contains("Dimensions=\"3 2\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">a.h5:/stress_points/x<"));
  CHECK_THAT(xml, Contains("Name=\"rho\" AttributeType=\"Scalar\""));
  CHECK_THAT(xml, Contains("Name=\"u\" AttributeType=\"Vector\""));
  CHECK_THAT(xml, Contains("Name=\"S_tt\" AttributeType=\"Scalar\""));
  CHECK_THAT(xml, Contains(">0 3 1 1 3 1</DataItem>"));  // column 3 (tt) of the (3, 4) dataset
  CHECK_THAT(xml, !Contains("velocity_points"));          // empty sets stay out of the XDMF
  CHECK_THAT(xml, !Contains("Matrix"));
}

#ifdef HULLPOINT_HAS_HDF5

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("snapshot series: files, steps in order and atomic writes", "[io][snapshot]") {
  const auto dir = hullpoint::test::scratch_dir("snapshot", "series");
  hullpoint::io::SnapshotSeries series(dir, "snap");
  Snapshot snap;
  snap.geometry = hullpoint::Axisymmetric2D::name;
  snap.sets.push_back(small_set());
  const auto first = series.write(snap);
  CHECK(first == dir / "snap_00000000.h5");
  CHECK(fs::exists(dir / "snap_00000000.xmf"));
  CHECK(fs::exists(series.series_path()));
  CHECK_THROWS_WITH(series.write(snap), Contains("step 0 does not follow step 0"));

  // A snapshot too big for the disk: no file under its name, the old ones intact.
  const auto h5_before = read_text(first);
  const auto series_before = read_text(series.series_path());
  Snapshot big = snap;
  big.step = 1;
  big.sets[0] = small_set(100000);  // ~7 MB
  {
    hullpoint::test::FileSizeLimit limit(256 * 1024);
    CHECK_THROWS(series.write(big));
  }
  CHECK_FALSE(fs::exists(dir / "snap_00000001.h5"));
  CHECK_FALSE(fs::exists(dir / "snap_00000001.xmf"));
  CHECK(hullpoint::test::partial_files(dir) == 0);
  CHECK(read_text(first) == h5_before);
  CHECK(read_text(series.series_path()) == series_before);
  CHECK(series.size() == 1);

  // Overwriting an existing snapshot that fails half way keeps the old file.
  {
    hullpoint::test::FileSizeLimit limit(256 * 1024);
    big.step = 0;
    CHECK_THROWS(hullpoint::io::write_snapshot(first, big));
  }
  CHECK(read_text(first) == h5_before);
  CHECK(hullpoint::test::partial_files(dir) == 0);

  // The series lists later snapshots; resume(0) forgets them again.
  snap.step = 3;
  snap.time = 0.75;
  series.write(snap);
  CHECK(series.size() == 2);
  hullpoint::io::SnapshotSeries resumed(dir, "snap");
  resumed.resume(2);
  CHECK(resumed.size() == 1);
  CHECK(read_text(resumed.series_path()).find("snap_00000003.h5") == std::string::npos);
  resumed.resume(3);
  CHECK(resumed.size() == 2);
  CHECK(read_text(resumed.series_path()).find("snap_00000003.h5") != std::string::npos);

  // clear() removes the series' numbered files and its series file (a run
  // that stops before its first write must not leave an earlier run's),
  // nothing else in the folder.
  std::ofstream(dir / "snap_notes.txt") << "mine";
  std::ofstream(dir / "other_00000001.h5") << "not the series'";
  hullpoint::io::SnapshotSeries fresh(dir, "snap");
  CHECK(fresh.clear() == 5);  // steps 0 and 3, .h5 and .xmf each, and snap.xmf
  CHECK_FALSE(fs::exists(dir / "snap_00000000.h5"));
  CHECK_FALSE(fs::exists(dir / "snap_00000003.xmf"));
  CHECK_FALSE(fs::exists(fresh.series_path()));
  CHECK(fs::exists(dir / "snap_notes.txt"));
  CHECK(fs::exists(dir / "other_00000001.h5"));
  CHECK(fresh.clear() == 0);
}

#endif
