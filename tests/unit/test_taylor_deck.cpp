// The hullpoint-taylor deck schema: the shipped decks are accepted and
// converted to code units; every bad key (unknown, missing, mistyped,
// non-physical: non-positive moduli, melt below room temperature,
// Mie-Grueneisen s <= 1) stops with a message naming the deck and the key.
#include <hullpoint/core/error.hpp>
#include <hullpoint/io/deck.hpp>

#include "taylor_config.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

using Catch::Contains;
using hullpoint::io::Deck;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string deck_dir = HULLPOINT_TAYLOR_DECK_DIR;

// The paper's deck with the line `key = ...` of a section replaced.
std::string with_line(const std::string& key, const std::string& replacement) {
  const std::string text = read_text(deck_dir + "/taylor-cu-190-rz.toml");
  const std::regex line("(^|\n)" + key + " = [^\n]*");
  REQUIRE(std::regex_search(text, line));
  return std::regex_replace(text, line, "$1" + replacement, std::regex_constants::format_first_only);
}

taylor_app::Config read_text_deck(const std::string& text) {
  return taylor_app::read_config(Deck::from_string(text, "taylor.toml"));
}

}  // namespace

TEST_CASE("the shipped Taylor decks are accepted, in code units", "[taylor][deck]") {
  const auto c = taylor_app::read_config(deck_dir + "/taylor-cu-190-rz.toml");
  CHECK(c.geometry == taylor_app::Geometry::rz);
  CHECK(c.setup.radius == 0.38);
  CHECK(c.setup.length == 2.54);
  CHECK(c.setup.spacing == 0.076);
  CHECK(c.setup.impact_speed == Approx(0.019).epsilon(1e-14));  // 190 m/s in cm/us
  CHECK(c.eos.rho0 == 8.93);
  CHECK(c.eos.c0 == Approx(0.394).epsilon(1e-14));
  CHECK(c.eos.s == 1.489);
  CHECK(c.eos.gamma0 == 2.02);
  CHECK(c.shear_modulus == Approx(0.477).epsilon(1e-14));  // 47.7 GPa in Mbar
  CHECK(c.flow.A == Approx(9.0e-4).epsilon(1e-14));        // 90 MPa
  CHECK(c.flow.B == Approx(2.92e-3).epsilon(1e-14));
  CHECK(c.flow.rate0 == Approx(1e-6).epsilon(1e-14));      // 1/s in 1/us
  CHECK(c.c_p == Approx(3.83e-6).epsilon(1e-14));          // 383 J/(kg K)
  CHECK(c.flow.T_melt == 1356.0);
  CHECK(c.setup.T_room == 294.0);
  CHECK(c.hydro.a1 == 0.16);
  CHECK(c.hydro.a2 == 2.0);
  CHECK(hullpoint::app::hydro_params(c.hydro, 0u).free_surface_affine);  // the solid's default
  CHECK(c.rest_fraction == 0.005);
  REQUIRE(c.measured_length);
  CHECK(*c.measured_length == 1.62);
  REQUIRE(c.measured_footprint);
  CHECK(*c.measured_footprint == 0.68);
  const auto fine = taylor_app::read_config(deck_dir + "/taylor-cu-190-rz-2x.toml");
  CHECK(fine.setup.spacing == 0.5 * c.setup.spacing);
  const auto three = taylor_app::read_config(deck_dir + "/taylor-cu-190-3d.toml");
  CHECK(three.geometry == taylor_app::Geometry::cartesian3d);
}

TEST_CASE("the experimental keys are optional", "[taylor][deck]") {
  std::string text = read_text(deck_dir + "/taylor-cu-190-rz.toml");
  text = text.substr(0, text.find("[experiment]"));
  const auto c = read_text_deck(text);
  CHECK_FALSE(c.measured_length);
  CHECK_FALSE(c.measured_footprint);
  CHECK_FALSE(c.rate_parts);  // the snapshots' diagnostic fields: off unless asked for
}

