#!/usr/bin/python3
"""The fluctuating kinetic share q of a run, from its snapshots (docs/time-to-solution.md).

    kinetic_share.py RUN [RUN ...]

q = KE_f / (E_bond + E_contact) as dem-solve's controller and quasi-static check compute it
(libdem/scene/load_rate_controller.cpp): the kinetic energy, rotations included, less that of
the mass-weighted best affine fit of the particles' velocities, over the elastic energy stored
(the history row of the snapshot's step). For runs made without the controller, whose
history.csv has no kinetic_share column. Prints the largest q before and after the peak stress
and the median and 90th percentile before it. Needs numpy (Debian's python3-numpy).

    kinetic_share.py --rows RUN [RUN ...]

reads instead the kinetic_share column that runs with the rate controller write at every history
row, and prints its largest value at rows where the stress reaches a new running peak (after the
first 1 ms); and, for every run, the most negative contact "elastic" energy over the largest
prescribed work (the net work the contacts did, docs/time-to-solution.md §2).
"""
import argparse
import glob
import os
import sys

import numpy as np

_REPO_PYTHON = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python")
if os.path.isdir(os.path.join(_REPO_PYTHON, "dem2d")):
    sys.path.insert(0, _REPO_PYTHON)  # the source tree's package; else the installed one
from dem2d.history import read_history  # noqa: E402
from dem2d.kinetic import fluctuating_kinetic_share  # noqa: E402
from dem2d.measures import peak_index  # noqa: E402
from dem2d.snapshot import read_snapshot  # noqa: E402


def report(run):
    h = read_history(os.path.join(run, "history.csv"))
    row_of = {int(s): k for k, s in enumerate(h["step"])}
    peak_step = h["step"][peak_index([abs(s) for s in h["stress"]])]
    pre, post = [], []
    for f in sorted(glob.glob(os.path.join(run, "snapshots", "step_*.dsnap"))):
        step = int(os.path.basename(f)[5:15])
        k = row_of.get(step)
        if k is None or step == 0:
            continue
        stored = h["bond_elastic"][k] + h["contact_elastic"][k]
        if stored <= 0:
            continue
        q = fluctuating_kinetic_share(read_snapshot(f, verify_checksum=False), stored)
        (pre if step <= peak_step else post).append((q, step, abs(h["strain"][k])))
    line = "%s: %d snapshots" % (run, len(pre) + len(post))
    if pre:
        q, step, eps = max(pre)
        qs = [p[0] for p in pre]
        line += "; before the peak max %.3g (step %d, strain %.3e), median %.3g, 90 %% %.3g" % (
            q, step, eps, np.median(qs), np.percentile(qs, 90))
    if post:
        q, step, eps = max(post)
        line += "; after it max %.3g (step %d, strain %.3e)" % (q, step, eps)
    print(line)


def report_rows(run):
    h = read_history(os.path.join(run, "history.csv"))
    line = "%s:" % run
    if "kinetic_share" in h:
        peak, best, at = 0.0, 0.0, None
        for k, s in enumerate(abs(x) for x in h["stress"]):
            new = s >= peak
            peak = max(peak, s)
            if h["time"][k] > 1e-3 and new and h["kinetic_share"][k] > best:
                best, at = h["kinetic_share"][k], int(h["step"][k])
        line += " max q at rows of a new running peak %.3g (step %s);" % (best, at)
    work = max(abs(w) for w in h["prescribed_work"]) or float("nan")
    line += " min contact elastic energy / work %.3f" % (min(h["contact_elastic"]) / work)
    print(line)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rows", action="store_true", help="from the history rows (see above), not the snapshots")
    ap.add_argument("runs", nargs="+")
    a = ap.parse_args()
    for run in a.runs:
        (report_rows if a.rows else report)(run)


if __name__ == "__main__":
    main()
