#!/usr/bin/python3
"""Reads what noh_output_writer wrote, with h5py and an XML parser, as
ParaView and a post-processing script would:

  check_noh_output.py OUT_DIR PLOT_SCRIPT

- each snapshot_*.h5: root attributes, /stress_points and /velocity_points
  with x (n, dim), scalars (n,), vectors (n, dim), S (n, ncomp), the lattice
  counts and positions of the Noh setup;
- each XDMF sidecar and the series file: well-formed XDMF 2, Polyvertex
  topology, XY / XYZ geometry, every DataItem naming an existing dataset of
  exactly its Dimensions, attribute types matching the ranks, time values;
- the series after a restart from step 0 lists steps 0 and 7 only;
- profile.csv columns and values; profile.png (when matplotlib is there) a
  PNG, and plot_profile.py run directly writes one too.
Exit 77 (skipped) when h5py is missing."""

import csv
import math
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

try:
    import h5py
    import numpy as np
except ImportError:
    print("h5py or numpy missing: skipped")
    sys.exit(77)

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


# geometry dir -> (dim, stress components, component names, stress count, velocity count, spacing)
CASES = {
    "rz": (2, 4, "rr,zz,rz,tt", 51 * 51, 50 * 50, 2.0, "axisymmetric2d"),
    "planar": (2, 3, "xx,yy,xy", 11 * 11, 10 * 10, 10.0, "planar2d"),
    "cartesian": (3, 6, "xx,yy,zz,yz,xz,xy", 6 * 6 * 6, 5 * 5 * 5, 10.0, "cartesian3d"),
}
STRESS_SCALARS = ["rho", "e", "p", "c", "eps_p", "T", "volume", "mass", "flags"]


def text(attr):
    return attr.decode() if isinstance(attr, bytes) else str(attr)


def check_h5(path, case):
    dim, ncomp, names, ns, nv, h, geometry = CASES[case]
    with h5py.File(path, "r") as f:
        check(text(f.attrs["format"]) == "hullpoint-snapshot-1", f"{path}: format attribute")
        check(text(f.attrs["geometry"]) == geometry, f"{path}: geometry attribute")
        check(int(f.attrs["dim"]) == dim, f"{path}: dim attribute")
        s, v = f["stress_points"], f["velocity_points"]
        check(s["x"].shape == (ns, dim), f"{path}: stress x shape {s['x'].shape}")
        check(v["x"].shape == (nv, dim), f"{path}: velocity x shape {v['x'].shape}")
        check(s["u"].shape == (ns, dim) and v["u"].shape == (nv, dim), f"{path}: u shapes")
        for name in STRESS_SCALARS:
            check(s[name].shape == (ns,), f"{path}: stress {name} shape {s[name].shape}")
        check(v["mass"].shape == (nv,) and v["flags"].shape == (nv,), f"{path}: velocity scalar shapes")
        check(s["S"].shape == (ns, ncomp), f"{path}: S shape {s['S'].shape}")
        check(text(s["S"].attrs["components"]) == names, f"{path}: S components")
        check(text(s["rho"].attrs["kind"]) == "scalar" and text(s["S"].attrs["kind"]) == "tensor", f"{path}: kinds")
        check(s["x"].dtype == np.float64, f"{path}: float64 positions")
        # Lattice: stress point (i, k) at (i, k) * h, first axis fastest.
        n1 = round(ns ** (1.0 / dim))
        x = s["x"][()]
        check(x[1, 0] == h and x[n1, 1] == h and x[0, 0] == 0.0, f"{path}: lattice positions")
        check(abs(np.max(x) - (n1 - 1) * h) < 1e-12, f"{path}: extent")
        vx = v["x"][()]
        check(np.allclose(vx[0], 0.5 * h), f"{path}: first velocity point at the cell centre")
        speed = np.linalg.norm(v["u"][()], axis=1)
        check(np.allclose(speed, 1.0), f"{path}: inflow speed 1")
        step = int(f.attrs["step"])
        rho = s["rho"][()]
        if step == 0:
            check(np.all(rho == 1.0), f"{path}: rho0 = 1")
        else:
            check(np.allclose(rho, 1.0 + 1e-3 * np.arange(ns)), f"{path}: the later density")
            check(np.all(s["S"][()][:, ncomp - 1] == float(ncomp)), f"{path}: S row order")
        return float(f.attrs["time"]), step


