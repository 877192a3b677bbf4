#!/usr/bin/python3
"""Reads hullpoint-bench's JSON (--benchmark_out=FILE --benchmark_out_format=json),
prints the ratios the issues ask for, each from the one run, and draws them.

    /usr/bin/python3 bench/plot_bench.py bench.json [--out bench.png]

Ratios (hullpoint over its baseline, both in the same file): interior_hull
over qhull_per_particle and qhull_delaunay at one thread, and all threads over
one; the hull engine over Voronoi-cell clipping on identical candidate sets
(the measurement behind the choice of algorithm), and the engine's share of
interior_hull's time at one thread (what any engine change could remove); the MLS kernels over the Eigen loops (default space and Serial) and their
bytes_per_second as a fraction of stream_triad's, and their full-size rate over
their rate on a lattice that stays in cache (about 1: the kernel is not bound
by memory bandwidth, so its triad fraction is bounded by its arithmetic, and
a faster memory would not raise it); the small dense solvers over
Eigen. noh_step's particle-steps per second against the problem size shows
whether the cost per particle stays flat. A pair one side of which is missing
(a --benchmark_filter run) is left out. With repetitions the medians are used.

The figure: the speed-ups on a log scale, the triad fractions, and noh_step
against N. Exit status 2 on a file that is not benchmark JSON."""

import argparse
import json
import os
import sys

SUFFIXES = ("/manual_time", "/real_time")
# Groups printed as percentages and kept out of the speed-up figure's bars.
PERCENT = ("MLS triad fraction", "hull engine share")


def load(path):
    """name -> counters of each benchmark (medians when repeated)."""
    try:
        with open(path) as f:
            data = json.load(f)
        runs = data["benchmarks"]
    except (OSError, ValueError, KeyError, TypeError) as e:
        sys.exit(f"plot_bench.py: {path} is not Google Benchmark JSON: {e}")
    repeated = any(r.get("run_type") == "aggregate" for r in runs)
    out = {}
    for r in runs:
        if repeated and not (r.get("run_type") == "aggregate" and r.get("aggregate_name") == "median"):
            continue
        if r.get("error_occurred"):
            continue
        name = r.get("run_name", r["name"])
        for s in SUFFIXES:
            if name.endswith(s):
                name = name[: -len(s)]
        out[name] = r
    return data.get("context", {}), out


def rate(b, name, counter="particles_per_second"):
    r = b.get(name)
    return None if r is None or counter not in r else float(r[counter])


def ratio_rows(b):
    """(group, what, ratio) for every pair present in b."""
    rows = []

    def pair(group, what, num, den, counter="particles_per_second"):
        a, c = rate(b, num, counter), rate(b, den, counter)
        if a is not None and c is not None and c > 0:
            rows.append((group, what, a / c))

    for d in ("2d", "3d"):
        pair("interior hull", f"{d} over qhull per particle (1 thread)", f"interior_hull/{d}/threads:1", f"qhull_per_particle/{d}")
        pair("interior hull", f"{d} over qhull Delaunay (1 thread)", f"interior_hull/{d}/threads:1", f"qhull_delaunay/{d}")
        threads = b.get(f"interior_hull/{d}/threads:all", {}).get("threads")
        pair("interior hull", f"{d} {int(threads) if threads else 'all'} threads over 1", f"interior_hull/{d}/threads:all",
             f"interior_hull/{d}/threads:1")
        pair("hull engine", f"{d} hull over Voronoi clipping", f"hull_engine/{d}/inverted_hull", f"hull_engine/{d}/voronoi_clip")
        pair("hull engine share", f"{d} of interior_hull (1 thread)", f"interior_hull/{d}/threads:1",
             f"hull_engine/{d}/inverted_hull")
    for k in ("gradient", "divergence"):
        for d in ("2d", "3d"):
            pair("MLS", f"{k} {d} over Eigen", f"mls_{k}/{d}", f"eigen_mls_{k}/{d}")
            pair("MLS", f"{k} {d} over Eigen (Serial)", f"mls_{k}/{d}/serial", f"eigen_mls_{k}/{d}/serial")
            pair("MLS triad fraction", f"{k} {d}", f"mls_{k}/{d}", "stream_triad/16777216", "bytes_per_second")
            pair("MLS full over cached", f"{k} {d} (about 1: not bound by memory)", f"mls_{k}/{d}",
                 f"mls_{k}/{d}/in_cache")
    for k, dims in (("sym_eigen", ("2d", "3d")), ("spd_solve", ("3d", "4d"))):
        for d in dims:
            pair("dense", f"{k} {d} over Eigen", f"{k}/{d}", f"eigen_{k}/{d}")
    return rows


