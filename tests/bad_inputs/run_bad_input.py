#!/usr/bin/python3
"""Runs one case of the bad-input catalogue (catalogue.toml beside this
script) against the real program and checks its outcome.

  run_bad_input.py --list [PROGRAM ...]      case names (';'-separated) of those programs
  run_bad_input.py CASE WORK_DIR PROGRAM=PATH ...

Exit 2 cases: exit code 2, every message fragment on stderr, and no file in
the output folder (for the apps it is not even created on a deck error).
Exit 4 cases, run_state "mid_run": the message names the failing step N >= 2
(at least one good step), its time, a particle and the quantity;
summary.json has "complete": false, the error and steps = N - 1; the last
good snapshot_<N-1>.h5 reads with h5py (finite positions, positive density,
its step and time) and is the last of snapshot.xmf; restart_<N-1>.hprst has
a valid header, checksum and trailer; no temporary file is left; and a run
restarted from that file fails at step N again with the same message (the
restart holds the complete last good state). "before_step_1": summary.json
is the only file. Exit 77 (skipped) when a mid-run case finds no h5py.
Python 3.11 standard library (tomllib), plus h5py and numpy for mid-run cases.
"""

import json
import os
import re
import shutil
import struct
import subprocess
import sys
import tomllib

HERE = os.path.dirname(os.path.abspath(__file__))
SKIP = 77


def fail(message):
    sys.exit("run_bad_input.py: FAIL: " + message)


def load_catalogue():
    with open(os.path.join(HERE, "catalogue.toml"), "rb") as f:
        cases = tomllib.load(f)["case"]
    known = {"name", "about", "program", "args", "exit", "message", "prepare", "edit", "run_state", "remains"}
    for c in cases:
        what = c.get("name", "a case")
        if set(c) - known or not {"name", "about", "program", "args", "exit", "message"} <= set(c):
            fail(f"catalogue.toml: {what}: keys {sorted(c)}; known {sorted(known)}")
        if c["exit"] not in (2, 4) or (c["exit"] == 4) != ("run_state" in c) or ("run_state" in c) != ("remains" in c):
            fail(f"catalogue.toml: {what}: exit {c['exit']} needs run_state and remains exactly when it is 4")
        if c.get("run_state", "mid_run") not in ("mid_run", "before_step_1") or not c["message"]:
            fail(f"catalogue.toml: {what}: run_state {c.get('run_state')}, message {c['message']}")
    names = [c["name"] for c in cases]
    dupes = {n for n in names if names.count(n) > 1}
    if dupes:
        fail(f"catalogue.toml: repeated case names {sorted(dupes)}")
    return {c["name"]: c for c in cases}


def expand(arg, places):
    for key, value in places.items():
        arg = arg.replace("{" + key + "}", value)
    return arg


def run(programs, program, args, places):
    if program not in programs:
        fail(f"no path given for {program}")
    env = dict(os.environ, OMP_PROC_BIND="false", OMP_NUM_THREADS=os.environ.get("OMP_NUM_THREADS", "1"))
    command = [programs[program]] + [expand(a, places) for a in args]
    return subprocess.run(command, capture_output=True, text=True, env=env, timeout=600)


def files_in(folder):
    return sorted(os.listdir(folder)) if os.path.isdir(folder) else []


def require_fragments(name, stderr, fragments):
    for fragment in fragments:
        if fragment not in stderr:
            fail(f"{name}: stderr lacks {fragment!r}:\n{stderr}")


def edit_file(edit, places):
    path = expand(edit["file"], places)
    with open(path, "rb") as f:
        data = bytearray(f.read())
    if "truncate" in edit:
        if not edit["truncate"] < len(data):
            fail(f"{path}: {len(data)} bytes, cannot truncate to {edit['truncate']}")
        data = data[:edit["truncate"]]
    if "flip_byte" in edit:
        data[edit["flip_byte"]] ^= 0xFF
    with open(path, "wb") as f:
        f.write(data)


