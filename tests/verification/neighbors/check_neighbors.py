#!/usr/bin/env python3
"""Runs hullpoint-neighbors on small lattices and on bad inputs.

    check_neighbors.py EXECUTABLE CASE

Lattice cases check the exact neighbor sets of interior points (METHOD 2.10,
T-N2 and T-N3): collocated square lattice, 8 (4 vertices + 4 on-edge);
staggered square lattice, the 4 diagonal points; body-centred cubic, 8;
collocated cubic, 26. Bad-input cases check exit code 2, a message naming
the file and line/column or the option, and that no output is written (an
existing output file keeps its content). Standard library only.
"""

import itertools
import os
import subprocess
import sys
import tempfile


def write_csv(path, header, rows):
    with open(path, "w") as f:
        f.write(header + "\n")
        for r in rows:
            f.write(",".join(repr(v) if isinstance(v, float) else str(v) for v in r) + "\n")


def lattice(m, dim, shift=0.0):
    """Points shift + (i, j[, k]), i, j, k in 0..m-1, x fastest."""
    return [tuple(float(c) + shift for c in reversed(p)) for p in itertools.product(range(m), repeat=dim)]


def index_of(points):
    return {p: k for k, p in enumerate(points)}


def run(exe, args, cwd):
    return subprocess.run([exe] + args, cwd=cwd, capture_output=True, text=True, timeout=120)


def read_pairs(path):
    with open(path) as f:
        lines = f.read().splitlines()
    assert lines[0] == "i,j", f"header {lines[0]!r}"
    pairs = [tuple(int(v) for v in line.split(",")) for line in lines[1:]]
    assert pairs == sorted(pairs), "pairs not sorted by i then j"
    assert len(set(pairs)) == len(pairs), "repeated pair"
    rows = {}
    for i, j in pairs:
        rows.setdefault(i, set()).add(j)
    return rows


def summary_fields(stdout):
    lines = stdout.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("hullpoint-neighbors: "), f"summary {stdout!r}"
    return dict(field.split("=", 1) for field in lines[0].split()[1:])


def check_ok(result):
    if result.returncode != 0:
        sys.exit(f"exit code {result.returncode}\nstdout: {result.stdout}\nstderr: {result.stderr}")
    return summary_fields(result.stdout)


def interior(p, lo, hi):
    return all(lo < c < hi for c in p)


def expect_rows(rows, targets, sources, lo, hi, neighbors_of, what):
    """Every target strictly inside (lo, hi)^d has exactly neighbors_of(p)."""
    sidx = index_of(sources)
    checked = 0
    for i, p in enumerate(targets):
        if not interior(p, lo, hi):
            continue
        want = {sidx[q] for q in neighbors_of(p)}
        got = rows.get(i, set())
        if got != want:
            sys.exit(f"{what}: point {i} at {p}: neighbors {sorted(got)}, expected {sorted(want)}")
        checked += 1
    assert checked > 0
    print(f"{what}: {checked} interior points with the expected neighbors")


def offsets(dim, values):
    return [d for d in itertools.product(values, repeat=dim) if any(d)]


def add(p, d):
    return tuple(a + b for a, b in zip(p, d))


def case_collocated_square(exe, tmp):
    m = 10
    pts = lattice(m, 2)
    write_csv(os.path.join(tmp, "square.csv"), "x,y", pts)
    for scaling in ("anisotropic", "isotropic"):
        s = check_ok(run(exe, ["--input", "square.csv", "--output", "out.csv", "--scaling", scaling], tmp))
        assert s["points"] == str(m * m) and s["mode"] == "collocated" and s["dim"] == "2", s
        assert s["radius"] == "2.1" and s["radius_source"] == "default", s
        assert s["neighbors_max"] == "8", s
        assert int(s["status_ok"]) == (m - 2) ** 2, s  # the outer layer is flagged surface
        rows = read_pairs(os.path.join(tmp, "out.csv"))
        expect_rows(rows, pts, pts, 0, m - 1, lambda p: [add(p, d) for d in offsets(2, (-1, 0, 1))],
                    f"collocated square ({scaling})")
    # Same result scaled by 1e-3 with an explicit radius, and --quiet prints nothing.
    write_csv(os.path.join(tmp, "small.csv"), "x,y", [(1e-3 * x, 1e-3 * y) for x, y in pts])
    r = run(exe, ["--input", "small.csv", "--output", "small_out.csv", "--radius", "2.1e-3", "--quiet"], tmp)
    assert r.returncode == 0 and r.stdout == "", (r.returncode, r.stdout, r.stderr)
    assert read_pairs(os.path.join(tmp, "small_out.csv")) == rows


