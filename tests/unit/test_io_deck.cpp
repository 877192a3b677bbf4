// TOML decks: typed access and the validation helpers, each failure kind
// with a message naming the deck and the key; the hullpoint-noh schema and
// every shipped Noh deck.
#include <hullpoint/core/error.hpp>
#include <hullpoint/io/deck.hpp>

#include "noh_config.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

using hullpoint::io::Deck;
using Catch::Contains;

namespace {

const char* const sample_text = R"(title = "sample"
[gas]
gamma = 1.4
rho0 = 1
name = "air"
[time]
steps = 100
on = true
list = [1, 2.5, 3]
)";

// A complete, valid hullpoint-noh deck to break one key at a time.
const char* const noh_text = R"([problem]
geometry = "rz"
[mesh]
spacing = 2.0
extent = 100.0
[gas]
gamma = 1.6666666666666667
rho0 = 1.0
inflow_speed = 1.0
[viscosity]
a1 = 0.75
a2 = 4.0
[time]
cfl = 0.8
t_end = 60.0
growth_cap = 1.1
[output]
snapshot_interval = 10.0
restart_interval = 20.0
)";

// noh_text with `line` (e.g. "gamma = 1.6666666666666667") replaced.
std::string noh_with(const std::string& line, const std::string& replacement) {
  std::string s = noh_text;
  const auto at = s.find(line);
  REQUIRE(at != std::string::npos);
  s.replace(at, line.size(), replacement);
  return s;
}

}  // namespace

TEST_CASE("deck values are read with their types", "[io][deck]") {
  const auto deck = Deck::from_string(sample_text, "sample.toml");
  CHECK(deck.name() == "sample.toml");
  CHECK(deck.number("gas.gamma") == 1.4);
  CHECK(deck.number("gas.rho0") == 1.0);  // an integer is a number
  CHECK(deck.string("gas.name") == "air");
  CHECK(deck.string("title") == "sample");
  CHECK(deck.integer("time.steps") == 100);
  CHECK(deck.boolean("time.on"));
  CHECK(deck.numbers("time.list") == std::vector<double>{1, 2.5, 3});
  CHECK(deck.number("gas.cv", 0.5) == 0.5);  // missing: the fallback
  CHECK(deck.has("gas.gamma"));
  CHECK_FALSE(deck.has("gas.cv"));
  CHECK_FALSE(deck.has("gas.gamma.x"));
  CHECK(deck.line("gas.gamma") == 3);
  CHECK(deck.describe("gas.gamma") == "[gas] gamma = 1.4");
  CHECK(Deck::describe_key("a.b.c") == "[a.b] c");
}

