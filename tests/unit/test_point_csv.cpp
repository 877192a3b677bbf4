// The point CSV reader of hullpoint-neighbors: what it accepts, and that
// every rejection names the file, line and column.
#include <hullpoint/core/error.hpp>
#include <hullpoint/io/point_csv.hpp>

#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace {

hullpoint::io::PointTable parse(const std::string& text) {
  std::istringstream in(text);
  return hullpoint::io::parse_point_csv(in, "pts.csv");
}

}  // namespace

TEST_CASE("point csv reads 2-D and 3-D points column-major", "[io][point_csv]") {
  const auto t2 = parse("x,y\n0,1\n2.5,-3e-2\n");
  REQUIRE(t2.dim == 2);
  REQUIRE(t2.rows == 2);
  CHECK(t2.x == std::vector<double>{0.0, 2.5, 1.0, -3e-2});
  CHECK(t2.line == std::vector<int>{2, 3});
  CHECK_FALSE(t2.has_boundary());
  CHECK_FALSE(t2.has_normals());

  const auto t3 = parse("x,y,z\n1,2,3\n4,5,6\n7,8,9");  // no final newline
  REQUIRE(t3.dim == 3);
  REQUIRE(t3.rows == 3);
  CHECK(t3.coordinate(1, 0) == 4.0);
  CHECK(t3.coordinate(2, 2) == 9.0);
}

TEST_CASE("point csv takes optional columns in any order", "[io][point_csv]") {
  const auto t = parse("\xEF\xBB\xBF boundary , ny, y ,nx,x\r\n1, 0, 2, 1, 3\r\n\r\n  \n0,0.6,5,0.8,4\r\n");
  REQUIRE(t.dim == 2);
  REQUIRE(t.rows == 2);
  CHECK(t.x == std::vector<double>{3.0, 4.0, 2.0, 5.0});
  CHECK(t.boundary == std::vector<int>{1, 0});
  CHECK(t.normals == std::vector<double>{1.0, 0.8, 0.0, 0.6});
  CHECK(t.line == std::vector<int>{2, 5});  // blank lines skipped, still counted

  const auto t3 = parse("x,y,z,nx,ny,nz\n0,0,0,0,0,1\n");
  CHECK(t3.normals == std::vector<double>{0.0, 0.0, 1.0});
}

TEST_CASE("point csv rejects malformed input naming line and column", "[io][point_csv]") {
  using Catch::Contains;
  CHECK_THROWS_WITH(parse(""), Contains("pts.csv: empty file"));
  CHECK_THROWS_WITH(parse("\n  \n"), Contains("pts.csv: empty file"));
  CHECK_THROWS_WITH(parse("x,y\n"), Contains("pts.csv: no data rows"));
  CHECK_THROWS_WITH(parse("x,y\n\n"), Contains("no data rows"));
  CHECK_THROWS_WITH(parse("x,y,w\n1,2,3\n"), Contains("pts.csv, line 1, column 3 (w): unknown column"));
  CHECK_THROWS_WITH(parse("x,,y\n"), Contains("line 1, column 2: empty column name"));
  CHECK_THROWS_WITH(parse("x,y,x\n"), Contains("column 3 (x): column x appears twice"));
  CHECK_THROWS_WITH(parse("x,z\n1,2\n"), Contains("needs columns x and y"));
  CHECK_THROWS_WITH(parse("1,2\n3,4\n"), Contains("line 1, column 1 (1): unknown column"));
  CHECK_THROWS_WITH(parse("x,y,nx\n1,2,3\n"), Contains("need columns nx and ny"));
  CHECK_THROWS_WITH(parse("x,y,z,nx,ny\n1,2,3,4,5\n"), Contains("need columns nx, ny and nz"));
  CHECK_THROWS_WITH(parse("x,y,nx,ny,nz\n1,2,3,4,5\n"), Contains("nz without z"));
  CHECK_THROWS_WITH(parse("x,y\n1,2\n3\n"), Contains("pts.csv, line 3: 1 fields, expected 2"));
  CHECK_THROWS_WITH(parse("x,y\n1,2\n3,4,5\n"), Contains("line 3: 3 fields, expected 2"));
  CHECK_THROWS_WITH(parse("x,y\n1,abc\n"), Contains("pts.csv, line 2, column 2 (y): \"abc\" is not a number"));
  CHECK_THROWS_WITH(parse("x,y\n1,2x\n"), Contains("column 2 (y): \"2x\" is not a number"));
  CHECK_THROWS_WITH(parse("x,y\n1, \n"), Contains("line 2, column 2 (y): empty field"));
  CHECK_THROWS_WITH(parse("x,y\n0,0\nnan,1\n"), Contains("line 3, column 1 (x): \"nan\" is not a finite number"));
  CHECK_THROWS_WITH(parse("x,y\n-inf,1\n"), Contains("column 1 (x): \"-inf\" is not a finite number"));
  CHECK_THROWS_WITH(parse("x,y\n1e999,1\n"), Contains("\"1e999\" is not a finite number"));
  CHECK_THROWS_WITH(parse("x,y,boundary\n1,1,2\n"), Contains("line 2, column 3 (boundary): \"2\" is not 0 or 1"));
  CHECK_THROWS_WITH(parse("x,y\n\"1\",2\n"), Contains("is not a number"));
}

TEST_CASE("point csv files: missing, directory and a real file", "[io][point_csv]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("hullpoint_point_csv_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  CHECK_THROWS_WITH(hullpoint::io::read_point_csv(dir / "missing.csv"),
                    Catch::Contains("cannot open") && Catch::Contains("missing.csv") &&
                        Catch::Contains("No such file"));
  CHECK_THROWS_WITH(hullpoint::io::read_point_csv(dir), Catch::Contains("is a directory"));
  {
    std::ofstream out(dir / "p.csv");
    out << "x,y\n1,2\n,3\n";
  }
  CHECK_THROWS_WITH(hullpoint::io::read_point_csv(dir / "p.csv"),
                    Catch::Contains((dir / "p.csv").string() + ", line 3, column 1 (x): empty field"));
  {
    std::ofstream out(dir / "p.csv");
    out << "x,y\n1,2\n";
  }
  CHECK(hullpoint::io::read_point_csv(dir / "p.csv").rows == 1);
  fs::remove_all(dir);
}
