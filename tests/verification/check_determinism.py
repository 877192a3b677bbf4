#!/usr/bin/python3
"""Bitwise determinism of the apps (issue 9, part 5).

  check_determinism.py noh_threads APP DECK WORK_DIR
      hullpoint-noh on a few steps of DECK with 1 and with 2 OpenMP threads:
      every file it writes (restart files, HDF5 snapshots, XDMF, profile.csv;
      not the PNG, matplotlib's) the same bytes, and summary.json the same
      but for wall_seconds, threads and backend; a 2-thread run restarted
      from the 1-thread run's middle restart file ends with its bytes.
  check_determinism.py neighbors APP WORK_DIR
      hullpoint-neighbors on random 2-D and 3-D point sets (collocated, and
      dual with boundary flags): the output the same bytes with 1 and 2
      threads, and the pairs of a row-permuted input, mapped back through
      the permutation, the same pairs.
The thread count goes in as OMP_NUM_THREADS=N, which every Kokkos version
reads (Kokkos's own flag is --kokkos-threads=N up to 4.2 and
--kokkos-num-threads=N from 3.7 on); for
hullpoint-noh, summary.json's threads field shows it took.
"""

import json
import os
import random
import re
import shutil
import subprocess
import sys

problems = []


def check(cond, what):
    if not cond:
        problems.append(what)
        print("FAIL: " + what)


def env(threads):
    return dict(os.environ, OMP_PROC_BIND="false", OMP_NUM_THREADS=str(threads))