TEST_CASE("each deck error names the deck and the key", "[io][deck]") {
  const auto deck = Deck::from_string(sample_text, "sample.toml");
  SECTION("missing required key") {
    CHECK_THROWS_WITH(deck.number("gas.cv"), "hullpoint: deck sample.toml: missing required key [gas] cv");
    CHECK_THROWS_WITH(hullpoint::io::require_positive(deck, "gas.cv"), Contains("missing required key [gas] cv"));
  }
  SECTION("wrong type") {
    CHECK_THROWS_WITH(deck.number("gas.name"),
                      "hullpoint: deck sample.toml: [gas] name = \"air\" must be a number (it is a string)");
    CHECK_THROWS_WITH(deck.integer("gas.gamma"), Contains("[gas] gamma = 1.4 must be an integer (it is a float)"));
    CHECK_THROWS_WITH(deck.string("time.steps"), Contains("[time] steps = 100 must be a string (it is an integer)"));
    CHECK_THROWS_WITH(deck.boolean("gas.rho0"), Contains("[gas] rho0 = 1 must be true or false"));
    CHECK_THROWS_WITH(deck.number("gas"), Contains("gas = {...} must be a number (it is a table)"));
    CHECK_THROWS_WITH(deck.integers("time.list"), Contains("[time] list") && Contains("element 1 is a float"));
    // A fallback does not excuse a present key of the wrong type.
    CHECK_THROWS_WITH(deck.number("gas.name", 1.0), Contains("must be a number"));
  }
  SECTION("non-physical values") {
    namespace io = hullpoint::io;
    CHECK_THROWS_WITH(io::require_greater(deck, "gas.gamma", 1.5),
                      "hullpoint: deck sample.toml: [gas] gamma = 1.4 must be > 1.5");
    CHECK_THROWS_WITH(io::require_in_range(deck, "gas.gamma", 0.0, 1.0), Contains("[gas] gamma = 1.4 must be in [0, 1]"));
    CHECK_THROWS_WITH(io::require_at_least(deck, "time.steps", 101), Contains("[time] steps = 100 must be >= 101"));
    CHECK_THROWS_WITH(io::require_one_of(deck, "gas.name", {"argon", "helium"}),
                      Contains("[gas] name = \"air\" must be one of \"argon\", \"helium\""));
    const auto neg = Deck::from_string("[a]\nx = -1.0\ny = 0\nz = nan\nw = inf\nn = -3\n", "neg.toml");
    CHECK_THROWS_WITH(io::require_positive(neg, "a.x"), "hullpoint: deck neg.toml: [a] x = -1 must be > 0");
    CHECK_THROWS_WITH(io::require_positive(neg, "a.y"), Contains("[a] y = 0 must be > 0"));
    CHECK(io::require_nonnegative(neg, "a.y") == 0.0);
    CHECK_THROWS_WITH(io::require_nonnegative(neg, "a.x"), Contains("[a] x = -1 must be >= 0"));
    CHECK_THROWS_WITH(io::require_positive(neg, "a.z"), Contains("[a] z = nan must be finite"));
    CHECK_THROWS_WITH(io::require_positive(neg, "a.w"), Contains("[a] w = inf must be finite"));
    CHECK_THROWS_WITH(io::require_positive_integer(neg, "a.n"), Contains("[a] n = -3 must be a positive integer"));
    CHECK(io::require_positive(neg, "a.absent", 2.0) == 2.0);
  }
  SECTION("unknown keys and sections") {
    const std::vector<std::string> known = {"title", "gas.gamma", "gas.rho0", "gas.name", "time.steps", "time.on",
                                            "time.list"};
    CHECK_NOTHROW(deck.reject_unknown(known));
    const auto typo = Deck::from_string("[gas]\ngama = 1.4\n", "typo.toml");
    CHECK_THROWS_WITH(typo.reject_unknown(known),
                      "hullpoint: deck typo.toml: unknown key [gas] gama (line 2); known keys in [gas]: gamma, rho0, name");
    const auto section = Deck::from_string("[gsa]\ngamma = 1.4\n", "typo.toml");
    CHECK_THROWS_WITH(section.reject_unknown(known), Contains("unknown section [gsa] (line 1)"));
    const auto top = Deck::from_string("titel = \"x\"\n", "typo.toml");
    CHECK_THROWS_WITH(top.reject_unknown(known), Contains("unknown key titel (line 1); known keys at the top level: title"));
  }
  SECTION("syntax errors and unreadable files") {
    CHECK_THROWS_WITH(Deck::from_string("[gas]\ngamma = = 1\n", "broken.toml"),
                      Contains("deck broken.toml: TOML syntax error at line 2"));
    CHECK_THROWS_WITH(Deck::from_file("/nonexistent/deck.toml"), Contains("deck /nonexistent/deck.toml: cannot open"));
  }
}