def noh_steps(b):
    """geometry -> [(points, particle-steps per second)] sorted by size."""
    out = {}
    for name, r in b.items():
        parts = name.split("/")
        if len(parts) == 3 and parts[0] == "noh_step" and "particles_per_second" in r:
            points = float(r.get("points", parts[2]))
            out.setdefault(parts[1], []).append((points, float(r["particles_per_second"])))
    return {g: sorted(v) for g, v in out.items()}


def print_table(context, rows, steps):
    print(f"hullpoint-bench on {context.get('execution_space', '?')}, {context.get('num_cpus', '?')} CPUs, "
          f"concurrency {context.get('concurrency', '?')}")
    for group, what, value in rows:
        text = f"{100 * value:.1f} %" if group in PERCENT else f"{value:.2f}x"
        print(f"  {group:<20} {what:<44} {text}")
    for g, v in sorted(steps.items()):
        flat = max(p for _, p in v) / min(p for _, p in v) if v else 0.0
        sizes = ", ".join(f"{n:.3g}: {p / 1e3:.0f} k/s" for n, p in v)
        print(f"  {'noh_step ' + g:<20} {sizes:<44} max/min {flat:.2f}")


def plot(rows, steps, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "apps", "common"))
    from save_figure import save_figure

    speed = [(f"{g}: {w}", v) for g, w, v in rows if g not in PERCENT + ("MLS full over cached",)]
    triad = [(w, v) for g, w, v in rows if g == "MLS triad fraction"]
    fig, axes = plt.subplots(1, 3, figsize=(17, 6.5), gridspec_kw={"width_ratios": [2.2, 1, 1.3]})
    ax = axes[0]
    if speed:
        ax.barh(range(len(speed)), [v for _, v in speed], color="tab:blue")
        ax.set_yticks(range(len(speed)))
        ax.set_yticklabels([n for n, _ in speed], fontsize=8)
        ax.invert_yaxis()
        ax.set_xscale("log")
        ax.axvline(1.0, color="k", lw=0.8)
        for k, (_, v) in enumerate(speed):
            ax.text(v, k, f" {v:.2f}x", va="center", fontsize=7)
    ax.set_xlabel("speed-up over the baseline (same run)")
    ax.set_title("hullpoint over its baselines")
    ax = axes[1]
    if triad:
        ax.bar(range(len(triad)), [100 * v for _, v in triad], color="tab:orange")
        ax.set_xticks(range(len(triad)))
        ax.set_xticklabels([n for n, _ in triad], rotation=30, ha="right", fontsize=8)
    ax.set_ylabel("bytes_per_second / stream_triad's (%)")
    ax.set_title("MLS kernels: fraction of the triad bandwidth")
    ax = axes[2]
    for g, v in sorted(steps.items()):
        ax.plot([n for n, _ in v], [p for _, p in v], "o-", label=g)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("stress + velocity points")
    ax.set_ylabel("particle-steps per second")
    ax.set_title("noh_step: cost per particle against size")
    if steps:
        ax.legend()
    fig.tight_layout()
    save_figure(fig, out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("json", help="hullpoint-bench --benchmark_out file")
    parser.add_argument("--out", help="figure to write (PNG); none without it")
    args = parser.parse_args()
    context, b = load(args.json)
    rows, steps = ratio_rows(b), noh_steps(b)
    if not rows and not steps:
        sys.exit(f"plot_bench.py: {args.json} holds no pair of hullpoint and baseline benchmarks")
    print_table(context, rows, steps)
    if args.out:
        plot(rows, steps, args.out)


if __name__ == "__main__":
    main()
