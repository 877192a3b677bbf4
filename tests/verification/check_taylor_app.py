#!/usr/bin/python3
"""End-to-end checks of hullpoint-taylor on short runs of the shipped rz deck.

  check_taylor_app.py APP DECK_DIR WORK_DIR CASE

CASE is one of
  bad_deck   a deck error exits 2, names the key, and writes nothing (the
             output folder is not even created)
  short_run  a few steps: every output is there, summary.json holds the
             common and the Taylor fields, masses are conserved, fields are
             finite, the rod only shortens and the footprint only grows
  restart    a run restarted from a mid-run restart file ends with a restart
             file identical byte for byte to the uninterrupted run's
  to_rest    the rz deck runs to rest (KE < 0.5 %); the rod shortens and
             spreads and keeps its mass and, within 1 %, its total energy
             (the 3 % band is not met yet)
  to_rest_2x, to_rest_3d
             the same for the 2x rz deck and the 3D quarter-rod deck, which
             stopped at 24 and 31 us with the Noh app's hourglass damping
  deck_3d    one step of the 3D quarter-rod deck with the short_run invariants
  rate_parts the short run with [output] rate_parts = true: every snapshot
             holds finite a_* (velocity points) and de_* (stress points) of the
             pressure, deviator, viscosity and hourglass damping, the
             deviator's are not zero once the rod is stressed, and the last
             restart file and the outline are byte for byte those of the run
             without them
"""

import json
import math
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hullpoint_files as hf  # noqa: E402

STEPS = 12


def short_deck(deck_dir, work, name, base="taylor-cu-190-rz.toml", steps=STEPS):
    """The shipped deck cut to `steps` steps, restart files every 0.3 us."""
    with open(os.path.join(deck_dir, base)) as f:
        text = f.read()
    text = re.sub(r"(?m)^t_max_us = .*$", "t_max_us = 150.0\nmax_steps = %d" % steps, text)
    text = re.sub(r"(?m)^snapshot_interval_us = .*$", "snapshot_interval_us = 0.5", text)
    text = re.sub(r"(?m)^restart_interval_us = .*$", "restart_interval_us = 0.3", text)
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def run(app, *args):
    env = dict(os.environ, OMP_PROC_BIND="false", OMP_NUM_THREADS=os.environ.get("OMP_NUM_THREADS", "1"))
    return subprocess.run([app, *args, "--quiet"], capture_output=True, text=True, env=env)


def fail(message):
    sys.exit("check_taylor_app.py: " + message)


def check_summary(out, initial_length, initial_radius, steps):
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    for key in ("app", "version", "backend", "threads", "geometry", "n_stress_points", "n_velocity_points", "steps",
                "t_final", "wall_seconds", "final_length_cm", "footprint_radius_cm", "t_final_us",
                "kinetic_energy_fraction", "max_plastic_strain", "final_length_measured_cm",
                "footprint_radius_measured_cm"):
        if key not in s:
            fail(f"summary.json lacks {key}")
    if s["app"] != "hullpoint-taylor" or s["steps"] != steps:
        fail(f"summary.json: app {s['app']}, steps {s['steps']} (expected {steps})")
    for key in ("final_length_cm", "footprint_radius_cm", "t_final_us", "kinetic_energy_fraction",
                "max_plastic_strain", "total_mass"):
        if not isinstance(s[key], (int, float)) or not math.isfinite(s[key]):
            fail(f"summary.json: {key} = {s[key]} is not a finite number")
    if s["total_mass"] != s["total_mass_initial"]:
        fail(f"mass changed: {s['total_mass_initial']} -> {s['total_mass']}")
    if not 0.0 < s["final_length_cm"] < initial_length:
        fail(f"final length {s['final_length_cm']} is not below the initial {initial_length}")
    if not s["footprint_radius_cm"] >= initial_radius:
        fail(f"footprint {s['footprint_radius_cm']} shrank from {initial_radius}")
    if not 0.0 < s["kinetic_energy_fraction"] < 1.0:
        fail(f"kinetic energy fraction {s['kinetic_energy_fraction']} is not in (0, 1)")
    if not s["max_plastic_strain"] > 0.0:
        fail("no plastic strain after the impact")
    return s


