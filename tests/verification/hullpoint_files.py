"""Readers for what hullpoint's apps write, shared by the crash-safety and
determinism checks (tests/verification/check_*.py): the restart format of
core/include/hullpoint/io/restart.hpp, XDMF sidecars and series, HDF5
snapshots (with h5py), summary.json, profile.csv and PNG files. Each
check_* function returns a list of problems (empty: the file is complete
and readable)."""

import csv
import json
import os
import re
import struct
import xml.etree.ElementTree as ET

TEMPORARY = re.compile(r"^\..+\.partial\.([0-9]+)(\.png)?$")
SNAPSHOT_H5 = re.compile(r"^snapshot_[0-9]{8}\.h5$")
SNAPSHOT_XMF = re.compile(r"^snapshot_[0-9]{8}\.xmf$")
RESTART = re.compile(r"^restart_[0-9]{8}\.hprst$")

RESTART_MAGIC = b"HULLPTRS"
RESTART_TRAILER = b"HPRSTEND"
RESTART_ELEMENT = {1: 8, 2: 8, 3: 4}  # type tag -> bytes (float64, int64, uint32)


class Payload:
    def __init__(self, data):
        self.data, self.at = data, 0

    def take(self, n):
        if n > len(self.data) - self.at:
            raise ValueError("payload ends early")
        chunk = self.data[self.at:self.at + n]
        self.at += n
        return chunk

    def get(self, fmt):
        return struct.unpack("<" + fmt, self.take(struct.calcsize("<" + fmt)))[0]

    def string(self):
        return self.take(self.get("I")).decode()


def read_restart(path):
    """The restart file's identity and arrays {name: (type, shape, raw bytes)};
    raises ValueError when the file is not a complete restart file. The
    checksum is the app's to verify (a resumed run reads it)."""
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < 40 or data[:8] != RESTART_MAGIC:
        raise ValueError(f"{len(data)} bytes, no restart header")
    version, order, size = struct.unpack("<IIQ", data[8:24])
    if version != 1 or order != 0x01020304:
        raise ValueError(f"version {version}, byte order {order:#x}")
    if len(data) != 32 + size + 8:
        raise ValueError(f"{len(data)} bytes, the header announces {32 + size + 8}")
    if data[32 + size:] != RESTART_TRAILER:
        raise ValueError("no trailer")
    p = Payload(data[32:32 + size])
    info = {"app": p.string(), "geometry": p.string(), "dim": p.get("i"), "step": p.get("q"), "time": p.get("d")}
    arrays = {}
    for _ in range(p.get("I")):
        name = p.string()
        kind = p.get("B")
        if kind not in RESTART_ELEMENT:
            raise ValueError(f"array {name}: type {kind}")
        shape = [p.get("Q") for _ in range(p.get("I"))]
        count = 1
        for e in shape:
            count *= e
        arrays[name] = (kind, shape, p.take(count * RESTART_ELEMENT[kind]))
    if p.at != size:
        raise ValueError("bytes after the last array")
    info["arrays"] = arrays
    return info


def check_restart(path):
    try:
        read_restart(path)
        return []
    except (ValueError, UnicodeDecodeError, struct.error) as e:
        return [f"{path}: {e}"]


def hdf_items(xmf_path):
    """(file, dataset, dimensions) of every HDF DataItem of an XDMF file;
    raises ET.ParseError on malformed XML."""
    root = ET.parse(xmf_path).getroot()
    if root.tag != "Xdmf":
        raise ET.ParseError(f"root element {root.tag}")
    items = []
    for item in root.iter("DataItem"):
        if item.get("Format") != "HDF":
            continue
        file_name, _, dataset = (item.text or "").strip().partition(":")
        dims = tuple(int(d) for d in item.get("Dimensions", "").split())
        items.append((file_name, dataset, dims))
    return items


def check_xmf(xmf_path, h5_problems):
    """The XDMF file parses and each dataset it names exists in a readable
    HDF5 file with its Dimensions. h5_problems(path) checks an HDF5 file
    (cached by the caller)."""
    try:
        items = hdf_items(xmf_path)
    except ET.ParseError as e:
        return [f"{xmf_path}: not XML: {e}"]
    import h5py

    problems = []
    folder = os.path.dirname(xmf_path)
    by_file = {}
    for file_name, dataset, dims in items:
        by_file.setdefault(file_name, []).append((dataset, dims))
    for file_name, wanted in by_file.items():
        h5 = os.path.join(folder, file_name)
        if not os.path.exists(h5):
            problems.append(f"{xmf_path}: references {file_name}, which does not exist")
            continue
        bad = h5_problems(h5)
        if bad:
            problems += bad
            continue
        with h5py.File(h5, "r") as f:
            for dataset, dims in wanted:
                if dataset not in f:
                    problems.append(f"{xmf_path}: {file_name} lacks {dataset}")
                elif tuple(f[dataset].shape) != dims:
                    problems.append(f"{xmf_path}: {file_name}:{dataset} has shape {f[dataset].shape}, not {dims}")
    if not items:
        problems.append(f"{xmf_path}: references no data")
    return problems