def read_restart(path):
    """Header, checksum and trailer of a restart file (core/include/hullpoint/io/restart.hpp);
    returns (app, geometry, dim, step, time, array names)."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"HULLPTRS":
        fail(f"{path}: bad magic")
    version, order, size, checksum = struct.unpack_from("<IIQQ", data, 8)
    if version != 1 or order != 0x01020304:
        fail(f"{path}: version {version}, byte order {order:#x}")
    if len(data) != 32 + size + 8 or data[32 + size:] != b"HPRSTEND":
        fail(f"{path}: {len(data)} bytes, the header announces {32 + size + 8} with the trailer")
    payload = data[32:32 + size]
    h = 0xCBF29CE484222325
    for byte in payload:
        h = ((h ^ byte) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    if h != checksum:
        fail(f"{path}: checksum mismatch")
    at = 0

    def take(fmt):
        nonlocal at
        values = struct.unpack_from("<" + fmt, payload, at)
        at += struct.calcsize("<" + fmt)
        return values if len(values) > 1 else values[0]

    def text():
        nonlocal at
        n = take("I")
        at += n
        return payload[at - n:at].decode()

    app, geometry = text(), text()
    dim, step, time, count = take("i"), take("q"), take("d"), take("I")
    names = []
    for _ in range(count):
        names.append(text())
        kind, rank = take("B"), take("I")
        n = 1
        for _ in range(rank):
            n *= take("Q")
        at += n * {1: 8, 2: 8, 3: 4}[kind]
    if at != size:
        fail(f"{path}: payload of {size} bytes, the arrays end at {at}")
    return app, geometry, dim, step, time, names


def check_snapshot(path, step, time):
    import h5py
    import numpy as np
    with h5py.File(path, "r") as f:
        if int(f.attrs["step"]) != step or float(f.attrs["time"]) != time:
            fail(f"{path}: step {f.attrs['step']}, time {f.attrs['time']}; expected {step}, {time}")
        for group in ("stress_points", "velocity_points"):
            x = f[group]["x"][...]
            if x.size == 0 or not np.all(np.isfinite(x)):
                fail(f"{path}: /{group}/x is empty or not finite")
        rho = f["stress_points"]["rho"][...]
        if not np.all(rho > 0.0):
            fail(f"{path}: the last good state has a density that is not positive")


def check_mid_run(c, r, out, programs, places):
    first = next((line for line in r.stderr.splitlines() if " (t = " in line), "")
    m = re.search(r"step (\d+) \(t = [^)]* us\): ", first)
    if not m:
        fail(f"{c['name']}: the message names no step and time: {r.stderr}")
    failed = int(m.group(1))
    if failed < 2:
        fail(f"{c['name']}: step {failed} failed; a mid-run case needs a good step before")
    if not re.search(r"(stress|velocity) point (neighbors: particle )?\d+", first[m.end():]):
        fail(f"{c['name']}: the message names no particle: {first}")
    good = failed - 1
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    if summary.get("complete") is not False or summary.get("steps") != good:
        fail(f"{c['name']}: summary.json: complete {summary.get('complete')}, steps {summary.get('steps')} "
             f"(expected false, {good})")
    error = summary.get("error", "")
    if not error or error not in first:
        fail(f"{c['name']}: summary.json error {error!r} is not the message {first!r}")
    files = files_in(out)
    leftovers = [n for n in files if ".partial." in n]
    if leftovers:
        fail(f"{c['name']}: temporary files left: {leftovers}")
    snapshot, restart = "snapshot_%08d.h5" % good, "restart_%08d.hprst" % good
    for name in [n.replace("{good}", "%08d" % good) for n in c["remains"]] + [snapshot, restart]:
        if name not in files:
            fail(f"{c['name']}: {name} missing from {files}")
    if any(n.startswith("snapshot_") and n.endswith(".h5") and n > snapshot for n in files):
        fail(f"{c['name']}: a snapshot after the last good step: {files}")
    with open(os.path.join(out, "snapshot.xmf")) as f:
        series = re.findall(r"(snapshot_\d+\.h5):", f.read())
    if not series or series[-1] != snapshot:
        fail(f"{c['name']}: snapshot.xmf does not end with step {good}: {series[-1:]}")
    check_snapshot(os.path.join(out, snapshot), good, summary["t_final"])
    app, _, _, step, time, names = read_restart(os.path.join(out, restart))
    if app != c["program"] or step != good or time != summary["t_final"]:
        fail(f"{c['name']}: {restart} holds {app} step {step} t = {time}")
    for array in ("stress/x", "stress/rho", "velocity/x", "velocity/u", "stress_to_vel/indices", "vel_to_stress/indices"):
        if array not in names:
            fail(f"{c['name']}: {restart} has no array {array}: {names}")
    # The restart resumes: from it the failing step repeats, message and all.
    resumed = os.path.join(places["work"], "resumed")
    args = [a if a != "{out}" else resumed for a in c["args"]] + ["--restart", os.path.join(out, restart)]
    again = run(programs, c["program"], args, places)
    first_again = next((line for line in again.stderr.splitlines() if " (t = " in line), "")
    if again.returncode != 4 or first_again != first:
        fail(f"{c['name']}: the run restarted from {restart} exited {again.returncode} with\n{again.stderr}\n"
             f"instead of repeating\n{first}")
    print(f"{c['name']}: exit 4 at step {failed} after {good} good steps; {snapshot} and {restart} complete; "
          f"the restart repeats the failure")


def check_before_step_1(c, out):
    files = files_in(out)
    if files != sorted(c["remains"]):
        fail(f"{c['name']}: expected {sorted(c['remains'])} alone, found {files}")
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    if summary.get("complete") is not False or summary.get("steps") != 0 or "overflow" not in summary.get("error", ""):
        fail(f"{c['name']}: summary.json: {summary}")
    print(f"{c['name']}: exit 4 before step 1; {', '.join(files)} alone")


def run_case(c, work, programs):
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    out = os.path.join(work, "out")
    places = {"inputs": HERE, "work": work, "out": out}
    if c.get("run_state") == "mid_run":
        try:
            import h5py  # noqa: F401
            import numpy  # noqa: F401
        except ImportError:
            print(f"{c['name']}: h5py or numpy missing: skipped")
            sys.exit(SKIP)
    for p in c.get("prepare", []):
        r = run(programs, p["program"], p["args"], places)
        if r.returncode != 0:
            fail(f"{c['name']}: preparing run {p['program']} exited {r.returncode}:\n{r.stderr}")
    if "edit" in c:
        edit_file(c["edit"], places)
    if c["program"] == "hullpoint-neighbors":
        os.makedirs(out)
    r = run(programs, c["program"], c["args"], places)
    if r.returncode != c["exit"]:
        fail(f"{c['name']}: exit code {r.returncode}, expected {c['exit']}\nstdout: {r.stdout}\nstderr: {r.stderr}")
    require_fragments(c["name"], r.stderr, c["message"])
    if c["exit"] == 2:
        if files_in(out):
            fail(f"{c['name']}: files written on bad input: {files_in(out)}")
        print(f"{c['name']}: exit 2, nothing written: {r.stderr.strip().splitlines()[0]}")
    elif c.get("run_state") == "mid_run":
        check_mid_run(c, r, out, programs, places)
    elif c.get("run_state") == "before_step_1":
        check_before_step_1(c, out)
    else:
        fail(f"{c['name']}: exit {c['exit']} without a run_state")


def main():
    cases = load_catalogue()
    if len(sys.argv) >= 2 and sys.argv[1] == "--list":
        wanted = set(sys.argv[2:])
        print(";".join(n for n, c in cases.items() if not wanted or c["program"] in wanted))
        return
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    name, work = sys.argv[1], sys.argv[2]
    programs = dict(a.split("=", 1) for a in sys.argv[3:])
    if name not in cases:
        fail(f"no case {name} in catalogue.toml")
    run_case(cases[name], os.path.abspath(work), programs)


if __name__ == "__main__":
    main()