// Text that toml++ 3.3.0 does not report but misreads (core/src/toml_text.hpp):
// undefined behaviour on some non-ASCII characters, an assertion on a table
// header without a key. The reader refuses it first, naming line and
// column; the sanitizer build runs this and fails on any such behaviour.
TEST_CASE("text toml++ would misread is a syntax error naming line and column", "[io][deck]") {
  const std::string outside = " stands outside a string or comment";
  const std::string backslash = " follows a line-ending backslash";
  const std::string header = "a table header must begin with a key (a letter, digit, _, - or a quote), not ";
  struct Bad {
    const char* text;
    int line, column;
    std::string what;
  };
  const Bad bad[] = {
      {"a = 1 \u00e9\n", 1, 7, "the character U+00E9" + outside},                // after a value
      {"[s]\nx = 2.5 \u00b3\n", 2, 9, "the character U+00B3" + outside},         // a unit after a number
      {"\u00e9 = 1\n", 1, 1, "the character U+00E9" + outside},                  // a key
      {"a = \"\u00e9\" \u00d7\n", 1, 9, "the character U+00D7" + outside},       // after a string holding one
      {"a = '''x'''''\u3001\n", 1, 14, "the character U+3001" + outside},        // after a literal ending in quotes
      {"a = \"\"\"x\"\"\"\"\"\n\u00a0b = 1\n", 2, 1, "the character U+00A0" + outside},  // a no-break space
      {"a = \xff\n", 1, 5, "the character U+FFFD" + outside},                    // not UTF-8
      {"a = \"\"\"\n\u00e9\\\n  \u00e9\"\"\"\n", 3, 3, "the character U+00E9" + backslash},
      {"a = \"\"\"x\\ \u00e9\"\"\"\n", 1, 11, "the character U+00E9" + backslash},
      {"[.a]\n", 1, 2, header + "U+002E ('.')"},
      {"x = 1\n  [[ $a]]\n", 2, 6, header + "U+0024 ('$')"},
      {"[\x7f" "b]\n", 1, 2, header + "U+007F"},
      {"x = 1\n[\n", 2, 2, header + "the end of the line"},
      {"[[ ", 1, 4, header + "the end of the deck"},
  };
  for (const auto& b : bad) {
    INFO(b.text);
    const std::string want = "deck t.toml: TOML syntax error at line " + std::to_string(b.line) + ", column " +
                             std::to_string(b.column) + ": " + b.what;
    CHECK_THROWS_WITH(Deck::from_string(b.text, "t.toml"), Contains(want));
  }
  // Where TOML allows them they are read as written, and brackets inside
  // values are no table headers.
  const auto ok = Deck::from_string(
      "# Gr\u00fcneisen \u00b3\n"
      "a = \"\u00e9\\\"\u00e9\"  # \u00d7\n"
      "b = '\u00e9'\n"
      "c = \"\"\"\n\u00e9\\\n  x\u00e9\"\"\"\n"
      "d = '''\u00e9\n\u00e9'''\n"
      "\"\u00e9\" = 1\n"
      "e = [\n  [+1],\n  [ \"[.x]\" ],\n]\n"
      "[ \"s\" ]\n"
      "f = { g = [ 1 ] }\n",
      "ok.toml");
  CHECK(ok.string("a") == "\u00e9\"\u00e9");
  CHECK(ok.string("b") == "\u00e9");
  CHECK(ok.string("c") == "\u00e9x\u00e9");
  CHECK(ok.string("d") == "\u00e9\n\u00e9");
  CHECK(ok.has("\u00e9"));
  CHECK(ok.has("e"));
  CHECK(ok.numbers("s.f.g") == std::vector<double>{1.0});
}