def check_h5(path):
    """Opens with h5py and reads every dataset whole."""
    import h5py

    try:
        with h5py.File(path, "r") as f:
            if f.attrs.get("format") not in (b"hullpoint-snapshot-1", "hullpoint-snapshot-1"):
                return [f"{path}: no hullpoint format attribute"]
            names = []
            f.visit(lambda name: names.append(name) if isinstance(f[name], h5py.Dataset) else None)
            if not names:
                return [f"{path}: no datasets"]
            for name in names:
                f[name][()]
        return []
    except (OSError, KeyError, ValueError) as e:
        return [f"{path}: not readable: {e}"]


def check_summary(path):
    try:
        with open(path) as f:
            s = json.load(f)
    except (OSError, ValueError) as e:
        return [f"{path}: not JSON: {e}"]
    missing = [k for k in ("app", "steps", "t_final", "n_stress_points") if k not in s]
    return [f"{path}: lacks {missing}"] if missing else []


def check_profile(path, rows=None):
    try:
        with open(path, newline="") as f:
            table = list(csv.reader(f))
    except OSError as e:
        return [f"{path}: {e}"]
    if not table or table[0][:2] != ["radius", "density"]:
        return [f"{path}: no header"]
    width = len(table[0])
    body = table[1:]
    if any(len(r) != width for r in body):
        return [f"{path}: a row of the wrong width (truncated?)"]
    try:
        for r in body:
            [float(v) for v in r]
    except ValueError:
        return [f"{path}: a value that is not a number"]
    if rows is not None and len(body) != rows:
        return [f"{path}: {len(body)} rows, expected {rows}"]
    return []


def check_png(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        return [f"{path}: no PNG signature"]
    if len(data) < 20 or data[-12:-4] != b"\x00\x00\x00\x00IEND":
        return [f"{path}: no IEND chunk at the end (truncated)"]
    return []


def temporaries(folder):
    return sorted(n for n in os.listdir(folder) if TEMPORARY.match(n))


def check_rate_parts(plain, parts, fields, same_files):
    """The [output] rate_parts diagnostic, from a run without it (folder
    `plain`) and the same run with it (`parts`): every snapshot of `parts` holds
    `fields` ({point set: names}), finite, one value or one vector per point,
    named in its XDMF; those of `plain` hold none; `same_files` are byte for
    byte alike. Returns (problems, the largest |value| of each field over all
    snapshots)."""
    import h5py
    import numpy

    problems = []
    largest = {name: 0.0 for names in fields.values() for name in names}
    for name in same_files:
        with open(os.path.join(plain, name), "rb") as a, open(os.path.join(parts, name), "rb") as b:
            if a.read() != b.read():
                problems.append(f"{name} differs with rate_parts = true")
    snapshots = sorted(n for n in os.listdir(parts) if SNAPSHOT_H5.match(n))
    if len(snapshots) < 2:
        problems.append(f"expected snapshots in {parts}: {snapshots}")
    for name in snapshots:
        with h5py.File(os.path.join(parts, name), "r") as f:
            for group, names in fields.items():
                g = f[group]
                n, dim = g["x"].shape
                for field in names:
                    shape = (n, dim) if field.startswith("a_") else (n,)
                    if field not in g or g[field].shape != shape or not numpy.isfinite(g[field][...]).all():
                        problems.append(f"{name}: {group}/{field} missing, not of shape {shape} or not finite")
                    else:
                        largest[field] = max(largest[field], float(numpy.abs(g[field][...]).max()))
        with open(os.path.join(parts, name[:-3] + ".xmf")) as x:
            xdmf = x.read()
        problems += [f"{name[:-3]}.xmf does not name {field}" for field in largest if f'Name="{field}"' not in xdmf]
        with h5py.File(os.path.join(plain, name), "r") as f:
            if any(field in f[group] for group, names in fields.items() for field in names):
                problems.append(f"{name} of the run without rate_parts holds them")
    return problems, largest
