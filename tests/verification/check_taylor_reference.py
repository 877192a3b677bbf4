#!/usr/bin/python3
"""Self-checks of the Taylor-anvil reference code (taylor_reference.cpp).

Usage: check_taylor_reference.py PATH_TO_BINARY DECK   exit 0 if all checks pass, 1 otherwise.

1. Copper Taylor test, symmetric wall, -f 2: the discrete energy balance closes
   (|energy_error| < 1 %), mass is conserved to round-off, and the rod comes to
   rest shorter and with a mushroomed foot.
2. Elastic test (-v 0.0001, far below yield): no plastic strain, and the axial
   momentum changes sign when the compression wave reaches the free end, at
   t = L / c_bar with the bar speed c_bar = sqrt(E / rho0).
3. Constants: the rod, the impact speed and every EOS and strength constant
   the binary prints equal the shipped rz deck's (DECK, the second
   argument), so the reference answers for the decks' model.
4. Refinement, -f 1, 2, 4 (5 x 33 to 20 x 132 zones): the final length and
   footprint converge (each step changes them less than the one before, and
   by under 1 %), so the README's reference figures are the model's, not
   the zoning's.
"""
import math
import sys

import reference_code

KEYS = ("final_length_cm", "footprint_radius_cm", "footprint_contact_cm", "t_final_us",
        "max_plastic_strain", "energy_error", "mass_error", "momentum_sign_change_us", "lift_off_us")

check = reference_code.Checks()


def run(binary, args, constants=None):
    return reference_code.run(binary, args, KEYS, 120, constants)  # a healthy -f 2 run takes ~2 s


def taylor_case(binary):
    case = "Taylor -f 2 (sym wall)"
    print(case)
    v = run(binary, ["-f", "2"])
    check(case, abs(v["energy_error"]) < 0.01,
          "energy balance (KE+IE+HG+wall_loss)/KE0-1 = %.3e, need |.| < 1e-2" % v["energy_error"])
    check(case, abs(v["mass_error"]) < 1e-12, "mass error = %.3e, need |.| < 1e-12" % v["mass_error"])
    check(case, v["t_final_us"] < 150,
          "stopped at t = %.3f us, need < 150 (KE below 0.5 %% of KE0: rod at rest)" % v["t_final_us"])
    check(case, v["final_length_cm"] < 2.54, "final length %.5f cm, need < 2.54 (initial)" % v["final_length_cm"])
    check(case, v["footprint_radius_cm"] > 0.38,
          "footprint radius %.5f cm, need > 0.38 (initial)" % v["footprint_radius_cm"])


def elastic_case(binary):
    case = "Elastic -f 2 -v 0.0001"
    print(case)
    v = run(binary, ["-f", "2", "-v", "0.0001", "-tend", "20", "-kestop", "0"])
    check(case, v["max_plastic_strain"] == 0, "max plastic strain = %g, need 0" % v["max_plastic_strain"])
    rho0, c0, G, L = 8.93, 0.394, 0.477, 2.54
    K = rho0 * c0 ** 2
    E = 9 * K * G / (3 * K + G)
    t_wave = L / math.sqrt(E / rho0)
    t = v["momentum_sign_change_us"]
    rel = (t - t_wave) / t_wave
    check(case, abs(rel) < 0.02,
          "momentum sign change at %.4f us vs L/c_bar = %.4f us (rel. diff %+.2e), need |.| < 2e-2" % (t, t_wave, rel))


def constants_case(binary, deck_path):
    case = "Constants against " + deck_path
    print(case)
    printed = {}
    run(binary, ["-f", "1", "-tend", "0.1"], printed)
    check.constants(case, printed, deck_path)


def refinement_case(binary):
    case = "Refinement -f 1, 2, 4"
    print(case)
    runs = [run(binary, ["-f", f]) for f in ("1", "2", "4")]
    for key in ("final_length_cm", "footprint_radius_cm"):
        x = [r[key] for r in runs]
        print("  %s: %s" % (key, ", ".join("%.5f" % v for v in x)))
        d1, d2 = abs(x[1] - x[0]), abs(x[2] - x[1])
        check(case, d2 < d1 and d2 < 0.01 * x[2],
              "%s changes by %.2e then %.2e, need a smaller second change, under 1 %%" % (key, d1, d2))


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: check_taylor_reference.py PATH_TO_BINARY DECK")
    taylor_case(sys.argv[1])
    elastic_case(sys.argv[1])
    constants_case(sys.argv[1], sys.argv[2])
    refinement_case(sys.argv[1])
    return check.exit_code()


if __name__ == "__main__":
    sys.exit(main())