TEST_CASE("the hullpoint-noh schema accepts a full deck and names each bad key", "[io][deck][noh]") {
  const auto good = noh_app::read_config(Deck::from_string(noh_text, "noh-rz.toml"));
  CHECK(good.geometry == noh_app::Geometry::rz);
  CHECK(good.setup.spacing == 2.0);
  CHECK(good.setup.gamma == 5.0 / 3.0);  // the deck's 1.6666666666666667 is the double nearest 5/3
  CHECK(good.hydro.a2 == 4.0);
  CHECK(good.hydro.q2_form == "normalized");
  CHECK(good.hydro.blend == 0.75);
  CHECK_FALSE(good.hydro.free_surface_affine);  // the gas's default
  CHECK_FALSE(hullpoint::app::hydro_params(good.hydro, 0u).free_surface_affine);
  const auto affine = noh_app::read_config(
      Deck::from_string(std::string(noh_text) + "\n[neighbors]\nfree_surface_affine = true\n", "noh-rz.toml"));
  CHECK(hullpoint::app::hydro_params(affine.hydro, 0u).free_surface_affine);
  CHECK(good.dt_initial == 0.0);
  CHECK(good.exact().k == 3);
  CHECK(good.exact().post_shock_density() == Approx(64.0).epsilon(1e-14));

  const auto fails = [](const std::string& text, const std::string& message) {
    CHECK_THROWS_WITH(noh_app::read_config(Deck::from_string(text, "noh-rz.toml")), Contains(message));
  };
  fails(noh_with("gamma = 1.6666666666666667", "gamma = 0.9"), "deck noh-rz.toml: [gas] gamma = 0.9 must be > 1");
  fails(noh_with("rho0 = 1.0", "rho0 = -1.0"), "[gas] rho0 = -1 must be > 0");
  fails(noh_with("inflow_speed = 1.0", "inflow_speed = 0"), "[gas] inflow_speed = 0 must be > 0");
  fails(noh_with("geometry = \"rz\"", "geometry = \"polar\""),
        "[problem] geometry = \"polar\" must be one of \"rz\", \"cylindrical\", \"spherical\"");
  fails(noh_with("geometry = \"rz\"", "geometry = 3"), "[problem] geometry = 3 must be a string (it is an integer)");
  fails(noh_with("extent = 100.0", "extent = 99.0"),
        "[mesh] extent = 99 must be a whole number (at least 2) of [mesh] spacing = 2");
  fails(noh_with("spacing = 2.0", "spacing = 0.0"), "[mesh] spacing = 0 must be > 0");
  fails(noh_with("a1 = 0.75", "a1 = -0.1"), "[viscosity] a1 = -0.1 must be >= 0");
  fails(noh_with("cfl = 0.8", "cfl = 1.5"), "[time] cfl = 1.5 must be in [0, 1]");
  fails(noh_with("cfl = 0.8", "cfl = 0"), "[time] cfl = 0 must be in (0, 1]");
  fails(noh_with("growth_cap = 1.1", "growth_cap = 0.9"), "[time] growth_cap = 0.9 must be >= 1");
  fails(noh_with("t_end = 60.0", "t_end = \"60 us\""), "[time] t_end = \"60 us\" must be a number (it is a string)");
  fails(noh_with("t_end = 60.0\n", ""), "missing required key [time] t_end");
  fails(noh_with("restart_interval = 20.0\n", ""), "missing required key [output] restart_interval");
  fails(noh_with("snapshot_interval = 10.0", "snapshot_interval = -1.0"), "[output] snapshot_interval = -1 must be >= 0");
  fails(noh_with("restart_interval = 20.0", "restart_interval = 20.0\nrate_parts = 1"),
        "[output] rate_parts = 1 must be true or false");
  fails(noh_with("a2 = 4.0", "a2 = 4.0\nq2_form = \"quadratic\""),
        "[viscosity] q2_form = \"quadratic\" must be one of \"normalized\", \"continuous\", \"plain_sum\"");
  fails(noh_with("a2 = 4.0", "a2 = 4.0\na3 = 1.0"), "unknown key [viscosity] a3 (line 13); known keys in [viscosity]: a1, a2, q1_form, q2_form");
  fails(std::string(noh_text) + "[outptu]\nx = 1\n", "unknown section [outptu]");
  fails(noh_with("[time]\ncfl = 0.8", "[time]\ncfl = 0.8\nmax_steps = 0"), "[time] max_steps = 0 must be a positive integer");
  // A misspelt key is reported as unknown, not as the missing key it was meant to be.
  fails(noh_with("gamma = 1.6666666666666667", "gama = 1.6666666666666667"), "unknown key [gas] gama");
}

TEST_CASE("every shipped Noh deck is valid and runs the case it names", "[io][deck][noh]") {
  const std::string dir = HULLPOINT_NOH_DECK_DIR;
  struct Expect {
    const char* file;
    noh_app::Geometry geometry;
    double spacing, extent, t_end;
  };
  const Expect decks[] = {{"noh-rz.toml", noh_app::Geometry::rz, 2.0, 100.0, 60.0},
                          {"noh-rz-2x.toml", noh_app::Geometry::rz, 1.0, 100.0, 60.0},
                          {"noh-rz-4x.toml", noh_app::Geometry::rz, 0.5, 100.0, 60.0},
                          {"noh-cyl-2d.toml", noh_app::Geometry::cylindrical, 2.0, 100.0, 60.0},
                          {"noh-sph-3d.toml", noh_app::Geometry::spherical, 2.0, 50.0, 30.0}};
  for (const auto& e : decks) {
    INFO(e.file);
    const auto c = noh_app::read_config(std::filesystem::path(dir) / e.file);
    CHECK(c.geometry == e.geometry);
    CHECK(c.setup.spacing == e.spacing);
    CHECK(c.setup.extent == e.extent);
    CHECK(c.t_end == e.t_end);
    // The paper's parameters in every deck (METHOD.md 8.2).
    CHECK(c.setup.gamma == 5.0 / 3.0);
    CHECK(c.hydro.a1 == 0.75);
    CHECK(c.hydro.a2 == 4.0);
    CHECK(c.hydro.cfl == 0.8);
    CHECK(c.hydro.growth_cap == 1.1);
    CHECK(c.snapshot_interval > 0.0);
    CHECK(c.restart_interval > 0.0);
    CHECK_FALSE(c.rate_parts);  // a diagnostic, off in the shipped decks
    // The gas inside 1.5 r_s at t_end started inside the domain.
    CHECK(1.5 * c.exact().shock_radius(c.t_end) + c.setup.inflow_speed * c.t_end <= c.setup.extent);
  }
}
