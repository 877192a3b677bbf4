// summary.json (the common fields DESIGN.md fixes, atomic write, a missing
// field refused) and the progress line (at most once per interval, silent
// when quiet, a linear estimate of the time left).
#include "io_test_support.hpp"

#include <hullpoint/core/error.hpp>
#include <hullpoint/io/json_summary.hpp>
#include <hullpoint/io/progress.hpp>

#include <catch2/catch.hpp>

#include <Kokkos_Core.hpp>

#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) { return hullpoint::test::scratch_dir("summary", name); }

hullpoint::io::RunSummary run() {
  hullpoint::io::RunSummary s;
  s.app = "hullpoint-noh";
  hullpoint::io::describe_backend(Kokkos::DefaultHostExecutionSpace(), s);
  s.geometry = "axisymmetric2d";
  s.n_stress_points = 2601;
  s.n_velocity_points = 2500;
  s.steps = 812;
  s.t_final = 60.0;
  s.wall_seconds = 3.25;
  return s;
}

}  // namespace

TEST_CASE("summary.json holds the common fields", "[io][summary]") {
  const auto dir = scratch("common");
  auto j = hullpoint::io::summary_common(run());
  j["shock_radius"] = 19.5;
  j["not_a_number"] = std::numeric_limits<double>::quiet_NaN();
  hullpoint::io::write_summary(dir / "summary.json", j);

  std::ifstream in(dir / "summary.json");
  const auto back = nlohmann::json::parse(in);
  for (const auto& key : hullpoint::io::summary_required_keys()) CHECK(back.contains(key));
  CHECK(hullpoint::io::summary_required_keys().size() == 10);
  CHECK(back["app"] == "hullpoint-noh");
  CHECK(back["version"] == hullpoint::io::library_version());
  CHECK(back["backend"] == std::string(Kokkos::DefaultHostExecutionSpace::name()));
  CHECK(back["threads"].get<int>() == Kokkos::DefaultHostExecutionSpace().concurrency());
  CHECK(back["n_stress_points"] == 2601);
  CHECK(back["n_velocity_points"] == 2500);
  CHECK(back["steps"] == 812);
  CHECK(back["t_final"] == 60.0);
  CHECK(back["wall_seconds"] == 3.25);
  CHECK(back["shock_radius"] == 19.5);
  CHECK(back["not_a_number"].is_null());  // JSON has no NaN
  CHECK(hullpoint::io::library_version().find('.') != std::string::npos);
}

TEST_CASE("a summary without a required field is not written", "[io][summary]") {
  const auto dir = scratch("missing");
  auto j = hullpoint::io::summary_common(run());
  j.erase("wall_seconds");
  CHECK_THROWS_WITH(hullpoint::io::write_summary(dir / "summary.json", j),
                    Catch::Contains("lacks the required field \"wall_seconds\""));
  CHECK_FALSE(fs::exists(dir / "summary.json"));
  CHECK_THROWS_WITH(hullpoint::io::write_summary(dir / "summary.json", nlohmann::json::array()),
                    Catch::Contains("is not a JSON object"));
}

TEST_CASE("the progress line appears at most once per interval", "[io][progress]") {
  double now = 100.0;
  std::ostringstream out;
  hullpoint::io::Progress p(0.0, 60.0, false, out, [&] { return now; }, 1.0);
  CHECK_FALSE(p.update(1, 0.1, 0.1));  // nothing within the first second
  now = 100.5;
  CHECK_FALSE(p.update(2, 0.2, 0.1));
  now = 101.0;
  CHECK(p.update(3, 6.0, 0.1));  // 1 s for 6 of 60 us: 9 s left
  CHECK(out.str().find("step 3") != std::string::npos);
  CHECK(out.str().find("t = 6 us") != std::string::npos);
  CHECK(out.str().find("dt = 0.1 us") != std::string::npos);
  CHECK(out.str().find("~ 9 s left") != std::string::npos);
  CHECK(p.estimate_left(6.0) == Approx(9.0).epsilon(1e-12));
  now = 101.9;
  CHECK_FALSE(p.update(4, 7.0, 0.1));
  now = 102.0;
  CHECK(p.update(5, 8.0, 0.1));
  const std::string text = out.str();
  const auto lines = std::count(text.begin(), text.end(), '\n');
  CHECK(lines == 2);
  p.finish(9, 60.0);
  CHECK(out.str().find("done: 9 steps, t = 60 us") != std::string::npos);

  std::ostringstream silent;
  hullpoint::io::Progress q(0.0, 60.0, true, silent, [&] { return now += 10.0; }, 1.0);
  CHECK_FALSE(q.update(1, 1.0, 0.1));
  q.finish(1, 60.0);
  CHECK(silent.str().empty());
}
