#!/usr/bin/python3
"""Figures and the statements table of each study, and REPORT.md.

    report.py study OUT/<study>/study.json          -> OUT/<study>/report.md, OUT/<study>/figures/*.png
    report.py assemble OUT REPORT.md <study report.md>... [--figures DIR]
    report.py check OUT/<study>/results.json SUBSTRING...   (CI: those statements must agree)

The curves, measures and statistics come from the dem2d package (python/dem2d, docs/python.md).

Every number in a table is measured on the runs; a statement whose check does
not pass is reported as "no" with its number (nothing is tuned to pass).
The checks and their thresholds are the paper's statements (model notes,
issues 5, 8, 11); where the paper gives no number the table says "paper: —".
"""
import argparse
import glob
import json
import math
import os
import shutil
import sys

_REPO_PYTHON = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python")
if os.path.isdir(os.path.join(_REPO_PYTHON, "dem2d")):
    sys.path.insert(0, _REPO_PYTHON)  # the source tree's package; else the installed one
from dem2d import ensemble, figures, measures, vtp  # noqa: E402
from dem2d.curves import interpolate, monotone_in_x  # noqa: E402
from dem2d.reference import hordijk, hordijk_critical_opening  # noqa: E402
from dem2d.statistics import coefficient_of_variation, cv_interval  # noqa: E402
from dem2d.study_run import Run  # noqa: E402
from dem2d.summary import flatten, read_micro_summary  # noqa: E402
from dem2d.cracks import crack_band  # noqa: E402

plt = figures.pyplot()


def fmt(v, spec="%.3g"):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "—"
    return spec % v


def yes(ok):
    return "n/a" if ok is None else ("yes" if ok else "**no**")


def draw_crack_map(ax, run, title, stage=None):
    """Particles coloured by phase (aggregate dark), opened links black (paper Figs. 8, 10b, 12b)."""
    pf = run.vtk_file("particles", stage)
    if pf is None:
        ax.set_title(title + " (no snapshot)")
        return
    c = run.opened_links(stage)
    figures.draw_crack_map(ax, vtp.read_polydata(pf), c["segments"] if c else None, title)


def run_crack_band(run):
    """(opened links, height of the band holding 90 % of them / specimen height) of a run."""
    c = run.opened_links()
    return crack_band(c["segments"] if c else None, run.height)


def save(fig, folder, name):
    figures.save_png(fig, os.path.join(folder, name), dpi=110, bbox_inches="tight")
    return os.path.join("figures", name)


def curve_figure(folder, name, runs, x_of, y_of, xlabel, ylabel, title, extra=None):
    figures.curves_figure(os.path.join(folder, name), [(x_of(r), y_of(r), r.label) for r in runs], xlabel, ylabel,
                          title, extra)
    return os.path.join("figures", name)


def mpa(r):
    return [s / 1e6 for s in r.stress]


def run_table(runs, cols):
    head = "| run | " + " | ".join(c[0] for c in cols) + " |"
    lines = [head, "|" + "---|" * (len(cols) + 1)]
    for r in runs:
        lines.append("| %s | %s |" % (r.label, " | ".join(c[1](r) for c in cols)))
    return lines


RESULTS = []  # every statement of the study: written to results.json for the CI checks


def statements_table(rows):
    RESULTS.extend({"statement": st, "paper": paper, "measured": ours, "agrees": ok} for st, paper, ours, ok in rows)
    lines = ["| statement of the paper | paper | this study | agrees |", "|---|---|---|---|"]
    for st, paper, ours, ok in rows:
        lines.append("| %s | %s | %s | %s |" % (st, paper, ours, yes(ok)))
    return lines


COMMON_COLS = [("peak σ [MPa]", lambda r: fmt(r.peak / 1e6, "%.3f")),
               ("ε at peak", lambda r: fmt(r.peak_strain, "%.2e")),
               ("E₀ [GPa]", lambda r: fmt(r.E0 / 1e9, "%.2f")),
               ("final σ/σ_peak", lambda r: fmt(r.final_fraction(), "%.2f")),
               ("broken bonds (peak → end)", lambda r: "%s → %s" % (fmt(r.at_peak("bonds_broken"), "%d"),
                                                                     fmt(r.last("bonds_broken"), "%d"))),
               ("energy error / work", lambda r: fmt(abs(r.last("energy_error") / r.last("prescribed_work"))
                                                     if r.last("prescribed_work") else None, "%.1e")),
               ("steps", lambda r: fmt(r.steps, "%d")),
               ("µs/step", lambda r: fmt(1e6 / r.steps_per_second if r.steps_per_second else None, "%.0f"))]