def check_item(path, folder, item, want_dims, shape=False):
    """An HDF DataItem: the dataset exists with exactly its Dimensions."""
    ref = item.text.strip()
    h5name, dataset = ref.split(":", 1)
    dims = tuple(int(d) for d in item.get("Dimensions").split())
    check(item.get("Format") == "HDF" and item.get("Precision") == "8", f"{path}: {ref} format")
    if want_dims is not None:
        check(dims == want_dims, f"{path}: {ref} dimensions {dims}, expected {want_dims}")
    with h5py.File(os.path.join(folder, h5name), "r") as f:
        check(dataset in f, f"{path}: {ref} exists")
        if dataset in f:
            check(f[dataset].shape == dims, f"{path}: {ref} shape {f[dataset].shape} vs {dims}")
    return dims if shape else ref


def check_xdmf(path, case, expect_grids):
    """Every DataItem resolves to a dataset of its Dimensions; returns the times."""
    dim = CASES[case][0]
    folder = os.path.dirname(path)
    root = ET.parse(path).getroot()
    check(root.tag == "Xdmf" and root.get("Version") == "2.0", f"{path}: Xdmf 2.0 root")
    domain = root.find("Domain")
    top = domain.findall("Grid")
    check(len(top) == 1, f"{path}: one top-level grid")
    times = []
    collections = top[0].findall("Grid") if top[0].get("CollectionType") == "Temporal" else [top[0]]
    for snap in collections:
        check(snap.get("GridType") == "Collection" and snap.get("CollectionType") == "Spatial", f"{path}: spatial collection")
        times.append(float(snap.find("Time").get("Value")))
        sets = snap.findall("Grid")
        check([g.get("Name") for g in sets] == ["stress_points", "velocity_points"], f"{path}: one grid per set")
        for g in sets:
            topo = g.find("Topology")
            n = int(topo.get("NumberOfElements"))
            check(topo.get("TopologyType") == "Polyvertex" and topo.get("NodesPerElement") == "1", f"{path}: Polyvertex")
            geo = g.find("Geometry")
            check(geo.get("GeometryType") == ("XYZ" if dim == 3 else "XY"), f"{path}: geometry type")
            check(float(g.find("Time").get("Value")) == times[-1], f"{path}: grid time")
            check_item(path, folder, geo.find("DataItem"), (n, dim))
            attrs = g.findall("Attribute")
            names = [a.get("Name") for a in attrs]
            for attr in attrs:
                check(attr.get("Center") == "Node", f"{path}: node centred")
                item = attr.find("DataItem")
                name, kind = attr.get("Name"), attr.get("AttributeType")
                if item.get("ItemType") == "HyperSlab":
                    # A tensor component: column c of the (n, ncomp) dataset.
                    sel, data = item.findall("DataItem")
                    start0, start1, stride0, stride1, count0, count1 = (int(v) for v in sel.text.split())
                    ref = check_item(path, folder, data, None)
                    with h5py.File(os.path.join(folder, ref.split(":", 1)[0]), "r") as f:
                        dset = f[ref.split(":", 1)[1]]
                        comps = text(dset.attrs["components"]).split(",")
                        check(dset.shape[0] == n, f"{path}: {name} rows")
                        check((start0, stride0, stride1, count0, count1) == (0, 1, 1, n, 1), f"{path}: {name} selection")
                        check(0 <= start1 < dset.shape[1], f"{path}: {name} column in range")
                        field = ref.rsplit("/", 1)[1]
                        check(name == f"{field}_{comps[start1]}", f"{path}: {name} names column {comps[start1]}")
                    check(item.get("Dimensions") == f"{n} 1", f"{path}: {name} dimensions")
                    check(kind == "Scalar", f"{path}: tensor component {name} is a Scalar")
                else:
                    dims = check_item(path, folder, item, None, shape=True)
                    check(dims[0] == n, f"{path}: {name} has NumberOfElements rows")
                    want = "Scalar" if len(dims) == 1 else "Vector"
                    check(kind == want and (len(dims) == 1 or dims[1] == dim), f"{path}: {name} is {kind} {dims}")
            if g.get("Name") == "stress_points":
                ncomp = CASES[case][1]
                comps = CASES[case][2].split(",")
                check([f"S_{c}" for c in comps] == [nm for nm in names if nm.startswith("S_")], f"{path}: S components")
                check(len(comps) == ncomp, f"{path}: component count")
    check(len(collections) == expect_grids, f"{path}: {len(collections)} snapshots, expected {expect_grids}")
    return times


