#!/usr/bin/python3
"""End-to-end checks of hullpoint-noh against the exact Noh solution.

  check_noh_app.py APP DECK_DIR WORK_DIR CASE

CASE is one of
  cylindrical  apps/noh/noh-cyl-2d.toml to 60 us: the run completes, the
               plateau density is 16 within 10 % and the shock is at 20 cm
               within 2 cm on every ray (issue 7)
  refinement   apps/noh/noh-rz.toml and noh-rz-2x.toml to 60 us: both
               complete and the L1 density error falls with refinement
  spherical_3d apps/noh/noh-sph-3d.toml to 30 us: the run completes, the
               shock (from the binned profile) is at 10 cm within 2 cm,
               the mass is that of the octant and the total energy is
               conserved within 2 %
  restart      a short rz run restarted from a mid-run restart file ends
               with a restart file and profile identical byte for byte to
               the uninterrupted run's; a shorter fresh run into the same
               folder leaves none of the longer run's snapshots or restarts
  rate_parts   the short rz run with [output] rate_parts = true: every
               snapshot holds finite a_pressure, a_viscosity, a_hourglass
               (velocity points, n_v x 2) and de_pressure, de_viscosity,
               de_hourglass (stress points), the XDMF names them, the
               viscosity heats, and the final restart file and profile are
               byte for byte those of the run without them
"""

import json
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hullpoint_files as hf  # noqa: E402


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def run_deck(app, deck, out, *extra, fresh_folder=True):
    if fresh_folder:
        shutil.rmtree(out, ignore_errors=True)
    r = subprocess.run([app, "--deck", deck, "--out", out, "--quiet", *extra], capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"{os.path.basename(deck)}: exit {r.returncode}: {r.stderr.strip()[-600:]}")
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    if summary.get("complete") is not True:
        fail(f"{os.path.basename(deck)}: summary.json says the run is not complete")
    return summary


def case_cylindrical(app, deck_dir, work):
    s = run_deck(app, os.path.join(deck_dir, "noh-cyl-2d.toml"), os.path.join(work, "cyl"))
    exact, plateau = s["plateau_density_exact"], s["plateau_density_mean"]
    print(f"plateau {plateau:.3f} (exact {exact}), rays {s['shock_radius_rays']}, L1 {s['density_L1']:.3f}")
    if abs(exact - 16.0) > 1e-12:
        fail(f"plateau_density_exact {exact}, expected 16")
    if not abs(plateau - exact) <= 0.10 * exact:
        fail(f"plateau density {plateau} not within 10 % of {exact}")
    r_exact = s["shock_radius_exact"]
    for ray, r in s["shock_radius_rays"].items():
        if not abs(r - r_exact) <= 2.0:
            fail(f"shock radius {r} on the {ray} ray not within 2 cm of {r_exact}")


def case_refinement(app, deck_dir, work):
    base = run_deck(app, os.path.join(deck_dir, "noh-rz.toml"), os.path.join(work, "rz-1x"))
    fine = run_deck(app, os.path.join(deck_dir, "noh-rz-2x.toml"), os.path.join(work, "rz-2x"))
    print(f"L1 {base['density_L1']:.3f} -> {fine['density_L1']:.3f}, "
          f"plateau {base['plateau_density_mean']:.2f} -> {fine['plateau_density_mean']:.2f}")
    if not fine["density_L1"] < base["density_L1"]:
        fail(f"L1 density error does not fall with refinement: {base['density_L1']} -> {fine['density_L1']}")


def case_spherical_3d(app, deck_dir, work):
    s = run_deck(app, os.path.join(deck_dir, "noh-sph-3d.toml"), os.path.join(work, "sph"))
    r, r_exact = s["shock_radius"], s["shock_radius_exact"]
    e0, e1 = s["total_energy_initial"], s["total_energy_final"]
    print(f"shock {r:.3f} cm (exact {r_exact:.3f}), plateau {s['plateau_density_mean']:.2f}, "
          f"energy {e1 / e0 - 1:+.4f}, steps {s['steps']}")
    if abs(r_exact - 10.0) > 1e-9:
        fail(f"shock_radius_exact {r_exact}, expected 10")
    if not abs(r - r_exact) <= 2.0:
        fail(f"shock radius {r} not within 2 cm of {r_exact}")
    mass = s["extent"] ** 3  # rho0 = 1 over the octant
    if not abs(s["total_mass"] - mass) <= 1e-9 * mass:
        fail(f"total mass {s['total_mass']}, expected {mass}")
    if not abs(e1 - e0) <= 0.02 * e0:
        fail(f"total energy {e0} -> {e1}, more than 2 % off")


