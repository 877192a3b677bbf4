#!/usr/bin/python3
"""Crash-safe output of hullpoint-noh (issue 9, part 3): SIGKILL a run at
several moments, then read every file under its final name.

  check_crash_safe.py APP DECK WORK_DIR

DECK writes a snapshot and a restart file about every step. One output
folder sees a chain of runs, each resuming from the newest restart file
there (as a user restarts a crashed run), each killed in its own way:
after a delay (before, during or after the start-up); inside a write,
by strace injecting SIGKILL at the app's n-th rename (the file complete
under its temporary name .NAME.partial.PID, not yet renamed) or n-th write
(the file cut short); and the plot script while it saves profile.png
(polled for: its temporary appears, SIGSTOP freezes the script, SIGKILL
lands while the temporary is still there). Without a usable strace the
write kills poll for temporaries the same way (best effort).
After each kill:
  - every snapshot_*.h5 opens with h5py and every dataset reads whole;
  - every .xmf (sidecars and the series snapshot.xmf) is XML whose HDF
    DataItems name existing files and datasets of their Dimensions;
  - every restart_*.hprst has a complete header, payload and trailer, and
    the newest and one other, chosen at random, resume: the app run with
    --restart on it and a deck whose t_end lies just beyond its time exits
    0 with a complete summary;
  - summary.json, profile.csv and profile.png, where present, are whole.
A last run in the folder completes; it must have removed the temporaries
the killed runs left (apps remove stale temporaries of dead processes at
start), and everything is checked once more. Needs h5py (exit 77 without).
"""

import hashlib
import json
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hullpoint_files as hf  # noqa: E402

try:
    import h5py  # noqa: F401
except ImportError:
    print("h5py missing: skipped")
    sys.exit(77)

ENV = dict(os.environ, OMP_PROC_BIND="false", OMP_NUM_THREADS="1")
# Runs that need no plot get a matplotlib that fails to import, so the app
# skips profile.png (the plot takes longer than the run); set in main().
QUICK = dict(ENV)
# The kills, in order: ("delay", seconds after the start); ("rename", N):
# at the app's N-th rename, a file complete under its temporary name but
# not renamed; ("write", N) / ("writev", N): at its N-th call of that kind,
# a file cut short (strace counts each system call on its own). A resumed
# run rewrites the series first, then per output step the snapshot, its
# sidecar, the series and the restart file; small files end with a
# write(), large ones go out in writev()s, the series one per snapshot it
# lists. With this deck rename 5 and write 4 hit a restart file, rename 2
# a snapshot, rename 3 a sidecar, writev 2 the series, and ("writev",
# "snapshot") counts the series' snapshots to cut the next snapshot short
# (the script prints what each kill hit).
# ("png", None): the plot script while it saves profile.png (the app goes
# on and exits 0).
PLAN = [("delay", 0.25), ("rename", 5), ("write", 4), ("delay", 0.5), ("rename", 3), ("writev", 2),
        ("rename", 2), ("writev", "snapshot"), ("delay", 0.05), ("png", None)]
SYSCALLS = {"rename": "rename,renameat,renameat2", "write": "write", "writev": "writev"}
# Without strace the script polls for a temporary instead (best effort).
POLLED = {"rename": "restart", "write": "h5", "writev": "h5"}
# Temporary names of each write ({pid}: the app's; {step}: the step, 8 digits).
WRITES = {
    "restart": ".restart_{step}.hprst.partial.{pid}",
    "h5": ".snapshot_{step}.h5.partial.{pid}",
    "sidecar": ".snapshot_{step}.xmf.partial.{pid}",
    "series": ".snapshot.xmf.partial.{pid}",
}
PNG = re.compile(r"^\.profile\.png\.partial\.([0-9]+)\.png$")  # the plot script's, a child of the app
STEP = re.compile(r"^(?:snapshot|restart)_([0-9]{8})\.")

problems = []


def fail_now(message):
    print("FAIL: " + message)
    sys.exit(1)


def newest_restart(folder):
    names = sorted(n for n in os.listdir(folder) if hf.RESTART.match(n))
    return os.path.join(folder, names[-1]) if names else None


def series_entries(out, step):
    """Snapshots a run resumed at `step` lists in its series (SnapshotSeries::resume)."""
    return sum(1 for n in os.listdir(out) if hf.SNAPSHOT_XMF.match(n) and int(n[9:17]) <= step)


def strace_works():
    try:
        return subprocess.run(["strace", "-qq", "-o", os.devnull, "true"], capture_output=True).returncode == 0
    except OSError:
        return False


