#!/usr/bin/python3
"""outline.png of a hullpoint-taylor run: the final particles in the r-z
plane (stress points coloured by equivalent plastic strain, velocity points
grey), the initial rod, and the computed and measured final length and
footprint radius (METHOD.md 8.3).

Run with /usr/bin/python3 (matplotlib, Agg backend); the app calls it as
  plot_outline.py --outline outline.csv --out outline.png --title TITLE
                  --time T --radius R0 --length L0 --final-length L --footprint RF
                  [--measured-length LM] [--measured-footprint RM]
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


def read_outline(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"plot_outline.py: {path} holds no rows")
    for name in ("set", "r", "z", "eps_p"):
        if name not in rows[0]:
            sys.exit(f"plot_outline.py: {path} lacks the column {name}")
    stress = [r for r in rows if r["set"] == "stress"]
    velocity = [r for r in rows if r["set"] == "velocity"]
    return stress, velocity


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--outline", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--title", default="Taylor anvil")
    p.add_argument("--time", type=float, required=True)
    p.add_argument("--radius", type=float, required=True)
    p.add_argument("--length", type=float, required=True)
    p.add_argument("--final-length", type=float, required=True)
    p.add_argument("--footprint", type=float, required=True)
    p.add_argument("--measured-length", type=float)
    p.add_argument("--measured-footprint", type=float)
    a = p.parse_args()

    stress, velocity = read_outline(a.outline)
    fig, ax = plt.subplots(figsize=(6, 9))
    ax.plot([0, a.radius, a.radius, 0], [0, 0, a.length, a.length], "--", color="0.5", lw=1, label="initial rod")
    ax.plot([float(r["r"]) for r in velocity], [float(r["z"]) for r in velocity], ".", ms=2, color="0.6",
            label="velocity points")
    sc = ax.scatter([float(r["r"]) for r in stress], [float(r["z"]) for r in stress],
                    c=[float(r["eps_p"]) for r in stress], s=8, cmap="viridis", label="stress points")
    fig.colorbar(sc, ax=ax, label="equivalent plastic strain")
    ax.axhline(a.final_length, color="tab:blue", lw=1, label=f"computed length {a.final_length:.3f} cm")
    ax.axvline(a.footprint, color="tab:blue", lw=1, ls=":", label=f"computed footprint {a.footprint:.3f} cm")
    if a.measured_length is not None:
        ax.axhline(a.measured_length, color="tab:red", lw=1, label=f"measured length {a.measured_length:g} cm")
    if a.measured_footprint is not None:
        ax.axvline(a.measured_footprint, color="tab:red", lw=1, ls=":",
                   label=f"measured footprint {a.measured_footprint:g} cm")
    ax.set_xlabel("r (cm)")
    ax.set_ylabel("z (cm)")
    ax.set_aspect("equal")
    ax.set_xlim(0, 1.15 * max(a.radius, a.footprint, a.measured_footprint or 0.0, 1e-6) + 0.2)
    ax.set_ylim(-0.05, 1.05 * a.length)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize=7)
    ax.set_title(f"{a.title}, t = {a.time:.1f} $\\mu$s")
    fig.tight_layout()

    save_figure(fig, a.out)


if __name__ == "__main__":
    main()
