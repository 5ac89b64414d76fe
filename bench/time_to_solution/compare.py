#!/usr/bin/python3
"""Error of a fast run against a slow reference of the same specimen and seed (issue 20 §3).

    compare.py REFERENCE_RUN RUN [RUN ...] [--csv] [--tension]

For each RUN (a dem-solve run directory) prints, against REFERENCE_RUN:
  peak_rel_error        (σ_peak − σ_peak,ref) / σ_peak,ref
  strain_at_peak_rel    (ε_peak − ε_peak,ref) / ε_peak,ref
  curve_rel_l2          ‖σ − σ_ref‖₂ / ‖σ_ref‖₂ on the reference's strains up to the end of the
                        shorter run (pre_peak_rel_l2 and post_peak_rel_l2: before / after the
                        reference's peak)
  dissipated_rel        bond dissipation at the reference's final strain (or the run's last
                        row if it stopped earlier), relative
  broken_a/m/i          eliminated interfaces per class (a/m/i) at the end, run and reference
  crack_jaccard         |B ∩ B_ref| / |B ∪ B_ref| of the sets of eliminated interfaces (same
                        specimen: same bond indices); 1 = the same cracks
  softening_08, _ref    strain from the peak to 0.8 σ_peak over the peak strain, run and
                        reference (the measure of REPORT.md's "softening less pronounced")
  dw_max_diff           (--tension) max |σ/σ_peak,ref − σ_ref/σ_peak,ref| at equal Δw
                        (dw_rows: top and bottom rows, the paper's §5 definition) after the peak
Compression is taken positive. Every measure is computed from history.csv and final.dsnap.

    compare.py --ensemble REFERENCE_STUDY STUDY

compares two runs/ folders of the same study (e.g. micro_compression of the studies Makefile, one
run/ per seed): the mean curve ⟨sim*i⟩ of each (the seeds' curves averaged on common strains, up
to the shortest run's end, as studies/scripts/report.py draws it), its peak and strain at the peak,
the relative L2 of the mean curves, and the mean of the seeds' own peaks.
"""
import argparse
import math
import os
import sys

_REPO_PYTHON = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python")
if os.path.isdir(os.path.join(_REPO_PYTHON, "dem2d")):
    sys.path.insert(0, _REPO_PYTHON)  # the source tree's package; else the installed one
from dem2d.cracks import detached_bonds  # noqa: E402
from dem2d.curves import interpolate, monotone_in_x  # noqa: E402
from dem2d.ensemble import mean_curve as ensemble_mean_curve  # noqa: E402
from dem2d.history import read_history  # noqa: E402
from dem2d.measures import compression_positive, peak_index, relative_l2_on_points, softening_ratio  # noqa: E402
from dem2d.snapshot import read_snapshot  # noqa: E402


def curve(run):
    """(history, strain, stress) of a run directory, compression taken positive."""
    h = read_history(os.path.join(run, "history.csv"))
    eps, sig = compression_positive(h["strain"], h["stress"])
    return h, eps, sig


def broken(run):
    """(detached bond indices, their count per class a/m/i) of the run's final state."""
    return detached_bonds(read_snapshot(os.path.join(run, "final.dsnap"), verify_checksum=False))


def dw_curve(h, sig_peak):
    i = peak_index(h["stress"])
    return h["dw_rows"][i:], [s / sig_peak for s in h["stress"][i:]]