def launch(app, deck, out, restart, inject=None, env=None):
    """The app on the deck in out; inject = (calls, n) runs it under strace,
    which kills it with SIGKILL on entering the n-th of those calls."""
    cmd = [app, "--deck", deck, "--out", out, "--quiet"]
    if restart:
        cmd += ["--restart", restart]
    if inject:
        calls, n = inject
        cmd = ["strace", "-qq", "-o", os.devnull, "-e", f"trace={calls}", "-e", f"inject={calls}:signal=KILL:when={n}",
               "--"] + cmd
    return subprocess.Popen(cmd, env=env or QUICK, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def kill_during_write(proc, out, what, skip, timeout):
    """Kills proc while a temporary of `what` exists (the first `skip` seen
    are let through, so the kills fall at different steps). Returns the
    temporary's name, or None when the run ended or the time ran out.
    Small files are written in tens of microseconds: between listings of
    the folder the loop probes the names the next steps would use."""
    before = set(os.listdir(out))
    if what != "png":
        pattern = re.compile("^" + re.escape(WRITES[what]).replace(re.escape("{step}"), "[0-9]{8}")
                             .replace(re.escape("{pid}"), str(proc.pid)) + "$")
    seen = set()
    step, listed = 0, 0.0
    end = time.monotonic() + timeout
    while time.monotonic() < end and proc.poll() is None:
        now = time.monotonic()
        if now - listed > 0.005:
            names = os.listdir(out)
            listed = now
            step = max([int(m.group(1)) for m in map(STEP.match, names) if m] + [step])
            if what == "png":
                found = [(n, int(PNG.match(n).group(1))) for n in names if PNG.match(n) and n not in before]
            else:
                found = [(n, proc.pid) for n in names if pattern.match(n)]
        elif what == "png":
            found = []
        else:
            probes = {WRITES[what].format(step=f"{k:08d}", pid=proc.pid) for k in range(step, step + 4)}
            found = [(n, proc.pid) for n in probes if os.path.exists(os.path.join(out, n))]
        for name, target in found:
            if len(seen) < skip and name not in seen:
                seen.add(name)
                continue
            if name in seen:
                continue
            try:
                os.kill(target, signal.SIGSTOP)
            except ProcessLookupError:
                continue
            if os.path.exists(os.path.join(out, name)):
                os.kill(target, signal.SIGKILL)
                proc.wait(timeout=120)  # after the plot script's kill, the app goes on without its plot
                return name
            os.kill(target, signal.SIGCONT)  # the write finished in between: try the next one
            seen.add(name)
    proc.kill()
    proc.wait()
    return None


class Checker:
    """Checks files new or changed since the last call (a rename onto a
    final name gives a new inode), everything when full."""

    def __init__(self, out):
        self.out, self.seen = out, {}

    def run(self, full=False):
        found = []
        h5_cache = {}

        def h5_problems(path):
            if path not in h5_cache:
                h5_cache[path] = hf.check_h5(path)
            return h5_cache[path]

        names = sorted(os.listdir(self.out))
        for name in names:
            path = os.path.join(self.out, name)
            st = os.stat(path)
            key = (st.st_ino, st.st_size, st.st_mtime_ns)
            if not full and self.seen.get(name) == key:
                continue
            self.seen[name] = key
            if hf.SNAPSHOT_H5.match(name):
                found += h5_problems(path)
            elif hf.SNAPSHOT_XMF.match(name) or name == "snapshot.xmf":
                found += hf.check_xmf(path, h5_problems)
            elif hf.RESTART.match(name):
                found += hf.check_restart(path)
            elif name == "summary.json":
                found += hf.check_summary(path)
            elif name == "profile.csv":
                found += hf.check_profile(path)
            elif name == "profile.png":
                found += hf.check_png(path)
        return found


def deck_until(deck_text, t_end, path):
    text, n = re.subn(r"(?m)^t_end = .*$", f"t_end = {t_end!r}", deck_text)
    if n != 1:
        fail_now("the deck has no single 't_end = ' line")
    with open(path, "w") as f:
        f.write(text)
    return path


def resume(app, deck_text, held, work, index):
    """Runs the app from a held restart file to just beyond its time."""
    t = hf.read_restart(held)["time"]
    out = os.path.join(work, f"resumed_{index:02d}")
    deck = deck_until(deck_text, t + 0.05, os.path.join(work, f"resume_{index:02d}.toml"))
    r = subprocess.run([app, "--deck", deck, "--out", out, "--quiet", "--restart", held],
                       env=QUICK, capture_output=True, text=True, timeout=120)
    if r.returncode != 0:
        return [f"resuming {os.path.basename(held)} (t = {t}): exit {r.returncode}: {r.stderr.strip()[-400:]}"]
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    if s.get("complete") is not True or not s["t_final"] > t:
        return [f"resuming {os.path.basename(held)}: the run did not reach t_end (summary {s.get('t_final')})"]
    return []


def main():
    if len(sys.argv) != 4:
        fail_now("usage: check_crash_safe.py APP DECK WORK_DIR")
    app, deck, work = sys.argv[1:]
    started = time.monotonic()
    shutil.rmtree(work, ignore_errors=True)
    out, held_dir = os.path.join(work, "run"), os.path.join(work, "held")
    os.makedirs(out)
    os.makedirs(held_dir)
    no_plot = os.path.join(work, "no_matplotlib")
    os.makedirs(no_plot)
    with open(os.path.join(no_plot, "matplotlib.py"), "w") as f:
        f.write('raise ImportError("check_crash_safe.py: no plots in this run")\n')
    QUICK["PYTHONPATH"] = no_plot
    with open(deck) as f:
        deck_text = f.read()
    rng = random.Random(20240909)
    checker = Checker(out)
    held, mid_write, left = [], [], []
    held_digests = set()
    use_strace = strace_works()
    print("kills at system calls by strace" if use_strace else "no usable strace: kills by polling for temporaries")
    for k, (mode, arg) in enumerate(PLAN):
        restart = newest_restart(out)
        before = set(hf.temporaries(out))
        if mode in SYSCALLS and use_strace:
            if arg == "snapshot":  # the resumed series' writev()s, then the snapshot's
                arg = 1 + series_entries(out, hf.read_restart(restart)["step"]) if restart else 1
            proc = launch(app, deck, out, restart, (SYSCALLS[mode], arg))
            proc.wait(timeout=120)
            new = sorted(set(hf.temporaries(out)) - before)
            mid_write.extend(new)
            if not new:  # every write goes to a temporary: this kill missed its mark
                problems.append(f"kill {k} at {mode} call {arg} left no temporary")
            moment = f"at its {mode} call {arg}" + (f", during the write of {', '.join(new)}" if new else "")
        elif mode == "delay":
            proc = launch(app, deck, out, restart)
            time.sleep(arg)
            proc.kill()
            proc.wait()
            moment = f"{arg} s after the start"
        else:
            proc = launch(app, deck, out, restart, env=ENV if mode == "png" else None)
            what = POLLED.get(mode, mode)
            name = kill_during_write(proc, out, what, skip=0 if what == "png" else k % 3,
                                     timeout=60.0 if what == "png" else 6.0)
            if name:
                mid_write.append(name)
                moment = f"during the write of {name}"
            else:
                moment = f"no {what} write caught, killed at the time-out"
        status = "killed" if proc.returncode == -signal.SIGKILL else f"exit {proc.returncode}"
        if mode == "png" and proc.returncode != 0:
            problems.append(f"kill {k}: the app exits {proc.returncode} when its plot script is killed")
        found = checker.run()
        problems.extend(f"after kill {k} ({moment}): {p}" for p in found)
        temps = hf.temporaries(out)
        left.append(len(temps))
        restarts = sorted(n for n in os.listdir(out) if hf.RESTART.match(n))
        print(f"kill {k}: {status} {moment}; {len(restarts)} restart files, "
              f"{len(temps)} temporaries {temps if temps else ''}")
        if restarts:
            # The newest and one other; a file already held unchanged is not resumed twice.
            for name in sorted({restarts[-1], rng.choice(restarts[:-1] or restarts)}):
                with open(os.path.join(out, name), "rb") as f:
                    digest = hashlib.sha1(f.read()).hexdigest()
                if digest in held_digests:
                    continue
                held_digests.add(digest)
                copy = os.path.join(held_dir, f"{k}_{name}")
                shutil.copyfile(os.path.join(out, name), copy)
                held.append(copy)

    # A last run completes in the folder: it removes the dead runs' temporaries.
    r = subprocess.run([app, "--deck", deck, "--out", out, "--quiet", "--restart",
                        newest_restart(out)], env=ENV, capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        problems.append(f"the last run exits {r.returncode}: {r.stderr.strip()[-400:]}")
    problems.extend(f"after the last run: {p}" for p in checker.run(full=True))
    if hf.temporaries(out):
        problems.append(f"temporaries left after the last run: {hf.temporaries(out)}")
    if not os.path.exists(os.path.join(out, "summary.json")):
        problems.append("the last run wrote no summary.json")
    else:
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
        if s.get("complete") is not True:
            problems.append("the last run's summary.json says it is not complete")
        problems.extend(hf.check_profile(os.path.join(out, "profile.csv"), rows=s["n_stress_points"]))

    with ThreadPoolExecutor(max_workers=2) as pool:
        for found in pool.map(lambda a: resume(app, deck_text, a[1], work, a[0]), enumerate(held)):
            problems.extend(found)
    print(f"{len(PLAN)} kills, {len(mid_write)} during a write ({', '.join(mid_write)}); "
          f"temporaries left after each kill: {left}; {len(held)} restart files resumed; "
          f"{time.monotonic() - started:.1f} s")
    if len(mid_write) < 2:  # by polling, without strace, a kill may miss the short writes
        problems.append(f"only {len(mid_write)} kills landed during a write; the test needs at least 2")
    for p in problems:
        print("FAIL: " + p)
    if problems:
        sys.exit(1)
    print("PASS")


if __name__ == "__main__":
    main()
