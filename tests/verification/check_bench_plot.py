"""bench/plot_bench.py: the ratios from a crafted file with known rates, its
table and figure from a real hullpoint-bench smoke run, and its refusal of a
file that is not benchmark JSON.

    /usr/bin/python3 check_bench_plot.py HULLPOINT_BENCH PLOT_BENCH_PY WORK_DIR"""

import json
import os
import shutil
import subprocess
import sys


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


def run_plot(script, *args):
    return subprocess.run(["/usr/bin/python3", script, *args], capture_output=True, text=True, timeout=300)


def main():
    bench, script, work = sys.argv[1:4]
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        print("SKIP: /usr/bin/python3 has no matplotlib")
        sys.exit(77)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)

    # Known rates: every ratio is a quotient the table must show.
    def run(name, pps, **extra):
        return {"name": name + "/manual_time", "run_name": name + "/manual_time", "run_type": "iteration",
                "particles_per_second": pps, **extra}
    crafted = {"context": {"execution_space": "OpenMP", "num_cpus": 2, "concurrency": 2}, "benchmarks": [
        run("stream_triad/16777216", 1e9, bytes_per_second=40e9),
        run("interior_hull/2d/threads:1", 100.0), run("interior_hull/2d/threads:all", 190.0, threads=2),
        run("qhull_per_particle/2d", 4.0), run("qhull_delaunay/2d", 8.0),
        run("hull_engine/2d/inverted_hull", 250.0), run("hull_engine/2d/voronoi_clip", 200.0),
        run("mls_gradient/3d", 30.0, bytes_per_second=10e9), run("eigen_mls_gradient/3d", 12.0),
        run("mls_gradient/3d/in_cache", 40.0),
        run("noh_step/rz/10000", 5e5, points=9941.0), run("noh_step/rz/100000", 4e5, points=99905.0)]}
    path = os.path.join(work, "crafted.json")
    with open(path, "w") as f:
        json.dump(crafted, f)
    r = run_plot(script, path)
    if r.returncode != 0:
        fail(f"crafted file: exit {r.returncode}: {r.stderr}")
    for want in ("2d over qhull per particle (1 thread)        25.00x", "2d over qhull Delaunay (1 thread)            12.50x",
                 "2d 2 threads over 1                          1.90x", "gradient 3d over Eigen                       2.50x",
                 "gradient 3d                                  25.0 %", "max/min 1.25",
                 "MLS full over cached gradient 3d (about 1: not bound by memory)   0.75x",
                 "hull engine          2d hull over Voronoi clipping                1.25x",
                 "hull engine share    2d of interior_hull (1 thread)               40.0 %"):
        if want not in r.stdout:
            fail(f"crafted file: the table lacks '{want}':\n{r.stdout}")
    if "divergence" in r.stdout or "Delaunay (1 thread)" not in r.stdout or "3d hull over Voronoi" in r.stdout:
        fail(f"crafted file: rows without both sides, or a missing row:\n{r.stdout}")

    # A real smoke run of every family, JSON out, then the table and the figure.
    out_json = os.path.join(work, "bench.json")
    b = subprocess.run([bench, "--hullpoint_smoke", "--benchmark_min_time=0.001", f"--benchmark_out={out_json}",
                        "--benchmark_out_format=json"], capture_output=True, text=True, timeout=600)
    if b.returncode != 0:
        fail(f"hullpoint-bench exit {b.returncode}: {b.stderr[-2000:]}")
    png = os.path.join(work, "bench.png")
    r = run_plot(script, out_json, "--out", png)
    if r.returncode != 0:
        fail(f"real run: exit {r.returncode}: {r.stderr}")
    for want in ("2d over qhull per particle", "3d over qhull Delaunay", "2d hull over Voronoi clipping",
                 "3d of interior_hull (1 thread)", "gradient 3d over Eigen (Serial)",
                 "divergence 2d", "divergence 3d (about 1: not bound by memory)", "spd_solve 4d over Eigen", "noh_step rz", "noh_step 3d"):
        if want not in r.stdout:
            fail(f"real run: the table lacks '{want}':\n{r.stdout}")
    with open(png, "rb") as f:
        if f.read(8) != b"\x89PNG\r\n\x1a\n":
            fail(f"{png} is not a PNG")
    if [n for n in os.listdir(work) if ".partial." in n]:
        fail(f"a temporary was left in {work}")

    # Not benchmark JSON: a message naming the file, a nonzero exit, no figure.
    bad = os.path.join(work, "bad.json")
    with open(bad, "w") as f:
        f.write("{\"benchmarks\": 3")
    r = run_plot(script, bad, "--out", os.path.join(work, "bad.png"))
    if r.returncode == 0 or "bad.json is not Google Benchmark JSON" not in r.stderr:
        fail(f"a broken file: exit {r.returncode}, stderr {r.stderr!r}")
    if os.path.exists(os.path.join(work, "bad.png")):
        fail("a broken file left a figure")
    print("bench plot: ratios, table, figure and bad input checked")


if __name__ == "__main__":
    main()