def check_outline(out):
    with open(os.path.join(out, "outline.csv")) as f:
        header = f.readline().strip().split(",")
        rows = [line.strip().split(",") for line in f if line.strip()]
    if header[:4] != ["set", "r", "z", "eps_p"]:
        fail(f"outline.csv header {header}")
    for row in rows:
        for value in row[1:3]:
            if not math.isfinite(float(value)):
                fail(f"outline.csv: non-finite coordinate in {row}")
        if float(row[2]) < 0.0:
            fail(f"outline.csv: a point below the wall: {row}")


def case_bad_deck(app, deck_dir, work):
    with open(os.path.join(deck_dir, "taylor-cu-190-rz.toml")) as f:
        text = f.read()
    for key, line, message in (("s", "s = 1.0", "[eos] s = 1 must be > 1"),
                               ("shear_modulus_GPa", "shear_modulus_GPa = 0.0", "[strength] shear_modulus_GPa"),
                               ("melt_temperature_K", "melt_temperature_K = 250.0", "room temperature")):
        bad = re.sub(r"(?m)^%s = .*$" % re.escape(key), line, text, count=1)
        path = os.path.join(work, "bad.toml")
        with open(path, "w") as f:
            f.write(bad)
        out = os.path.join(work, "bad-out")
        r = run(app, "--deck", path, "--out", out)
        if r.returncode != 2:
            fail(f"{line}: exit {r.returncode}, expected 2 ({r.stderr.strip()})")
        if message not in r.stderr:
            fail(f"{line}: the message does not name the key: {r.stderr.strip()}")
        if os.path.exists(out):
            fail(f"{line}: {out} was created before the deck passed")
    r = run(app, "--out", os.path.join(work, "no-deck"))
    if r.returncode != 2 or "--deck is required" not in r.stderr:
        fail(f"no --deck: exit {r.returncode}: {r.stderr.strip()}")


def case_short_run(app, deck_dir, work, base="taylor-cu-190-rz.toml", steps=STEPS):
    deck = short_deck(deck_dir, work, "short.toml", base, steps)
    out = os.path.join(work, "short")
    r = run(app, "--deck", deck, "--out", out)
    if r.returncode != 0:
        fail(f"short run: exit {r.returncode}: {r.stderr.strip()}")
    for name in ("summary.json", "outline.csv", "snapshot.xmf", "snapshot_00000000.h5", "snapshot_00000000.xmf",
                 "restart_00000000.hprst", "restart_%08d.hprst" % steps):
        if not os.path.exists(os.path.join(out, name)):
            fail(f"short run: {name} missing")
    check_summary(out, 2.54, 0.38, steps)
    check_outline(out)


def case_restart(app, deck_dir, work):
    deck = short_deck(deck_dir, work, "restart.toml")
    full, resumed = os.path.join(work, "full"), os.path.join(work, "resumed")
    r = run(app, "--deck", deck, "--out", full)
    if r.returncode != 0:
        fail(f"full run: exit {r.returncode}: {r.stderr.strip()}")
    mids = sorted(n for n in os.listdir(full)
                  if n.startswith("restart_") and n not in ("restart_00000000.hprst", "restart_%08d.hprst" % STEPS))
    if not mids:
        fail(f"no mid-run restart file in {full}: {sorted(os.listdir(full))}")
    os.makedirs(resumed)
    r = run(app, "--deck", deck, "--out", resumed, "--restart", os.path.join(full, mids[0]))
    if r.returncode != 0:
        fail(f"restarted run: exit {r.returncode}: {r.stderr.strip()}")
    last = "restart_%08d.hprst" % STEPS
    with open(os.path.join(full, last), "rb") as a, open(os.path.join(resumed, last), "rb") as b:
        if a.read() != b.read():
            fail(f"{last} of the run restarted from {mids[0]} differs from the uninterrupted run's")
    with open(os.path.join(full, "outline.csv")) as a, open(os.path.join(resumed, "outline.csv")) as b:
        if a.read() != b.read():
            fail("outline.csv differs after the restart")
    # A restart under a changed deck is refused, naming the key.
    changed = short_deck(deck_dir, work, "changed.toml")
    with open(changed) as f:
        text = f.read().replace("impact_speed_m_s = 190.0", "impact_speed_m_s = 200.0")
    with open(changed, "w") as f:
        f.write(text)
    r = run(app, "--deck", changed, "--out", os.path.join(work, "changed"), "--restart", os.path.join(full, mids[0]))
    if r.returncode == 0 or "[rod] impact_speed_m_s" not in r.stderr:
        fail(f"restart under a changed deck: exit {r.returncode}: {r.stderr.strip()}")