TEST_CASE("each bad Taylor deck key is named", "[taylor][deck]") {
  const auto fails = [](const std::string& key, const std::string& line, const std::string& message) {
    INFO(line);
    CHECK_THROWS_WITH(read_text_deck(with_line(key, line)), Contains("deck taylor.toml") && Contains(message));
  };
  fails("restart_interval_us", "restart_interval_us = 25.0\nrate_parts = \"yes\"",
        "[output] rate_parts = \"yes\" must be true or false");
  // Non-positive moduli and sound speed.
  fails("shear_modulus_GPa", "shear_modulus_GPa = 0.0", "[strength] shear_modulus_GPa = 0 must be > 0");
  fails("shear_modulus_GPa", "shear_modulus_GPa = -47.7", "[strength] shear_modulus_GPa = -47.7 must be > 0");
  fails("c0_m_s", "c0_m_s = -1.0", "[eos] c0_m_s = -1 must be > 0");
  fails("rho0_g_cm3", "rho0_g_cm3 = 0", "[eos] rho0_g_cm3 = 0 must be > 0");
  fails("A_MPa", "A_MPa = 0.0", "[strength] A_MPa = 0 must be > 0");
  fails("B_MPa", "B_MPa = -1.0", "[strength] B_MPa = -1 must be >= 0");
  fails("specific_heat_J_kg_K", "specific_heat_J_kg_K = 0.0", "[strength] specific_heat_J_kg_K = 0 must be > 0");
  // Positive, but 0 once converted (a subnormal times a unit below 1).
  fails("shear_modulus_GPa", "shear_modulus_GPa = 5e-324", "is out of range once converted to the code's units");
  fails("impact_speed_m_s", "impact_speed_m_s = 5e-324", "is out of range once converted to the code's units");
  // A lattice too large to index: 3800 x 25400 cells.
  fails("spacing_cm", "spacing_cm = 0.0001", "[mesh] spacing_cm = 0.0001 is too fine");
  // Melt temperature at or below room temperature.
  fails("melt_temperature_K", "melt_temperature_K = 200.0",
        "must be above the room temperature [strength] room_temperature_K = 294");
  fails("melt_temperature_K", "melt_temperature_K = 200.0", "[strength] melt_temperature_K = ");
  fails("melt_temperature_K", "melt_temperature_K = 294.0", "[strength] melt_temperature_K = 294 must be above");
  // Mie-Grueneisen s <= 1.
  fails("s", "s = 1.0", "[eos] s = 1 must be > 1");
  fails("s", "s = 0.5", "[eos] s = 0.5 must be > 1");
  // The rod, the impact and the lattice.
  fails("impact_speed_m_s", "impact_speed_m_s = 0.0", "[rod] impact_speed_m_s = 0 must be > 0");
  fails("impact_speed_m_s", "impact_speed_m_s = \"fast\"", "[rod] impact_speed_m_s = \"fast\" must be a number");
  fails("spacing_cm", "spacing_cm = 0.3", "[rod] radius_cm = 0.38 must hold at least 2 lattice cells");
  fails("geometry", "geometry = \"planar\"", "[problem] geometry = \"planar\" must be one of \"rz\", \"3d\"");
  fails("taylor_quinney", "taylor_quinney = 1.5", "[strength] taylor_quinney = 1.5 must be in [0, 1]");
  fails("rest_fraction", "rest_fraction = 0.0", "[time] rest_fraction = 0 must be in (0, 1)");
  fails("final_length_cm", "final_length_cm = -1.62", "[experiment] final_length_cm = -1.62 must be > 0");
  fails("a1", "a1 = -0.16", "[viscosity] a1 = -0.16 must be >= 0");
  fails("cfl", "cfl = 0.0", "[time] cfl = 0 must be in (0, 1]");
  // Unknown and missing keys.
  fails("A_MPa", "A_Mpa = 90.0", "unknown key [strength] A_Mpa");
  fails("t_max_us", "# no t_max", "missing required key [time] t_max_us");
}