def case_staggered_square(exe, tmp):
    m = 9
    corners = lattice(m + 1, 2)
    centres = lattice(m, 2, 0.5)
    write_csv(os.path.join(tmp, "corners.csv"), "x,y", corners)
    write_csv(os.path.join(tmp, "centres.csv"), "x,y", centres)
    diagonals = [(-0.5, -0.5), (0.5, -0.5), (-0.5, 0.5), (0.5, 0.5)]
    s = check_ok(run(exe, ["--input", "corners.csv", "--sources", "centres.csv", "--output", "c.csv"], tmp))
    assert s["mode"] == "dual" and s["points"] == str((m + 1) ** 2) and s["sources"] == str(m * m), s
    expect_rows(read_pairs(os.path.join(tmp, "c.csv")), corners, centres, 0, m,
                lambda p: [add(p, d) for d in diagonals], "staggered square, corner points")
    s = check_ok(run(exe, ["--input", "centres.csv", "--sources", "corners.csv", "--output", "v.csv"], tmp))
    expect_rows(read_pairs(os.path.join(tmp, "v.csv")), centres, corners, 0.5, m - 0.5,
                lambda p: [add(p, d) for d in diagonals], "staggered square, centre points")


def case_body_centred_cubic(exe, tmp):
    m = 5
    corners = lattice(m + 1, 3)
    centres = lattice(m, 3, 0.5)
    write_csv(os.path.join(tmp, "corners.csv"), "x,y,z", corners)
    write_csv(os.path.join(tmp, "centres.csv"), "x,y,z", centres)
    s = check_ok(run(exe, ["--input", "centres.csv", "--sources", "corners.csv", "--output", "v.csv"], tmp))
    assert s["dim"] == "3", s
    expect_rows(read_pairs(os.path.join(tmp, "v.csv")), centres, corners, 0.5, m - 0.5,
                lambda p: [add(p, d) for d in itertools.product((-0.5, 0.5), repeat=3)], "body-centred cubic")


def case_collocated_cubic(exe, tmp):
    m = 5
    pts = lattice(m, 3)
    write_csv(os.path.join(tmp, "cube.csv"), "z,y,x", [tuple(reversed(p)) for p in pts])  # any column order
    check_ok(run(exe, ["--input", "cube.csv", "--output", "out.csv"], tmp))
    expect_rows(read_pairs(os.path.join(tmp, "out.csv")), pts, pts, 0, m - 1,
                lambda p: [add(p, d) for d in offsets(3, (-1, 0, 1))], "collocated cubic")