def short_rz_deck(deck_dir, work, name, extra_output=""):
    """noh-rz.toml to 4 us with outputs every 1 and 1.5 us, written to WORK/NAME; returns (path, text)."""
    with open(os.path.join(deck_dir, "noh-rz.toml")) as f:
        text = f.read()
    text = re.sub(r"(?m)^t_end = .*$", "t_end = 4.0", text)
    text = re.sub(r"(?m)^snapshot_interval = .*$", "snapshot_interval = 1.0", text)
    text = re.sub(r"(?m)^restart_interval = .*$", "restart_interval = 1.5" + extra_output, text)
    deck = os.path.join(work, name)
    os.makedirs(work, exist_ok=True)
    with open(deck, "w") as f:
        f.write(text)
    return deck, text


def case_restart(app, deck_dir, work):
    deck, text = short_rz_deck(deck_dir, work, "restart.toml")
    full, resumed = os.path.join(work, "full"), os.path.join(work, "resumed")
    s = run_deck(app, deck, full)
    files = sorted(n for n in os.listdir(full) if n.startswith("restart_"))
    if len(files) < 3:
        fail(f"expected a mid-run restart file in {full}: {files}")
    last = "restart_%08d.hprst" % s["steps"]
    run_deck(app, deck, resumed, "--restart", os.path.join(full, files[1]))
    for name in (last, "profile.csv"):
        with open(os.path.join(full, name), "rb") as a, open(os.path.join(resumed, name), "rb") as b:
            if a.read() != b.read():
                fail(f"{name} of the run restarted from {files[1]} differs from the uninterrupted run's")
    # A shorter fresh run into the same folder replaces the longer run's
    # numbered snapshots and restarts instead of standing beside them.
    with open(deck, "w") as f:
        f.write(re.sub(r"(?m)^t_end = .*$", "t_end = 2.0", text))
    short = run_deck(app, deck, full, fresh_folder=False)
    numbered = sorted(n for n in os.listdir(full) if re.fullmatch(r"(snapshot|restart)_[0-9]+\.(h5|xmf|hprst)", n))
    later = [n for n in numbered if int(re.search(r"[0-9]+", n).group()) > short["steps"]]
    if later or not numbered:
        fail(f"after a shorter rerun ({short['steps']} steps) into {full}: {numbered}")


def case_rate_parts(app, deck_dir, work):
    try:
        import h5py  # noqa: F401
    except ImportError:
        print("h5py missing: skipped")
        sys.exit(77)
    plain, _ = short_rz_deck(deck_dir, work, "plain.toml")
    parts, _ = short_rz_deck(deck_dir, work, "parts.toml", "\nrate_parts = true")
    a, b = os.path.join(work, "plain"), os.path.join(work, "parts")
    s = run_deck(app, plain, a)
    run_deck(app, parts, b)
    fields = {"velocity_points": ("a_pressure", "a_viscosity", "a_hourglass"),
              "stress_points": ("de_pressure", "de_viscosity", "de_hourglass")}
    problems, largest = hf.check_rate_parts(a, b, fields, ("restart_%08d.hprst" % s["steps"], "profile.csv"))
    if problems:
        fail("; ".join(problems[:5]))
    if not (largest["a_pressure"] > 0.0 and largest["de_viscosity"] > 0.0):
        fail("a_pressure or de_viscosity is zero in every snapshot")


def main():
    if len(sys.argv) != 5:
        fail("usage: check_noh_app.py APP DECK_DIR WORK_DIR CASE")
    app, deck_dir, work, case = sys.argv[1:]
    cases = {"cylindrical": case_cylindrical, "refinement": case_refinement, "spherical_3d": case_spherical_3d,
             "restart": case_restart, "rate_parts": case_rate_parts}
    if case not in cases:
        fail(f"unknown case {case}")
    cases[case](app, deck_dir, os.path.join(work, case))
    print("PASS")


if __name__ == "__main__":
    main()
