#!/usr/bin/python3
"""Steps and cost per phase of a uniaxial run (issue 20 §1; docs/time-to-solution.md).

    phases.py RUN [RUN ...]

RUN is a dem-solve run directory; with profile.csv (output.profile: true) the
cost per step of every stage is given per phase, else only the steps. Phases,
from the run's own curve (compression taken positive):
  elastic        until the secant modulus σ/ε first falls below 0.95 E₀
                 (E₀ the secant at 10 % of the peak)
  pre-peak       from there to the peak stress
  drop           from the peak until σ first falls below 0.5 σ_peak
  softened tail  the rest, to the stop
"""
import argparse
import os
import sys

_REPO_PYTHON = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python")
if os.path.isdir(os.path.join(_REPO_PYTHON, "dem2d")):
    sys.path.insert(0, _REPO_PYTHON)  # the source tree's package; else the installed one
from dem2d.history import read_history  # noqa: E402
from dem2d.measures import compression_positive, first_index_below, initial_slope_index, peak_index  # noqa: E402

STAGES = ["predict", "broad", "narrow", "bonds", "boundary", "correct", "energy"]


def phase_bounds(h):
    """Row indices where each phase ends (inclusive), in order."""
    eps, sig = compression_positive(h["strain"], h["stress"])
    ip = peak_index(sig)
    peak = sig[ip]
    i10 = initial_slope_index(eps, sig, 0.1)
    if i10 is None:
        raise ValueError("the stress never reaches 10 % of its peak at a positive strain")
    e0 = sig[i10] / eps[i10]
    ie = next((k for k in range(i10, ip + 1) if sig[k] < 0.95 * e0 * eps[k]), ip)
    idrop = first_index_below(sig, ip, 0.5 * peak)
    if idrop is None:
        idrop = len(sig) - 1
    return eps, [("elastic", ie), ("pre-peak", ip), ("drop", idrop), ("softened tail", len(sig) - 1)]


def read_profile(run):
    path = os.path.join(run, "profile.csv")
    if not os.path.isfile(path):
        return None
    p = read_history(path)
    return {int(s): k for k, s in enumerate(p["step"])}, p


def report(run):
    h = read_history(os.path.join(run, "history.csv"))
    eps, bounds = phase_bounds(h)
    prof = read_profile(run)
    print("%s:" % run)
    head = "  %-14s %-22s %8s" % ("phase", "strain", "steps")
    if prof:
        head += " %9s  " % "us/step" + " ".join("%8s" % s for s in STAGES)
    print(head)
    start = 0
    for name, end in bounds:
        s0, s1 = int(h["step"][start]), int(h["step"][end])
        line = "  %-14s %.3e ... %.3e %8d" % (name, eps[start], eps[end], s1 - s0)
        if prof and s1 > s0:
            index, p = prof
            k0, k1 = index.get(s0), index.get(s1)
            if k1 is not None:
                per = [((p[s][k1] - (p[s][k0] if k0 is not None else 0.0)) / (s1 - s0)) * 1e6 for s in STAGES]
                line += " %9.1f  " % sum(per) + " ".join("%8.1f" % v for v in per)
        print(line)
        start = end


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    for run in ap.parse_args().runs:
        report(run)


if __name__ == "__main__":
    main()