def case_boundary_columns(exe, tmp):
    # Boundary flags and outward normals on the outer layer are accepted; the
    # interior points keep their 8 neighbors.
    m = 8
    pts = lattice(m, 2)
    rows = []
    for x, y in pts:
        nx = -1.0 if x == 0 else 1.0 if x == m - 1 else 0.0
        ny = -1.0 if y == 0 else 1.0 if y == m - 1 else 0.0
        rows.append((x, y, int(nx != 0 or ny != 0), nx, ny))
    write_csv(os.path.join(tmp, "b.csv"), "x,y,boundary,nx,ny", rows)
    check_ok(run(exe, ["--input", "b.csv", "--output", "out.csv", "--blend", "0.5"], tmp))
    expect_rows(read_pairs(os.path.join(tmp, "out.csv")), pts, pts, 0, m - 1,
                lambda p: [add(p, d) for d in offsets(2, (-1, 0, 1))], "collocated square with boundary columns")
    centres = lattice(m - 1, 2, 0.5)
    write_csv(os.path.join(tmp, "centres.csv"), "x,y", centres)
    check_ok(run(exe, ["--input", "b.csv", "--sources", "centres.csv", "--output", "dual.csv"], tmp))
    diagonals = [(-0.5, -0.5), (0.5, -0.5), (-0.5, 0.5), (0.5, 0.5)]
    expect_rows(read_pairs(os.path.join(tmp, "dual.csv")), pts, centres, 0, m - 1,
                lambda p: [add(p, d) for d in diagonals], "staggered square with boundary columns")


# name: (files {name: text}, arguments, message fragments on stderr)
BAD_INPUTS = {
    "malformed_number": ({"p.csv": "x,y\n0,0\n1,abc\n"}, ["--input", "p.csv"],
                         ["p.csv, line 3, column 2 (y)", "\"abc\" is not a number"]),
    "wrong_column_count": ({"p.csv": "x,y\n0,0\n1,2,3\n"}, ["--input", "p.csv"], ["p.csv, line 3", "3 fields, expected 2"]),
    "unknown_column": ({"p.csv": "x,y,w\n0,0,0\n"}, ["--input", "p.csv"], ["p.csv, line 1, column 3 (w)", "unknown column"]),
    "nan": ({"p.csv": "x,y\n0,0\n1,nan\n"}, ["--input", "p.csv"], ["p.csv, line 3, column 2 (y)", "not a finite number"]),
    "inf": ({"p.csv": "x,y\n0,0\ninf,1\n"}, ["--input", "p.csv"], ["p.csv, line 3, column 1 (x)", "not a finite number"]),
    "empty_file": ({"p.csv": ""}, ["--input", "p.csv"], ["p.csv: empty file"]),
    "no_data_rows": ({"p.csv": "x,y\n"}, ["--input", "p.csv"], ["p.csv: no data rows"]),
    "bad_sources": ({"p.csv": "x,y\n0,0\n1,1\n", "s.csv": "x,y\n0,0\n1\n"}, ["--input", "p.csv", "--sources", "s.csv"],
                    ["s.csv, line 3", "1 fields, expected 2"]),
    "dimension_mismatch": ({"p.csv": "x,y\n0,0\n1,1\n", "s.csv": "x,y,z\n0,0,0\n"},
                           ["--input", "p.csv", "--sources", "s.csv"],
                           ["dimension mismatch", "--input p.csv has 2-D", "--sources s.csv has 3-D"]),
    "radius_zero": ({"p.csv": "x,y\n0,0\n1,1\n"}, ["--input", "p.csv", "--radius", "0"], ["--radius must be positive"]),
    "radius_negative": ({"p.csv": "x,y\n0,0\n1,1\n"}, ["--input", "p.csv", "--radius=-2"], ["--radius must be positive"]),
    "radius_not_a_number": ({"p.csv": "x,y\n0,0\n1,1\n"}, ["--input", "p.csv", "--radius", "wide"], ["--radius"]),
    "blend_above_one": ({"p.csv": "x,y\n0,0\n1,1\n"}, ["--input", "p.csv", "--blend", "1.5"], ["--blend must lie in [0, 1]"]),
    "blend_negative": ({"p.csv": "x,y\n0,0\n1,1\n"}, ["--input", "p.csv", "--blend=-0.1"], ["--blend must lie in [0, 1]"]),
    "unknown_scaling": ({"p.csv": "x,y\n0,0\n1,1\n"}, ["--input", "p.csv", "--scaling", "full"], ["--scaling", "full"]),
    "unknown_option": ({"p.csv": "x,y\n0,0\n1,1\n"}, ["--input", "p.csv", "--colour", "red"], ["--colour"]),
    "missing_input": ({}, [], ["--input is required"]),
    "unreadable_input": ({}, ["--input", "absent.csv"], ["cannot open absent.csv", "No such file"]),
    "input_is_folder": ({}, ["--input", "."], ["cannot read .", "directory"]),
    "coincident_points": ({"p.csv": "x,y\n1,1\n1,1\n1,1\n"}, ["--input", "p.csv"], ["--input p.csv", "pass --radius"]),
}


