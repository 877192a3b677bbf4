#!/usr/bin/python3
"""Self-checks of the 1-D Noh reference code (noh_reference.cpp).

Usage: check_noh_reference.py PATH_TO_BINARY DECK   exit 0 if all checks pass, 1 otherwise.

1. Constants: the gas, the viscosity, the time step and the zoning the binary
   prints by default equal the paper deck's (DECK, the second argument), so
   the reference answers for the paper's case.
2. Planar Noh (-k 1), 50 and 200 zones: the plateau's density and specific
   energy are the exact 4 and 0.5 within 0.5 %, the shock within 0.5 cm of the exact 20 cm, and the energy balance
   closes within 1e-3.
3. Cylindrical and spherical Noh (-k 2, 3), 50 to 400 zones: the energy
   balance closes within 1e-3, and the plateau's deficit and the shock's
   error fall at first order (each halving of the zones divides them by
   2^p with 0.7 <= p <= 1.3), so the plateau's deficit at a given zoning is
   the scheme's first-order error, not a fault of the code.
"""
import math
import sys

import reference_code

KEYS = ("plateau_density_mean", "plateau_density_exact", "plateau_energy_mean", "plateau_energy_exact", "shock_radius",
        "shock_radius_exact", "energy_error", "steps", "t_final")

check = reference_code.Checks()


def run(binary, args, constants=None):
    return reference_code.run(binary, args, KEYS, 60, constants)  # 400 zones take ~0.3 s


def constants_case(binary, deck_path):
    case = "Constants against " + deck_path
    print(case)
    printed = {}
    run(binary, [], printed)
    check(case, len(printed) == 10, "the binary printed %d constants, need 10" % len(printed))
    check.constants(case, printed, deck_path)


def balance(case, v):
    check(case, abs(v["energy_error"]) < 1e-3, "energy balance E/E0 - 1 = %.3e, need |.| < 1e-3" % v["energy_error"])
    check(case, abs(v["t_final"] - 60.0) < 1e-9,
          "ran to t = %.10g us, need 60" % v["t_final"])


def planar_case(binary):
    for zones in ("50", "200"):
        case = "Planar -k 1 -n " + zones
        print(case)
        v = run(binary, ["-k", "1", "-n", zones])
        balance(case, v)
        rel = v["plateau_density_mean"] / v["plateau_density_exact"] - 1.0
        check(case, abs(rel) < 5e-3, "plateau %.6f vs exact %.6g (rel. %+.2e), need |.| < 5e-3"
              % (v["plateau_density_mean"], v["plateau_density_exact"], rel))
        rel = v["plateau_energy_mean"] / v["plateau_energy_exact"] - 1.0
        check(case, abs(rel) < 5e-3, "plateau specific energy %.6f vs exact %.6g (rel. %+.2e), need |.| < 5e-3"
              % (v["plateau_energy_mean"], v["plateau_energy_exact"], rel))
        err = v["shock_radius"] - v["shock_radius_exact"]
        check(case, abs(err) < 0.5, "shock at %.4f cm vs exact %.4f cm, need within 0.5 cm"
              % (v["shock_radius"], v["shock_radius_exact"]))


def order(coarse, fine):
    return math.log2(coarse / fine) if coarse > 0 and fine > 0 else float("nan")


def convergence_case(binary, k):
    case = "Refinement -k %d -n 50, 100, 200, 400" % k
    print(case)
    runs = [run(binary, ["-k", str(k), "-n", zones]) for zones in ("50", "100", "200", "400")]
    for v in runs:
        balance(case, v)
    deficit = [1.0 - v["plateau_density_mean"] / v["plateau_density_exact"] for v in runs]
    shock = [abs(v["shock_radius"] - v["shock_radius_exact"]) for v in runs]
    print("  plateau: %s (exact %g)" % (", ".join("%.3f" % v["plateau_density_mean"] for v in runs),
                                        runs[0]["plateau_density_exact"]))
    print("  shock radius: %s cm" % ", ".join("%.3f" % v["shock_radius"] for v in runs))
    for name, err in (("plateau deficit", deficit), ("shock radius error", shock)):
        for a in range(len(err) - 1):
            p = order(err[a], err[a + 1])
            check(case, 0.7 <= p <= 1.3, "%s %.4g -> %.4g: order %.3f, need 0.7 to 1.3" % (name, err[a], err[a + 1], p))


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: check_noh_reference.py PATH_TO_BINARY DECK")
    constants_case(sys.argv[1], sys.argv[2])
    planar_case(sys.argv[1])
    convergence_case(sys.argv[1], 2)
    convergence_case(sys.argv[1], 3)
    return check.exit_code()


if __name__ == "__main__":
    sys.exit(main())
