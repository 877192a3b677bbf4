#pragma once
// OFHC copper (Taylor anvil) in code units (cm, g, us; Mbar; K), METHOD.md 6.5:
// Steinberg's Mie-Grueneisen constants and shear modulus with the Johnson &
// Cook (1983) OFHC flow-stress set.
//
// Shear modulus: the default is Steinberg's G0 = 0.477 Mbar (47.7 GPa, the
// value of Spheral's Taylor impact test), consistent with the Steinberg EOS
// constants here; shear_modulus_johnson_cook = 0.46 Mbar (E = 124 GPa,
// nu = 0.34 of the J-C table) is the alternative. rho0 = 8.93 (Steinberg;
// the J-C table has 8.96), T_room = 294 K.

#include <hullpoint/kernels/materials/j2_plasticity.hpp>
#include <hullpoint/kernels/materials/johnson_cook.hpp>
#include <hullpoint/kernels/materials/mie_gruneisen.hpp>

namespace hullpoint::ofhc_copper {

constexpr double rho0 = 8.93;      // g/cm^3
constexpr double c0 = 0.394;       // cm/us (3940 m/s)
constexpr double s = 1.489;        // Us-up slope
constexpr double gamma0 = 2.02;    // Grueneisen parameter
constexpr double shear_modulus = 0.477;               // Mbar (Steinberg G0)
constexpr double shear_modulus_johnson_cook = 0.46;   // Mbar (E 124 GPa, nu 0.34)
constexpr double A = 9.0e-4;       // Mbar (90 MPa)
constexpr double B = 2.92e-3;      // Mbar (292 MPa)
constexpr double n = 0.31;
constexpr double C = 0.025;
constexpr double m = 1.09;
constexpr double rate0 = 1.0e-6;   // 1/us (1/s)
constexpr double T_room = 294.0;   // K
constexpr double T_melt = 1356.0;  // K
constexpr double c_p = 3.83e-6;    // (cm/us)^2 / K (383 J/(kg K))
constexpr double chi = 0.9;        // Taylor-Quinney fraction

inline MieGruneisen equation_of_state() { return MieGruneisen{rho0, c0, s, gamma0}; }

inline JohnsonCook johnson_cook() { return JohnsonCook{A, B, n, C, m, rate0, T_room, T_melt}; }

inline J2Plasticity<JohnsonCook> strength(double G = shear_modulus,
                                          ReturnMapping mapping = ReturnMapping::implicit) {
  return J2Plasticity<JohnsonCook>{G, johnson_cook(), c_p, chi, mapping};
}

}  // namespace hullpoint::ofhc_copper