def check_profile(out, script):
    with open(os.path.join(out, "profile.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    cols = ["radius", "density", "pressure", "energy", "velocity", "density_exact", "pressure_exact",
            "energy_exact", "velocity_exact", "r", "z"]
    check(list(rows[0].keys()) == cols, f"profile.csv columns {list(rows[0].keys())}")
    check(len(rows) == 51 * 51, "profile.csv has one row per stress point")
    for r in rows:
        R = float(r["radius"])
        check(abs(R - math.hypot(float(r["r"]), float(r["z"]))) < 1e-12, "profile.csv radius")
        rs = 0.5 * (5.0 / 3.0 - 1.0) * 60.0  # 20 up to round-off, as the C++ evaluates it
        want = 64.0 if R < rs else (1.0 + 60.0 / R) ** 2
        check(abs(float(r["density"]) - want) <= 1e-12 * want, f"profile.csv density at R = {R}")
        check(r["density"] == r["density_exact"], f"profile.csv density_exact at R = {R}")
        if failures:
            break
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        print("matplotlib missing: profile.png not checked")
        return
    png = os.path.join(out, "profile.png")
    check(os.path.exists(png), "the app's plot_profile wrote profile.png")
    if os.path.exists(png):
        with open(png, "rb") as f:
            check(f.read(8) == b"\x89PNG\r\n\x1a\n", "profile.png is a PNG")
    with tempfile.TemporaryDirectory() as tmp:
        direct = os.path.join(tmp, "direct.png")
        rc = subprocess.call([sys.executable, script, "--profile", os.path.join(out, "profile.csv"), "--out", direct,
                              "--title", "Noh cylindrical", "--k", "2", "--gamma", "1.4", "--rho0", "1", "--u0", "1",
                              "--time", "30"])
        check(rc == 0 and os.path.getsize(direct) > 10000, "plot_profile.py run directly writes a PNG")
        check([n for n in os.listdir(tmp) if n != "direct.png"] == [], "plot_profile.py leaves no temporary")


def main():
    out, script = sys.argv[1], sys.argv[2]
    for case in CASES:
        folder = os.path.join(out, case)
        snaps = sorted(n for n in os.listdir(folder) if n.endswith(".h5"))
        expected = ["snapshot_00000000.h5", "snapshot_00000005.h5"] + (["snapshot_00000007.h5"] if case == "rz" else [])
        check(snaps == expected, f"{case}: snapshot files {snaps}")
        check(not [n for n in os.listdir(folder) if ".partial." in n], f"{case}: no temporary left")
        for name in snaps:
            time, step = check_h5(os.path.join(folder, name), case)
            times = check_xdmf(os.path.join(folder, name[:-3] + ".xmf"), case, 1)
            check(times == [time], f"{case}/{name}: sidecar time {times} vs {time}")
        series = check_xdmf(os.path.join(folder, "snapshot.xmf"), case, 2)
        want = [0.0, 1.5] if case != "rz" else [0.0, 2.5]  # rz: restarted from step 0, then step 7
        check(series == want, f"{case}: series times {series}, expected {want}")
    check_profile(out, script)
    if failures:
        print(f"{len(failures)} checks failed")
        sys.exit(1)
    print("all snapshot, XDMF and profile checks passed")


if __name__ == "__main__":
    main()