# ---------------------------------------------------------------- §4.4.1
def tension_size(meta, runs, figs):
    for r in runs:
        r.label = "%s %.0f×%.0f" % (r.label, r.width * 100, r.height * 100)
    out = []
    f6a = curve_figure(figs, "fig6a_stress_strain.png", runs, lambda r: r.strain, mpa, "nominal strain [1]",
                       "nominal stress [MPa]", "Fig. 6a: stress–strain, plates ①–⑥")
    f6b = curve_figure(figs, "fig6b_stress_dw.png", runs, lambda r: [w * 1e6 for w in r.dw],
                       lambda r: [v / 1e6 for v in r.dw_stress],
                       "crack width Δw [µm]", "nominal stress [MPa]", "Fig. 6b: stress–Δw, plates ①–⑥")
    # Normalised softening against Hordijk, w_c from the simulated G_F (area under σ–Δw after the peak).
    ref = runs[len(runs) // 2]
    gf = measures.fracture_energy(ref.dw[ref.dw_ipeak:], ref.dw_stress[ref.dw_ipeak:])
    wc = hordijk_critical_opening(gf, ref.peak) if ref.peak > 0 else 0
    def hord(ax):
        if wc > 0:
            w = [wc * i / 100 for i in range(101)]
            ax.plot([v * 1e6 for v in w], [hordijk(v / wc) for v in w], "k--", label="Hordijk (w_c = %.0f µm)" % (wc * 1e6))
    fh = curve_figure(figs, "fig6b_normalised_hordijk.png", runs,
                      lambda r: [(w - r.dw[r.dw_ipeak]) * 1e6 for w in r.dw[r.dw_ipeak:]],
                      lambda r: [s / r.peak for s in r.dw_stress[r.dw_ipeak:]], "crack opening after the peak [µm]",
                      "σ / σ_peak", "Softening branch against Hordijk", hord)
    fig, axes = plt.subplots(1, len(runs), figsize=(2.0 * len(runs), 4.0))
    for ax, r in zip(axes, runs):
        draw_crack_map(ax, r, r.label)
    fc = save(fig, figs, "crack_maps.png")

    peaks = [r.peak for r in runs]
    mean = sum(peaks) / len(peaks)
    dev = max(abs(p / mean - 1) for p in peaks)
    # Post-peak steepness: secant slope from the peak to the lowest drop level every run reaches.
    level = min(0.8, max(r.final_fraction() for r in runs) + 0.02)
    slopes = [measures.secant_slope_to(r.strain, r.stress, r.ipeak, level) for r in runs]
    ordered = None
    if all(s is not None for s in slopes):
        inversions = sum(1 for i in range(len(slopes)) for j in range(i + 1, len(slopes)) if slopes[j] < slopes[i])
        ordered = inversions == 0
        slope_txt = ", ".join("%.2g" % (s / 1e9) for s in slopes) + " GPa (%d inversions)" % inversions
    else:
        slope_txt = "not every plate fell to %.2f σ_peak" % level
    # Coincidence of the σ–Δw post-peak branches on their common Δw range.
    branches = [monotone_in_x([w - r.dw[r.dw_ipeak] for w in r.dw[r.dw_ipeak:]], r.dw_stress[r.dw_ipeak:])
                for r in runs]
    diff, wmax = ensemble.spread_on_common_range(branches, mean)
    # Hordijk at the deepest common point of the reference run.
    tail = None
    if wc > 0:
        w_end = (ref.dw[-1] - ref.dw[ref.dw_ipeak])
        tail = (w_end / wc, ref.dw_stress[-1] / ref.peak, hordijk(min(w_end / wc, 1.0)))
    bands = [run_crack_band(r) for r in runs]
    band_txt = ", ".join("%s: %d, %s" % (r.label.split()[0], n, fmt(b, "%.2f")) for r, (n, b) in zip(runs, bands))
    single = all(n > 0 and b is not None and b < 0.25 for n, b in bands) if all(n > 0 for n, _ in bands) else None
    rows = [
        ("Peak nominal stress nearly independent of the plate height (±10 %, issue 5)", "±10 %",
         "peaks %s MPa; max deviation from the mean %.1f %%" % (", ".join("%.3f" % (p / 1e6) for p in peaks), 100 * dev),
         dev <= 0.10),
        ("The longer the specimen, the steeper the post-peak stress–strain branch (Fig. 6a, ordered ①…⑥)", "ordered",
         "secant slope peak → %.2f σ_peak: %s" % (level, slope_txt), ordered),
        ("Stress–Δw curves of all heights coincide (Fig. 6b; ≤ 0.1 σ_peak at equal Δw, issue 5)", "≤ 0.10",
         "max spread %.3f σ_peak over Δw ≤ %.0f µm after the peak" % (diff, wmax * 1e6), diff <= 0.10),
        ("Late softening tail falls below the experiments (§4.4.1), here against Hordijk's curve", "below",
         ("at w/w_c = %.2f: sim %.3f, Hordijk %.3f" % tail) if tail else "—",
         (tail[1] < tail[2]) if tail and tail[0] >= 0.3 else None),
        ("One macroscopic crack perpendicular to the load (Fig. 7)", "one crack",
         "links opened > 10 µm, height of the band holding 90 %% of them / H: %s" % band_txt, single),
    ]
    out += ["Curves from: %s. Crack width: %s." % (runs[0].source, runs[0].dw_source), ""]
    out += ["![Fig. 6a](%s) ![Fig. 6b](%s)" % (f6a, f6b), "", "![Hordijk](%s)" % fh, "", "![crack maps](%s)" % fc, ""]
    out += run_table(runs, COMMON_COLS) + [""] + statements_table(rows)
    if tail and tail[0] < 0.3:
        out += ["", "The runs end at w/w_c = %.2f, too early in the softening branch to judge the tail." % tail[0]]
    return out


# ---------------------------------------------------------------- §4.4.2
def compression_platens(meta, runs, figs):
    by = {r.name: r for r in runs}
    u, rs = by.get("unrestricted"), by.get("restricted")
    f = curve_figure(figs, "compression_stress_strain.png", runs, lambda r: r.strain, mpa,
                     "nominal strain [1] (compression positive)", "nominal stress [MPa]",
                     "§4.4.2: compression, platen conditions")
    # Fig. 8: stage (1) around the peak, stage (2) after the failure pattern formed (0.5 σ_peak).
    fig, axes = plt.subplots(2, len(runs), figsize=(4.0 * len(runs), 8.0))
    for k, r in enumerate(runs):
        draw_crack_map(axes[0][k], r, r.label + ": post-peak 0.95 σ_peak", 0.95)
        draw_crack_map(axes[1][k], r, r.label + ": post-peak 0.5 σ_peak", 0.5)
    fc = save(fig, figs, "fig8_crack_maps.png")
    rows = []
    if u and rs:
        rows.append(("Restricted platens give a higher peak than unrestricted (§4.4.2, issue 5)", "higher",
                     "%.2f vs %.2f MPa (ratio %.2f)" % (rs.peak / 1e6, u.peak / 1e6, rs.peak / u.peak), rs.peak > u.peak))
    if u:
        bp, be = u.at_peak("bonds_broken") or 0, u.last("bonds_broken") or 0
        yp = u.at_peak("bonds_yielding") or 0
        rows.append(("Unrestricted: localisation starts long before the peak (Fig. 8b)", "before peak",
                     "at the peak %d interfaces broken, %d yielding (of %d broken at the end)" % (bp, yp, be),
                     (bp + yp) > 0))
        d50 = u.post_peak_strain_to(0.5)
        rows.append(("Unrestricted: sudden breakdown after the peak (Fig. 8)", "sudden",
                     ("strain from the peak to 0.5 σ_peak: %.2e (%.2f of the peak strain)" % (d50, d50 / u.peak_strain))
                     if d50 else "stress stayed above 0.5 σ_peak (final %.2f)" % u.final_fraction(),
                     (d50 < u.peak_strain) if d50 else False))
        rows.append(("Unrestricted: inclined localisation zones; restricted: hourglass with en-echelon cracks", "patterns",
                     "see the crack maps (not judged automatically)", None))
    out = ["Curves from: %s." % runs[0].source, "", "![curves](%s)" % f, "", "![Fig. 8](%s)" % fc, ""]
    return out + run_table(runs, COMMON_COLS) + [""] + statements_table(rows)


def composition_row(run, paper):
    s = flatten(read_micro_summary(os.path.join(run.meta["specimen"], "micro.summary.yaml")))
    keys = [k for k in s if any(w in k for w in ("particles", "aggregate", "matrix", "fraction", "macro", "bonds"))]
    txt = ", ".join("%s = %s" % (k, s[k]) for k in sorted(keys)[:8]) if keys else "no summary"
    return ("Sample composition (%s)" % run.label, paper, txt, None)


def sibling_runs(meta, study_name):
    """The runs (with a history) of another study in the same OUT, or [] if it did not run."""
    path = os.path.join(os.path.dirname(os.path.dirname(meta["runs"][0]["dir"])), "..", study_name, "study.json")
    if not os.path.exists(path):
        return []
    with open(path, encoding="utf-8") as fh:
        other = json.load(fh)
    return [Run(m) for m in other["runs"] if os.path.exists(os.path.join(m["dir"], "run", "history.csv"))]


# ---------------------------------------------------------------- §5.2.1
def micro_compression(meta, runs, figs):
    grid, mean, lo, hi = ensemble.mean_curve([(r.strain, r.stress) for r in runs])
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    ax.fill_between(grid, [v / 1e6 for v in lo], [v / 1e6 for v in hi], color="0.85", label="min–max of the seeds")
    ax.plot(grid, [v / 1e6 for v in mean], "k-", lw=2, label="⟨sim*i⟩")
    ax.plot(runs[0].strain, mpa(runs[0]), "r-", lw=1, label=runs[0].label)
    ax.set_xlabel("nominal strain [1] (compression positive)")
    ax.set_ylabel("nominal stress [MPa]")
    ax.set_title("Fig. 10a: ⟨sim*i⟩ and sim*1", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    f10 = save(fig, figs, "fig10a_ensemble.png")
    fig, ax = plt.subplots(figsize=(4.5, 4.5))
    draw_crack_map(ax, runs[0], runs[0].label + ": detached interfaces (Fig. 10b/11)")
    f11 = save(fig, figs, "fig10b_crack_map.png")
    ip = max(range(len(mean)), key=lambda k: mean[k])
    no_peak = ip >= len(mean) - 3 or mean[-1] > 0.98 * mean[ip]  # the runs ended before the peak
    e0 = measures.initial_slope(grid, mean)
    secant = mean[ip] / grid[ip] if grid[ip] > 0 else float("nan")
    peaks = [r.peak for r in runs]
    cv = coefficient_of_variation(peaks)
    cv_lo, cv_hi = cv_interval(peaks) if len(peaks) >= 3 else (float("nan"), float("nan"))
    # The same scatter before any seed peaks (docs/microstructure.md: the curves split after ε ≈ 2e-3).
    early = [interpolate(r.strain, r.stress, [2.0e-3])[0] for r in runs]
    early = [v for v in early if not math.isnan(v)]
    early_txt = ""
    if len(early) >= 2:
        early_txt = "; at ε = 2.0e-3: %.1f … %.1f MPa, coefficient of variation %.1f %%" % (
            min(early) / 1e6, max(early) / 1e6, 100 * coefficient_of_variation(early))
    # Softening compared with the §4 model material (compression_platens, unrestricted), if that study ran.
    soft = [r.post_peak_strain_to(0.8) for r in runs]
    soft_rel = [d / r.peak_strain for d, r in zip(soft, runs) if d]
    platens = sibling_runs(meta, "compression_platens")
    cmp_txt, cmp_ok = "compression_platens study not run", None
    if platens:
        u = [r for r in platens if r.name == "unrestricted"]
        if u:
            du = u[0].post_peak_strain_to(0.8)
            du_rel = du / u[0].peak_strain if du else None
            ours = sum(soft_rel) / len(soft_rel) if soft_rel else None
            cmp_txt = ("strain peak → 0.8 σ_peak over peak strain: microstructure %s (%d of %d seeds reached it), "
                       "§4 unrestricted %s (no margin: the time step or the loading rate alone moves either side by "
                       "up to 0.03, docs/time-to-solution.md §4.1)") % (
                fmt(ours, "%.2f"), len(soft_rel), len(runs), fmt(du_rel, "%.2f"))
            cmp_ok = (ours > du_rel) if (ours is not None and du_rel is not None) else None
    # Where the interfaces fail: share of class (i) among detached vs all bonds of sim*1.
    c = runs[0].opened_links()
    crack_txt, crack_ok = "no opened link", None
    if c and c["segments"]:
        cls = c["class"]
        share = sum(1 for v in cls if v == 2) / len(cls)
        base = sum(1 for v in c["all_class"] if v == 2) / len(c["all_class"])
        crack_txt = "class (i) share: %.2f of %d opened links vs %.2f of all links" % (share, len(cls), base)
        crack_ok = share > base
    rows = [composition_row(runs[0], "5501 particles, 46 macro, 2896 (a) / 2605 (m), fraction 0.525"),
            ("⟨sim*i⟩: linear at first, then non-linear up to the peak (§5.2.1)", "non-linear pre-peak",
             ("secant modulus at the peak / initial modulus = %.2f" % (secant / e0 if e0 else float("nan")))
             if not no_peak else "no peak by ε = %.2e (⟨sim*i⟩ still rising; secant/initial modulus %.2f)" % (
                 grid[-1], secant / e0 if e0 else float("nan")),
             (secant / e0 < 0.95) if (e0 and not no_peak) else None),
            ("Softening less pronounced than with the §4 model material (§5.2.1)", "less steep", cmp_txt, cmp_ok),
            ("Tensile splitting, mostly along the aggregate boundaries (Fig. 10b)", "along (i)", crack_txt, crack_ok),
            ("Seeds differ little (paper shows ⟨sim*i⟩ and sim*1 close; issue 6: peak scatter ≤ 10 %)", "≤ 10 %",
             "peaks %s MPa, coefficient of variation %.1f %% (90 %% interval %.1f … %.1f %%)%s" % (
                 ", ".join("%.2f" % (p / 1e6) for p in peaks), 100 * cv, 100 * cv_lo, 100 * cv_hi, early_txt),
             cv <= 0.10 if len(peaks) >= 2 else None),
            ("⟨sim*i⟩ near Vonk's low-friction (teflon/brush) curves after the peak", "—",
             "no experimental data in the repository: not compared", None)]
    out = ["Curves from: %s. ⟨sim*i⟩ = mean of the seven curves on common strains." % runs[0].source, "",
           "![Fig. 10a](%s) ![Fig. 10b](%s)" % (f10, f11), ""]
    return out + run_table(runs, COMMON_COLS) + [""] + statements_table(rows)


def micro_compression_more_seeds(meta, runs, figs):
    """Seeds 8 … 14 of the §5.2.1 sample (issue 6): their peaks, and pooled with micro_compression's
    seven (if that study ran in the same OUT) the coefficient of variation of fourteen peaks with its
    90 % interval (cv_interval), and how many seeds peak late on the aggregate skeleton (docs/microstructure.md)."""
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    for r in runs:
        ax.plot(r.strain, mpa(r), lw=1, label=r.label)
    first = sibling_runs(meta, "micro_compression")
    for r in first:
        ax.plot(r.strain, mpa(r), "k-", lw=0.6, alpha=0.5)
    ax.set_xlabel("nominal strain [1] (compression positive)")
    ax.set_ylabel("nominal stress [MPa]")
    ax.set_title("seeds 8 … 14 (colours) and 1 … 7 (grey)", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=6, ncol=2)
    f = save(fig, figs, "seeds_8_14.png")
    peaks = [r.peak for r in runs]
    cv = coefficient_of_variation(peaks)
    lo, hi = cv_interval(peaks)
    rows = [("Peak scatter of seeds 8 … 14 (issue 6: ≤ 10 %)", "≤ 10 %",
             "peaks %s MPa, coefficient of variation %.1f %% (90 %% interval %.1f … %.1f %%)" % (
                 ", ".join("%.2f" % (p / 1e6) for p in peaks), 100 * cv, 100 * lo, 100 * hi), cv <= 0.10)]
    if len(first) >= 2:
        pooled = [r.peak for r in first] + peaks
        pcv = coefficient_of_variation(pooled)
        plo, phi = cv_interval(pooled)
        late = [r.peak for r in first + runs if r.peak_strain >= LATE_PEAK_STRAIN]
        early = [r.peak for r in first + runs if r.peak_strain < LATE_PEAK_STRAIN]
        rows.append(("Peak scatter of all %d seeds (1 … 7 and 8 … 14)" % len(pooled), "≤ 10 %",
                     "mean %.2f MPa, coefficient of variation %.1f %% (90 %% interval %.1f … %.1f %%); "
                     "%d of %d seeds peak late (ε ≥ %.1e, on the aggregate skeleton) at %.2f MPa mean, the others "
                     "at %.2f MPa" % (sum(pooled) / len(pooled) / 1e6, 100 * pcv, 100 * plo, 100 * phi, len(late),
                                     len(pooled), LATE_PEAK_STRAIN, sum(late) / max(1, len(late)) / 1e6,
                                     sum(early) / max(1, len(early)) / 1e6), pcv <= 0.10))
    out = ["Curves from: %s." % runs[0].source, "", "![seeds 8 … 14](%s)" % f, ""]
    return out + run_table(runs, COMMON_COLS) + [""] + statements_table(rows)


# Strain beyond which a §5.2.1 sample has peaked on the aggregate skeleton after surviving its first
# local failure (docs/microstructure.md: over the 14 seeds the early peaks lie at 1.9 … 2.4e-3, the late ones
# at 2.8 … 3.7e-3).
LATE_PEAK_STRAIN = 2.8e-3


# ---------------------------------------------------------------- §5.2.2
def micro_tension(meta, runs, figs):
    f12 = curve_figure(figs, "fig12a_normalised.png", runs, lambda r: [w * 1e6 for w in r.dw],
                       lambda r: [s / r.peak for s in r.dw_stress], "Δw [µm] (%s)" % runs[0].dw_source,
                       "σ / σ_peak", "Fig. 12a: normalised stress–displacement")
    fa = curve_figure(figs, "fig12a_stress_dw.png", runs, lambda r: [w * 1e6 for w in r.dw],
                      lambda r: [v / 1e6 for v in r.dw_stress], "Δw [µm]",
                      "nominal stress [MPa]", "stress–Δw, yield-stress dispersion")
    ex = [r for r in runs if "50" in r.name] or runs
    fig, ax = plt.subplots(figsize=(4.5, 4.5))
    draw_crack_map(ax, ex[0], ex[0].label + ": detached interfaces (Fig. 12b)")
    fc = save(fig, figs, "fig12b_crack_map.png")
    # Tail: normalised stress at the largest post-peak opening that all runs reached.
    wmax = min(r.dw[-1] - r.dw[r.dw_ipeak] for r in runs)
    tails = []
    for r in runs:
        x, y = monotone_in_x([w - r.dw[r.dw_ipeak] for w in r.dw[r.dw_ipeak:]],
                             [s / r.peak for s in r.dw_stress[r.dw_ipeak:]])
        tails.append(interpolate(x, y, [wmax * 0.999])[0])
    # The paper's claim is qualitative (more dispersion, more stress transfer late in the softening):
    # every dispersion above the smallest must keep a tail at least 0.05 σ_peak higher than it; the
    # order among the larger ones is reported, not judged (differences of a few % are run-to-run noise).
    rising = all(t >= tails[0] + 0.05 for t in tails[1:]) if len(tails) > 1 else None
    rows = [composition_row(runs[0], "220 aggregates, 2145 (a) / 3354 (m), fraction 0.384"),
            ("A higher yield-stress dispersion keeps more stress transfer in the late softening (§4.4.1 end, §5.2.2)",
             "tail above ±10 %'s by ≥ 0.05",
             "σ/σ_peak at Δw − Δw_peak = %.0f µm: %s" % (wmax * 1e6, ", ".join(
                 "%s %s" % (r.label, fmt(t, "%.2f")) for r, t in zip(runs, tails))), rising),
            ("Peak stress by dispersion (paper: —)", "—", ", ".join("%s %.3f MPa" % (r.label, r.peak / 1e6) for r in runs),
             None),
            ("Simulation vs van Mier's experiments (Fig. 12a)", "—", "no experimental data in the repository", None)]
    out = ["Curves from: %s." % runs[0].source, "", "![Fig. 12a](%s) ![stress](%s)" % (f12, fa), "",
           "![Fig. 12b](%s)" % fc, ""]
    return out + run_table(runs, COMMON_COLS) + [""] + statements_table(rows)


# ---------------------------------------------------------------- issue 11
def beams_vs_interfaces(meta, runs, figs):
    out = ["Curves from: %s." % runs[0].source, ""]
    rows = []
    for group in ("tension", "compression"):
        rr = [r for r in runs if r.meta.get("group") == group]
        if not rr:
            continue
        f = curve_figure(figs, "%s_curves.png" % group, rr, lambda r: r.strain, mpa,
                         "nominal strain [1]" + (" (compression positive)" if group == "compression" else ""),
                         "nominal stress [MPa]", "%s: beams vs interfaces" % group)
        fig, axes = plt.subplots(1, len(rr), figsize=(4.0 * len(rr), 4.0))
        for ax, r in zip(axes, rr):
            draw_crack_map(ax, r, r.label)
        fc = save(fig, figs, "%s_crack_maps.png" % group)
        out += ["![%s](%s) ![%s crack maps](%s)" % (group, f, group, fc), ""]
        i = next((r for r in rr if "interface" in r.name), None)
        b = next((r for r in rr if "beam" in r.name), None)
        if i and b and i.steps_per_second and b.steps_per_second:
            ti, tb = 1e6 / i.steps_per_second, 1e6 / b.steps_per_second
            rows.append(("Interfaces cost more per step than beams (§4.5), %s" % group, "higher",
                         "%.0f vs %.0f µs/step (ratio %.2f)" % (ti, tb, ti / tb), ti > tb))
        if i and b:
            di, db = i.post_peak_strain_to(0.5), b.post_peak_strain_to(0.5)
            rows.append(("Interfaces soften gradually, beams fail more abruptly (§4.5), %s" % group, "interfaces softer",
                         "strain from peak to 0.5 σ_peak: interfaces %s, beams %s" % (fmt(di, "%.2e"), fmt(db, "%.2e")),
                         # a margin of 20 %: equal softening within the resolution of the history rows is no difference
                         (db is not None and (di is None or di > 1.2 * db)) if (di or db) else None))
    return out + run_table(runs, COMMON_COLS) + [""] + statements_table(rows)


# ---------------------------------------------------------------- §4.4 scene checks
def uniaxial_checks(meta, runs, figs):
    """The rate check (each tension plate and the unrestricted compression at half the scene's
    strain rate) against tension_size's and compression_platens' runs of the same OUT, and the
    platen friction between unrestricted and restricted platens (docs/uniaxial.md)."""
    by = {r.name: r for r in runs}
    base_t = {r.name: r for r in sibling_runs(meta, "tension_size")}
    base_c = {r.name: r for r in sibling_runs(meta, "compression_platens")}
    pairs = [(base_t[r.name.split("_")[0]], r) for r in runs  # h<H>_half_rate against tension_size's h<H>
             if r.name.startswith("h") and r.name.endswith("_half_rate") and r.name.split("_")[0] in base_t]
    rows = []
    out = ["Curves from: %s. Crack width: %s." % (runs[0].source, runs[0].dw_source), ""]
    if pairs:
        fig, ax = plt.subplots(figsize=(5.5, 3.8))
        for k, (b, r) in enumerate(pairs):
            colour = "C%d" % k
            ax.plot([w * 1e6 for w in b.dw], [v / 1e6 for v in b.dw_stress], "-", color=colour, lw=1.0, label=b.label)
            ax.plot([w * 1e6 for w in r.dw], [v / 1e6 for v in r.dw_stress], "--", color=colour, lw=1.0)
        ax.set_xlabel("crack width Δw [µm]")
        ax.set_ylabel("nominal stress [MPa]")
        ax.set_title("stress–Δw at the scene's rate (solid) and at half of it (dashed)", fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
        out += ["![rate check](%s)" % save(fig, figs, "rate_check_stress_dw.png"), ""]
        grid = [k * 1e-6 for k in range(5, 201)]  # Δw 5 … 200 µm after the peak, as analyse.py's rate check
        changes, spreads = [], []
        for b, r in pairs:
            changes.append((r.peak - b.peak) / b.peak)
            spreads.append(ensemble.max_spread([(b.dw[b.dw_ipeak:], b.dw_stress[b.dw_ipeak:]),
                                                (r.dw[r.dw_ipeak:], r.dw_stress[r.dw_ipeak:])], grid, b.peak))
        labels = [b.label for b, _ in pairs]
        rows.append(("Halving the tension strain rate changes the peak by < 1 % (configs/tests/tension_40x*.yaml)",
                     "< 1 %", ", ".join("%s %+.2f %%" % (l, 100 * c) for l, c in zip(labels, changes)),
                     all(abs(c) < 0.01 for c in changes)))
        rows.append(("... and the post-peak stress–Δw curve by < 0.05 σ_peak (configs/tests/tension_40x*.yaml)",
                     "< 0.05", "largest Δσ at equal Δw (5 … 200 µm after the peak) over σ_peak: " + ", ".join(
                         "%s %.3f%s" % (l, w, " (at %.0f µm)" % (at * 1e6) if at else "")
                         for l, (w, at) in zip(labels, spreads)),
                     all(w < 0.05 for w, _ in spreads)))
    else:
        rows.append(("Halving the tension strain rate changes the peak by < 1 %", "< 1 %",
                     "tension_size study not run in this OUT", None))
    u, uh = base_c.get("unrestricted"), by.get("unrestricted_half_rate")
    if u and uh:
        c = (uh.peak - u.peak) / u.peak
        rows.append(("Halving the compression strain rate changes the unrestricted peak by < 1 % (as in tension)",
                     "< 1 %", "%.2f vs %.2f MPa (%+.2f %%)" % (uh.peak / 1e6, u.peak / 1e6, 100 * c), abs(c) < 0.01))
    rs, f = base_c.get("restricted"), by.get("friction")
    if u and rs and f:
        rows.append(("Platen friction μ = 0.2 gives a peak between unrestricted and restricted platens (§4.4.2)",
                     "between", "unrestricted %.2f, friction %.2f, restricted %.2f MPa" % (
                         u.peak / 1e6, f.peak / 1e6, rs.peak / 1e6), u.peak < f.peak < rs.peak))
    elif f:
        rows.append(("Platen friction μ = 0.2 between unrestricted and restricted platens (§4.4.2)", "between",
                     "compression_platens study not run in this OUT (friction %.2f MPa)" % (f.peak / 1e6), None))
    return out + run_table(runs, COMMON_COLS) + [""] + statements_table(rows)


HANDLERS = {"tension_size": tension_size, "compression_platens": compression_platens,
            "micro_compression": micro_compression, "micro_compression_more_seeds": micro_compression_more_seeds,
            "micro_tension": micro_tension,
            "beams_vs_interfaces": beams_vs_interfaces, "uniaxial_checks": uniaxial_checks}


def study_solvers(sdir):
    """The dem-solve versions that wrote this study's runs, with the runs of each."""
    by_version = {}
    for v in sorted(glob.glob(os.path.join(sdir, "runs", "*", "versions_solve.txt"))):
        with open(v, encoding="utf-8") as f:
            text = f.read().strip()
        by_version.setdefault(text, []).append(os.path.basename(os.path.dirname(v)))
    if not by_version:
        return "not recorded"
    if len(by_version) == 1:
        return "`%s`" % next(iter(by_version))
    return "; ".join("`%s` (%s)" % (k, ", ".join(r)) for k, r in sorted(by_version.items()))


def study(meta_path):
    with open(meta_path, encoding="utf-8") as f:
        meta = json.load(f)
    sdir = os.path.dirname(os.path.abspath(meta_path))
    runs = [Run(m) for m in meta["runs"]]
    sizes = sorted({"%.0f×%.0f cm" % (r.width * 100, r.height * 100) for r in runs})
    body = HANDLERS[meta["report"]](meta, runs, os.path.join(sdir, "figures"))
    head = ["## %s" % meta["title"], "",
            "Variant **%s**: specimens %s; runs %s (outputs in `%s`)." % (
                meta["variant"], ", ".join(sizes), ", ".join(r.name for r in runs), os.path.relpath(sdir)), "",
            "Solver of these runs: %s." % study_solvers(sdir), ""]
    text = "\n".join(head + body) + "\n"
    tmp = os.path.join(sdir, "report.md.tmp")
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, os.path.join(sdir, "report.md"))
    with open(os.path.join(sdir, "results.json.tmp"), "w", encoding="utf-8") as f:
        json.dump({"study": meta["study"], "variant": meta["variant"], "statements": RESULTS}, f, indent=1,
                  ensure_ascii=False)
    os.replace(os.path.join(sdir, "results.json.tmp"), os.path.join(sdir, "results.json"))


def assemble(out_dir, report, parts, figures_dir=None):
    versions = []
    roots = sorted({os.path.dirname(os.path.dirname(os.path.abspath(p))) for p in parts} or {os.path.abspath(out_dir)})
    for root in roots:
        for v in sorted(glob.glob(os.path.join(root, "*", "runs", "*", "versions_*.txt"))):
            with open(v, encoding="utf-8") as f:
                versions.append(f.read().strip())
    here = os.path.dirname(os.path.abspath(report))
    lines = ["# Studies: D'Addetta & Ramm (2006) reproduced with Make", "",
             "Generated by `studies/scripts/report.py` from the runs in %s — do not edit by hand." %
             ", ".join("`%s`" % os.path.relpath(r, here) for r in roots),
             "Rebuild: `make -C studies VARIANT=<quick|full> report` (docs/studies.md).", "",
             "Tools: " + "; ".join(sorted(set(versions))), "",
             "Each table says per statement of the paper whether this study agrees, with the number; "
             "“n/a” marks statements the runs cannot decide (too short, no experiment data, visual only). "
             "Nothing was tuned to make a statement pass.", ""]
    part_variant, part_settings = {}, set()
    for part in parts:
        with open(os.path.join(os.path.dirname(os.path.abspath(part)), "study.json"), encoding="utf-8") as f:
            meta = json.load(f)
            part_variant[part] = meta["variant"]
            part_settings.add(meta.get("settings", "default"))
    if part_settings == {"paper"}:
        lines += ["Settings: **paper** (Gear 6 at 5e-7 s and the loading as written; the §5 studies with their "
                  "settings before issue 20: `make SETTINGS=paper`, docs/time-to-solution.md).", ""]
    else:
        lines += ["Settings: **default** (the scene configs': velocity Verlet at 1.4 × its estimated critical step, "
                  "the compression tests with the adaptive loading rate; the beams-vs-interfaces study with the "
                  "paper's Gear 6; docs/time-to-solution.md). The paper's settings: `make SETTINGS=paper`.", ""]
    variants = set(part_variant.values())
    if variants == {"quick"}:
        lines += ["**These are the quick variants** (small specimens, 4–20 × faster loading, short runs; sizes in "
                  "each section): they check the pipeline and the qualitative orderings. Numbers to compare with "
                  "the paper need `make -C studies VARIANT=full` (the paper's sizes, several CPU-hours).", ""]
    elif "quick" in variants:
        quick = [os.path.basename(os.path.dirname(os.path.abspath(p))) for p, v in part_variant.items() if v == "quick"]
        lines += ["**Mixed variants:** the sections %s are quick variants (small specimens, faster loading: "
                  "pipeline and orderings only); the others are the paper's sizes (`VARIANT=full`). Each "
                  "section names its variant." % ", ".join("`%s`" % q for q in quick), ""]
    report_dir = os.path.dirname(os.path.abspath(report))
    for part in parts:
        sdir = os.path.dirname(os.path.abspath(part))
        with open(part, encoding="utf-8") as f:
            text = f.read()
        name = os.path.basename(sdir)
        if figures_dir:
            # Figures go to figures/<variant of this part>/<study>, so a report
            # that mixes full and quick studies keeps the two apart.
            dest = os.path.join(os.path.dirname(os.path.abspath(figures_dir)), part_variant[part], name)
            os.makedirs(dest, exist_ok=True)
            for png in glob.glob(os.path.join(sdir, "figures", "*.png")):
                shutil.copy2(png, dest)
            rel = os.path.relpath(dest, report_dir)
        else:
            rel = os.path.relpath(os.path.join(sdir, "figures"), report_dir)
        lines.append(text.replace("](figures/", "](%s/" % rel))
    tmp = report + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, report)


def check(results_path, wanted):
    """CI: every statement containing one of the wanted substrings must agree (exit 1 otherwise)."""
    with open(results_path, encoding="utf-8") as f:
        res = json.load(f)
    failed = 0
    for w in wanted:
        hits = [s for s in res["statements"] if w in s["statement"]]
        if not hits:
            print("check: no statement matches '%s'" % w)
            failed += 1
        for s in hits:
            ok = s["agrees"] is True
            print("%s: %s -- %s" % ("ok" if ok else "FAILED", s["statement"], s["measured"]))
            failed += 0 if ok else 1
    return 1 if failed else 0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    p = sub.add_parser("study", help="one study's report.md, results.json and figures")
    p.add_argument("study_json")
    p = sub.add_parser("assemble", help="REPORT.md from study reports")
    p.add_argument("out_dir")
    p.add_argument("report")
    p.add_argument("parts", nargs="*", help="the studies' report.md, in the order of the report")
    p.add_argument("--figures", help="copy the figures to DIR/../<variant>/<study> and link them there")
    p = sub.add_parser("check", help="CI: every statement containing one of the substrings must agree")
    p.add_argument("results_json")
    p.add_argument("wanted", nargs="+")
    a = ap.parse_args(argv)
    if a.command == "study":
        study(a.study_json)
        return 0
    if a.command == "assemble":
        assemble(a.out_dir, a.report, a.parts, a.figures)
        return 0
    return check(a.results_json, a.wanted)


if __name__ == "__main__":
    sys.exit(main())