def compare(ref, run, tension):
    hr, er, sr = curve(ref)
    h, e, s = curve(run)
    ir, i = peak_index(sr), peak_index(s)
    end = min(er[-1], e[-1])
    out = {
        "peak_rel_error": (s[i] - sr[ir]) / sr[ir],
        "strain_at_peak_rel": (e[i] - er[ir]) / er[ir],
        "curve_rel_l2": relative_l2_on_points(er, sr, e, s, 0.0, end),
        "pre_peak_rel_l2": relative_l2_on_points(er, sr, e, s, 0.0, min(er[ir], end)),
        "post_peak_rel_l2": relative_l2_on_points(er, sr, e, s, er[ir], end),
    }
    dr = interpolate(*monotone_in_x(er, hr["bond_dissipated"]), [end])[0]
    d = interpolate(*monotone_in_x(e, h["bond_dissipated"]), [end])[0]
    out["dissipated_rel"] = (d - dr) / dr if dr else float("nan")
    out["softening_08"], out["softening_08_ref"] = softening_ratio(e, s, i), softening_ratio(er, sr, ir)
    b, census = broken(run)
    br, census_r = broken(ref)
    for name, c, cr in zip("ami", census, census_r):
        out["broken_" + name] = "%d/%d" % (c, cr)
    union = len(b | br)
    out["crack_jaccard"] = len(b & br) / union if union else 1.0
    if tension and "dw_rows" in h:
        peak_ref = hr["stress"][peak_index(hr["stress"])]
        xr, yr = dw_curve(hr, peak_ref)
        x, y = dw_curve(h, peak_ref)
        xs, ys = monotone_in_x(x, y)
        hi = min(max(xr), max(x))
        diffs = [abs(c - b) for a, b, c in zip(xr, yr, interpolate(xs, ys, xr)) if a <= hi and not math.isnan(c)]
        out["dw_max_diff"] = max(diffs) if diffs else float("nan")
    return out


def mean_curve(study_runs):
    """⟨sim*i⟩ of the run folders (each holding run/history.csv) on 200 common strains."""
    curves = [curve(os.path.join(d, "run"))[1:] for d in study_runs]
    grid, mean, _, _ = ensemble_mean_curve(curves, 200)
    peaks = [max(s) for _, s in curves]
    return grid, mean, peaks


def compare_ensembles(ref_dir, dir_):
    def done(d, n):  # a finished run (a running one has a history but no final state)
        return os.path.isfile(os.path.join(d, n, "run", "final.dsnap"))
    names = sorted(n for n in os.listdir(ref_dir) if done(ref_dir, n) and done(dir_, n))
    if not names:
        sys.exit("compare.py --ensemble: no finished run of the same name in %s and %s" % (ref_dir, dir_))
    gr, mr, pr = mean_curve([os.path.join(ref_dir, n) for n in names])
    g, m, p = mean_curve([os.path.join(dir_, n) for n in names])
    ir, i = peak_index(mr), peak_index(m)
    out = {"seeds": " ".join(names), "mean_curve_peak_rel": (m[i] - mr[ir]) / mr[ir],
           "mean_curve_strain_at_peak_rel": (g[i] - gr[ir]) / gr[ir],
           "mean_curve_rel_l2": relative_l2_on_points(gr, mr, g, m, 0.0, min(gr[-1], g[-1])),
           "mean_of_peaks_rel": (sum(p) / len(p) - sum(pr) / len(pr)) / (sum(pr) / len(pr)),
           "reference_mean_curve_peak_MPa": mr[ir] / 1e6, "mean_curve_peak_MPa": m[i] / 1e6}
    print("  ".join("%s %s" % (k, ("%.4g" % v) if isinstance(v, float) else v) for k, v in out.items()))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ensemble", nargs=2, metavar=("REFERENCE_STUDY", "STUDY"),
                    help="compare the mean curves of two runs/ folders instead")
    ap.add_argument("reference", nargs="?")
    ap.add_argument("runs", nargs="*")
    ap.add_argument("--tension", action="store_true", help="also the σ–Δw difference after the peak")
    ap.add_argument("--csv", action="store_true", help="one CSV line per run (name, then the measures)")
    a = ap.parse_args()
    if a.ensemble:
        if a.reference or a.runs:
            ap.error("--ensemble takes two folders and no runs")
        compare_ensembles(*a.ensemble)
        return
    if not a.reference or not a.runs:
        ap.error("a reference run and at least one run are needed")
    for run in a.runs:
        m = compare(a.reference, run, a.tension)
        if a.csv:
            print(",".join([os.path.basename(run.rstrip("/"))] + [str(v) for v in m.values()]))
        else:
            print(os.path.basename(run.rstrip("/")) + ": " + "  ".join(
                "%s %s" % (k, ("%.4g" % v) if isinstance(v, float) else v) for k, v in m.items()))


if __name__ == "__main__":
    main()