def run(cmd, threads):
    r = subprocess.run(cmd, env=env(threads), capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        print(f"FAIL: {' '.join(cmd)}: exit {r.returncode}: {r.stderr.strip()[-600:]}")
        sys.exit(1)
    return r


def read(path):
    with open(path, "rb") as f:
        return f.read()


# ---- hullpoint-noh -----------------------------------------------------------

def case_noh_threads(app, deck, work):
    with open(deck) as f:
        text = f.read()
    # A few steps with interval outputs on the way.
    for key, value in (("t_end", "0.8"), ("snapshot_interval", "0.25"), ("restart_interval", "0.25")):
        text, n = re.subn(rf"(?m)^{key} = .*$", f"{key} = {value}", text)
        check(n == 1, f"{deck}: no single '{key} = ' line")
    os.makedirs(work, exist_ok=True)
    short = os.path.join(work, "short.toml")
    with open(short, "w") as f:
        f.write(text)
    outs = {}
    for threads in (1, 2):
        out = os.path.join(work, f"threads_{threads}")
        shutil.rmtree(out, ignore_errors=True)
        run([app, "--deck", short, "--out", out, "--quiet"], threads)
        outs[threads] = out
    a, b = outs[1], outs[2]
    sa, sb = json.loads(read(os.path.join(a, "summary.json"))), json.loads(read(os.path.join(b, "summary.json")))
    check(sa["threads"] == 1 and sb["threads"] == 2, f"threads in summary.json: {sa['threads']}, {sb['threads']}")
    check(sa["steps"] >= 5, f"only {sa['steps']} steps: the comparison shows little")
    for key in ("wall_seconds", "threads", "backend"):
        sa.pop(key, None)
        sb.pop(key, None)
    for key in sorted(set(sa) | set(sb)):
        check(sa.get(key) == sb.get(key), f"summary.json {key}: {sa.get(key)!r} (1 thread) vs {sb.get(key)!r} (2)")
    names = sorted(os.listdir(a))
    check(names == sorted(os.listdir(b)), f"different files: {sorted(set(names) ^ set(os.listdir(b)))}")
    restarts = [n for n in names if n.endswith(".hprst")]
    check(len(restarts) >= 3, f"expected interval restart files, got {restarts}")
    compared = 0
    for name in names:
        if name in ("summary.json", "profile.png"):  # the PNG's bytes are matplotlib's, not hullpoint's
            continue
        check(read(os.path.join(a, name)) == read(os.path.join(b, name)), f"{name} differs between 1 and 2 threads")
        compared += 1
    # Restarted with 2 threads from the 1-thread run's middle restart file:
    # the same last restart file and profile as the 1-thread run.
    middle = restarts[len(restarts) // 2]
    resumed = os.path.join(work, "threads_2_resumed")
    shutil.rmtree(resumed, ignore_errors=True)
    run([app, "--deck", short, "--out", resumed, "--quiet", "--restart", os.path.join(a, middle)], 2)
    for name in (restarts[-1], "profile.csv"):
        check(read(os.path.join(a, name)) == read(os.path.join(resumed, name)),
              f"{name} of the 2-thread run restarted from {middle} differs from the 1-thread run's")
    print(f"noh: {sa['steps']} steps, {compared} files identical with 1 and 2 threads, "
          f"and after a 2-thread restart from {middle}")


# ---- hullpoint-neighbors -----------------------------------------------------

def write_points(path, dim, points, boundary=None):
    axes = "xyz"[:dim]
    with open(path, "w") as f:
        f.write(",".join(axes) + (",boundary" if boundary is not None else "") + "\n")
        for k, p in enumerate(points):
            row = [repr(v) for v in p] + ([str(boundary[k])] if boundary is not None else [])
            f.write(",".join(row) + "\n")


def read_pairs(path):
    lines = read(path).decode().splitlines()
    check(lines[0] == "i,j", f"{path}: header {lines[0]!r}")
    return [tuple(int(v) for v in line.split(",")) for line in lines[1:]]


def case_neighbors(app, work):
    os.makedirs(work, exist_ok=True)
    rng = random.Random(4242)
    # About 30 candidates a point: the radius of the C++ determinism test
    # (the default radius, from the nearest spacing, is small for random points).
    for dim, n, dual, radius in ((2, 800, False, 2.2), (3, 600, False, 1.9), (2, 700, True, 2.2)):
        side = 20.0 if dim == 2 else 8.0
        tag = f"{dim}d_{'dual' if dual else 'collocated'}"
        targets = [tuple(rng.uniform(0.0, side) for _ in range(dim)) for _ in range(n)]
        # Dual: boundary flags on the targets near the box faces (shielding, N8).
        edge = [int(any(c < 0.7 or c > side - 0.7 for c in p)) for p in targets] if dual else None
        sources = [tuple(rng.uniform(0.0, side) for _ in range(dim)) for _ in range(n + 53)] if dual else None
        # Permutations: new row pt[i] holds old row i.
        pt = list(range(n))
        rng.shuffle(pt)
        ps = list(range(len(sources))) if dual else pt
        if dual:
            rng.shuffle(ps)

        def files(prefix, perm_t, perm_s):
            t_rows, s_rows = [None] * n, None
            for i, p in enumerate(targets):
                t_rows[perm_t[i]] = p
            t_flags = None
            if dual:
                t_flags = [0] * n
                for i in range(n):
                    t_flags[perm_t[i]] = edge[i]
                s_rows = [None] * len(sources)
                for j, p in enumerate(sources):
                    s_rows[perm_s[j]] = p
            tp = os.path.join(work, f"{prefix}_targets.csv")
            write_points(tp, dim, t_rows, t_flags)
            args = ["--input", tp, "--radius", repr(radius)]
            if dual:
                sp = os.path.join(work, f"{prefix}_sources.csv")
                write_points(sp, dim, s_rows)
                args += ["--sources", sp]
            return args

        plain = files(tag, list(range(n)), list(range(len(sources))) if dual else list(range(n)))
        permuted = files(tag + "_permuted", pt, ps)
        out = {}
        for threads in (1, 2):
            out[threads] = os.path.join(work, f"{tag}_t{threads}.csv")
            run([app, *plain, "--output", out[threads], "--quiet"], threads)
        check(read(out[1]) == read(out[2]), f"{tag}: output differs between 1 and 2 threads")
        perm_out = os.path.join(work, f"{tag}_permuted.csv")
        run([app, *permuted, "--output", perm_out, "--quiet"], 2)
        ref = read_pairs(out[1])
        check(len(ref) >= 4 * n, f"{tag}: only {len(ref)} pairs")
        inverse_t = {new: old for old, new in enumerate(pt)}
        inverse_s = {new: old for old, new in enumerate(ps)}
        back = sorted((inverse_t[i], inverse_s[j]) for i, j in read_pairs(perm_out))
        check(back == ref, f"{tag}: the permuted input's pairs, mapped back, differ "
                           f"({len(set(back) ^ set(ref))} pairs in one list only)")
        print(f"neighbors {tag}: {n} points, {len(ref)} pairs identical with 1 and 2 threads and permuted")


def main():
    if len(sys.argv) >= 2 and sys.argv[1] == "noh_threads" and len(sys.argv) == 5:
        case_noh_threads(*sys.argv[2:])
    elif len(sys.argv) >= 2 and sys.argv[1] == "neighbors" and len(sys.argv) == 4:
        case_neighbors(*sys.argv[2:])
    else:
        print("usage: check_determinism.py noh_threads APP DECK WORK_DIR | neighbors APP WORK_DIR")
        sys.exit(2)
    if problems:
        sys.exit(1)
    print("PASS")


if __name__ == "__main__":
    main()