def case_bad_input(exe, tmp, name):
    files, args, fragments = BAD_INPUTS[name]
    for file, text in files.items():
        with open(os.path.join(tmp, file), "w") as f:
            f.write(text)
    for existing in (False, True):
        out = os.path.join(tmp, "out.csv")
        if existing:
            with open(out, "w") as f:
                f.write("i,j\nkeep me\n")
        r = run(exe, args + ["--output", "out.csv"], tmp)
        if r.returncode != 2:
            sys.exit(f"{name}: exit code {r.returncode}, expected 2\nstdout: {r.stdout}\nstderr: {r.stderr}")
        for fragment in fragments:
            if fragment not in r.stderr:
                sys.exit(f"{name}: stderr lacks {fragment!r}:\n{r.stderr}")
        if r.stdout:
            sys.exit(f"{name}: unexpected stdout {r.stdout!r}")
        if existing:
            with open(out) as f:
                assert f.read() == "i,j\nkeep me\n", f"{name}: existing output changed"
            os.remove(out)
        leftovers = [f for f in os.listdir(tmp) if f not in files]
        if leftovers:
            sys.exit(f"{name}: files left behind: {leftovers}")
    print(f"{name}: exit 2, {r.stderr.strip().splitlines()[0]}")


def case_missing_output(exe, tmp):
    with open(os.path.join(tmp, "p.csv"), "w") as f:
        f.write("x,y\n0,0\n1,1\n")
    for args, fragment in ((["--input", "p.csv"], "--output is required"),
                           (["--input", "p.csv", "--output", "no/such/folder/out.csv"], "does not exist"),
                           (["--input", "p.csv", "--output", "."], "is a directory")):
        r = run(exe, args, tmp)
        assert r.returncode == 2 and fragment in r.stderr, (args, r.returncode, r.stderr)
    assert os.listdir(tmp) == ["p.csv"], os.listdir(tmp)
    print("missing_output: exit 2")


def case_stale_temporaries(exe, tmp):
    # A temporary of a writer that is gone is removed; one of a live process stays.
    with open(os.path.join(tmp, "p.csv"), "w") as f:
        f.write("x,y\n0,0\n1,0\n0,1\n1,1\n")
    gone = subprocess.Popen(["true"])
    gone.wait()
    dead, live = f".out.csv.partial.{gone.pid}", f".out.csv.partial.{os.getpid()}"
    for name in (dead, live):
        with open(os.path.join(tmp, name), "w") as f:
            f.write("i,j\n0,")
    check_ok(run(exe, ["--input", "p.csv", "--output", "out.csv"], tmp))
    left = sorted(os.listdir(tmp))
    assert left == sorted(["p.csv", "out.csv", live]), left
    print("stale_temporaries: removed " + dead)


CASES = {
    "collocated_square": case_collocated_square,
    "staggered_square": case_staggered_square,
    "body_centred_cubic": case_body_centred_cubic,
    "collocated_cubic": case_collocated_cubic,
    "boundary_columns": case_boundary_columns,
    "missing_output": case_missing_output,
    "stale_temporaries": case_stale_temporaries,
}


def main():
    exe, case = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory(prefix="hullpoint-neighbors-") as tmp:
        if case in CASES:
            CASES[case](exe, tmp)
        elif case.startswith("bad_input."):
            case_bad_input(exe, tmp, case[len("bad_input."):])
        elif case == "list":
            print(";".join(list(CASES) + ["bad_input." + k for k in BAD_INPUTS]))
        else:
            sys.exit(f"unknown case {case}")


if __name__ == "__main__":
    main()