def case_to_rest(app, deck_dir, work, deck="taylor-cu-190-rz.toml"):
    """A shipped deck runs until the rod is at rest (KE < 0.5 %)."""
    out = os.path.join(work, "out")
    r = run(app, "--deck", os.path.join(deck_dir, deck), "--out", out)
    if r.returncode != 0:
        fail(f"{deck} to rest: exit {r.returncode}: {r.stderr.strip()[-600:]}")
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    print(f"final length {s['final_length_cm']:.4f} cm (measured {s['final_length_measured_cm']}), "
          f"footprint {s['footprint_radius_cm']:.4f} cm (measured {s['footprint_radius_measured_cm']}), "
          f"at rest at {s['t_final_us']:.1f} us")
    if s.get("at_rest") is not True or not s["kinetic_energy_fraction"] <= 0.005:
        fail(f"the rod is not at rest: kinetic energy fraction {s['kinetic_energy_fraction']}")
    if not (s["final_length_cm"] < s["initial_length_cm"] and s["footprint_radius_cm"] > s["initial_radius_cm"]):
        fail("the rod did not shorten and spread")
    if abs(s["total_mass"] - s["total_mass_initial"]) > 1e-12 * s["total_mass_initial"]:
        fail("mass changed")
    # The rod starts cold (e = 0), and the compatible stress force turns the
    # acting stress's work into heat exactly: what is left is the time
    # integration's error, 0.1 % at most on these decks.
    energy_error = (s["kinetic_energy_final"] + s["internal_energy_final"]) / s["kinetic_energy_initial"] - 1.0
    print(f"total energy at rest: {100 * energy_error:+.3f} % of the initial kinetic energy")
    if not abs(energy_error) <= 0.01:
        fail(f"total energy changed by {100 * energy_error:+.2f} % (more than 1 %)")


def case_rate_parts(app, deck_dir, work):
    try:
        import h5py  # noqa: F401
    except ImportError:
        print("h5py missing: skipped")
        sys.exit(77)
    plain = short_deck(deck_dir, work, "plain.toml")
    with open(plain) as f:
        text = f.read()
    parts = os.path.join(work, "parts.toml")
    with open(parts, "w") as f:
        f.write(re.sub(r"(?m)^restart_interval_us = .*$", "\\g<0>\nrate_parts = true", text))
    a, b = os.path.join(work, "plain"), os.path.join(work, "parts")
    for deck, out in ((plain, a), (parts, b)):
        r = run(app, "--deck", deck, "--out", out)
        if r.returncode != 0:
            fail(f"{os.path.basename(deck)}: exit {r.returncode}: {r.stderr.strip()}")
    causes = ("pressure", "deviator", "viscosity", "hourglass")
    fields = {"velocity_points": tuple("a_" + c for c in causes), "stress_points": tuple("de_" + c for c in causes)}
    problems, largest = hf.check_rate_parts(a, b, fields, ("restart_%08d.hprst" % STEPS, "outline.csv"))
    if problems:
        fail("; ".join(problems[:5]))
    if not (largest["a_deviator"] > 0.0 and largest["de_deviator"] > 0.0):
        fail("a_deviator or de_deviator is zero in every snapshot")


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    app, deck_dir, work, case = sys.argv[1:]
    work = os.path.join(work, case)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    if case == "bad_deck":
        case_bad_deck(app, deck_dir, work)
    elif case == "short_run":
        case_short_run(app, deck_dir, work)
    elif case == "deck_3d":
        case_short_run(app, deck_dir, work, "taylor-cu-190-3d.toml", 1)
    elif case == "restart":
        case_restart(app, deck_dir, work)
    elif case == "to_rest":
        case_to_rest(app, deck_dir, work)
    elif case == "to_rest_2x":
        case_to_rest(app, deck_dir, work, "taylor-cu-190-rz-2x.toml")
    elif case == "to_rest_3d":
        case_to_rest(app, deck_dir, work, "taylor-cu-190-3d.toml")
    elif case == "rate_parts":
        case_rate_parts(app, deck_dir, work)
    else:
        sys.exit(f"check_taylor_app.py: unknown case {case}")
    print(f"check_taylor_app.py {case}: ok")


if __name__ == "__main__":
    main()
