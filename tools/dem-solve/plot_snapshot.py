#!/usr/bin/python3
"""Reads a dem2d-snapshot (docs/solver.md) and draws the particles coloured
by their rotation; a shear band shows as a zone of rotated particles.

Usage: /usr/bin/python3 tools/dem-solve/plot_snapshot.py RUN/final.dsnap out.png
(matplotlib from Debian; the pyenv python3 on PATH does not see it).
"""
import argparse
import math
import os
import sys

_REPO_PYTHON = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python")
if os.path.isdir(os.path.join(_REPO_PYTHON, "dem2d")):
    sys.path.insert(0, _REPO_PYTHON)  # the source tree's package; else the installed one
from dem2d.figures import pyplot  # noqa: E402
from dem2d.snapshot import read_snapshot  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("snapshot", help="a .dsnap file, e.g. RUN/final.dsnap")
    ap.add_argument("png", help="the figure to write")
    a = ap.parse_args()
    snap = read_snapshot(a.snapshot)
    plt = pyplot()
    from matplotlib.collections import PolyCollection

    pose = snap["derivative_0"]
    n = len(pose) // 3
    offsets, body = snap["vertex_offsets"], snap["body_vertices"]
    polys, rot = [], []
    for i in range(n):
        x, y, th = pose[i], pose[n + i], pose[2 * n + i]
        c, s = math.cos(th), math.sin(th)
        poly = []
        for k in range(offsets[i], offsets[i + 1]):
            bx, by = body[2 * k], body[2 * k + 1]
            poly.append((x + c * bx - s * by, y + s * bx + c * by))
        polys.append(poly)
        rot.append(th)
    fig, ax = plt.subplots(figsize=(5, 8))
    pc = PolyCollection(polys, array=rot, cmap="coolwarm", edgecolors="k", linewidths=0.1)
    lim = max(0.05, max(abs(r) for r in rot[:-4]) if n > 4 else 0.05)
    pc.set_clim(-lim, lim)
    ax.add_collection(pc)
    ax.autoscale()
    ax.set_aspect("equal")
    fig.colorbar(pc, ax=ax, label="rotation [rad]")
    ax.set_title(f"t = {snap['time'][0]:.4g} s, step {snap['step'][0]}")
    fig.savefig(a.png, dpi=150, bbox_inches="tight")


if __name__ == "__main__":
    main()
