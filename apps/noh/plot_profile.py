#!/usr/bin/python3
"""profile.png of a hullpoint-noh run: the computed stress-point values over
the exact Noh solution (METHOD.md 8.2, E1-E3), density, pressure, specific
internal energy and radial velocity against the radius.

Run with /usr/bin/python3 (matplotlib, Agg backend); the app calls it as
  plot_profile.py --profile profile.csv --out profile.png --title TITLE
                  --k K --gamma G --rho0 R --u0 U --time T
The PNG is written under a temporary name and renamed into place."""

import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from save_figure import save_figure  # noqa: E402


def exact(k, gamma, rho0, u0, t, radius):
    """(density, pressure, energy, velocity) at one radius; a point on the
    shock counts as pre-shock, as in noh_exact.hpp."""
    rs = 0.5 * (gamma - 1.0) * u0 * t
    if radius < rs:
        rho = rho0 * ((gamma + 1.0) / (gamma - 1.0)) ** k
        e = 0.5 * u0 * u0
        return rho, (gamma - 1.0) * rho * e, e, 0.0
    rho = rho0 if t == 0.0 else rho0 * (1.0 + u0 * t / radius) ** (k - 1)
    return rho, 0.0, 0.0, -u0


def read_profile(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"plot_profile.py: {path} holds no rows")
    need = ("radius", "density", "pressure", "energy", "velocity")
    for name in need:
        if name not in rows[0]:
            sys.exit(f"plot_profile.py: {path} lacks the column {name}")
    return {name: [float(r[name]) for r in rows] for name in need}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--profile", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--title", default="Noh")
    p.add_argument("--k", type=int, required=True)
    p.add_argument("--gamma", type=float, required=True)
    p.add_argument("--rho0", type=float, required=True)
    p.add_argument("--u0", type=float, required=True)
    p.add_argument("--time", type=float, required=True)
    a = p.parse_args()

    prof = read_profile(a.profile)
    r_max = max(prof["radius"]) if prof["radius"] else 1.0
    rs = 0.5 * (a.gamma - 1.0) * a.u0 * a.time
    # A fine grid with the shock as a vertical jump.
    grid = sorted({r_max * i / 2000.0 for i in range(1, 2001)} | {rs * (1 - 1e-9), rs})
    curves = [exact(a.k, a.gamma, a.rho0, a.u0, a.time, r) for r in grid]

    panels = [
        ("density", "density (g/cm$^3$)"),
        ("pressure", "pressure (Mbar)"),
        ("energy", "specific internal energy (cm$^2$/$\\mu$s$^2$)"),
        ("velocity", "radial velocity (cm/$\\mu$s)"),
    ]
    fig, axes = plt.subplots(2, 2, figsize=(11, 8), sharex=True)
    for idx, (ax, (name, label)) in enumerate(zip(axes.flat, panels)):
        ax.plot(prof["radius"], prof[name], ".", ms=2, color="tab:blue", alpha=0.5, label="computed (stress points)")
        ax.plot(grid, [c[idx] for c in curves], "-", lw=1.2, color="black", label="exact")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("radius R (cm)")
    axes[0][0].legend(loc="best", fontsize=8)
    fig.suptitle(f"{a.title}, t = {a.time:g} $\\mu$s (exact shock at R = {rs:g} cm)")
    fig.tight_layout()

    save_figure(fig, a.out)


if __name__ == "__main__":
    main()
