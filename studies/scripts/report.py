#!/usr/bin/python3
"""Figures and the statements table of each study, and REPORT.md.

    report.py study OUT/<study>/study.json          -> OUT/<study>/report.md, OUT/<study>/figures/*.png
    report.py assemble OUT REPORT.md <study report.md>... [--figures DIR]
    report.py check OUT/<study>/results.json SUBSTRING...   (CI: those statements must agree)

Every number in a table is measured on the runs; a statement whose check does
not pass is reported as "no" with its number (nothing is tuned to pass).
The checks and their thresholds are the paper's statements (model notes,
issues 5, 8, 11); where the paper gives no number the table says "paper: —".
"""
import glob
import json
import math
import os
import shutil
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import history  # noqa: E402
import vtp  # noqa: E402


def fmt(v, spec="%.3g"):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "—"
    return spec % v


def yes(ok):
    return "n/a" if ok is None else ("yes" if ok else "**no**")


def hordijk(w_over_wc):
    """Cornelissen, Hordijk & Reinhardt (1986), c1 = 3, c2 = 6.93 (model notes §4)."""
    c1, c2, x = 3.0, 6.93, w_over_wc
    return (1 + (c1 * x) ** 3) * math.exp(-c2 * x) - x * (1 + c1 ** 3) * math.exp(-c2)


def last_vtp(run, kind, stage=None):
    """dem-post's VTK file of the final state, or of the snapshot nearest to a post-peak stage
    (the first time the stress falls below stage·σ_peak after the peak)."""
    files = sorted(glob.glob(os.path.join(run.dir, "post", "vtk", "run", kind + "_*.vtp")))
    if not files:
        return None
    if stage is None:
        return files[-1]
    step = run.h["step"][-1]
    for i in range(run.ipeak, len(run.stress)):
        if run.stress[i] < stage * run.peak:
            step = run.h["step"][i]
            break
    return min(files, key=lambda f: abs(int(os.path.basename(f).split("_")[-1].split(".")[0]) - step))


# Opening of a link beyond which the report counts it as a crack: the elastic
# elongation at the strength is u* = σ^max·h/k ≈ 1 µm (§4, h = 1 cm) and
# 0.2–0.5 µm (§5 matrix, interface layer), the plastic range 99–250 µm; 10 µm is
# thus well inside the softening branch.
CRACK_OPENING = 10e-6  # m

_CRACK_CACHE = {}


def crack_data(run, stage=None):
    """Opened links of the final state, from the geometry alone.

    dem-post's crack layer is empty with the current snapshots (the solver
    stores the bond state as the model's opaque record, dem-post looks for
    bond_master/bond_state arrays), so the report finds the cracks itself: two
    particles that share an edge of the mesh are neighbours; their link has
    opened when the distance of their centres grew by more than CRACK_OPENING.
    Returns {'segments': [((x, y), (x, y))], 'class': [...], 'links': n, 'all_class': [...]}
    with class 0 aggregate (a), 1 matrix (m), 2 interface layer (i) as in dem-post.
    """
    f = last_vtp(run, "particles", stage)
    if f in _CRACK_CACHE:
        return _CRACK_CACHE[f]
    if f is None:
        return None
    p = vtp.read(f)
    pts, polys = p["points"], p["polys"]
    disp = p["cell"].get("displacement", [])
    phase = p["cell"].get("phase", [0] * len(polys))
    agg = p["cell"].get("aggregate_id", [-1] * len(polys))
    rot = p["cell"].get("rotation", [0.0] * len(polys))
    ncomp = len(disp) // max(1, len(polys))
    centre, ref = [], []
    edges = {}
    for i, poly in enumerate(polys):
        v = [pts[k] for k in poly]
        # Area centroid (shoelace) = centre of mass, about which the rotation acts.
        a2 = cx = cy = 0.0
        for (x0, y0), (x1, y1) in zip(v, v[1:] + v[:1]):
            cr = x0 * y1 - x1 * y0
            a2 += cr
            cx += (x0 + x1) * cr
            cy += (y0 + y1) * cr
        c = (cx / (3 * a2), cy / (3 * a2))
        c0 = (c[0] - disp[ncomp * i], c[1] - disp[ncomp * i + 1])
        centre.append(c)
        ref.append(c0)
        co, si = math.cos(-rot[i]), math.sin(-rot[i])
        vr = [(c0[0] + co * (x - c[0]) - si * (y - c[1]), c0[1] + si * (x - c[0]) + co * (y - c[1])) for x, y in v]
        # Neighbours: particles whose reference edges have the same midpoint (mesh edges are >= 0.1 mm long).
        for k in range(len(v)):
            a, b = vr[k], vr[(k + 1) % len(v)]
            key = (round((a[0] + b[0]) * 5e5), round((a[1] + b[1]) * 5e5))  # midpoint on a 1 µm grid
            edges.setdefault(key, []).append((i, v[k], v[(k + 1) % len(v)]))

    def cls(i, j):
        if phase[i] == 1 and phase[j] == 1:
            return 0 if agg[i] == agg[j] else 2
        return 1 if phase[i] != 1 and phase[j] != 1 else 2

    out = {"segments": [], "class": [], "links": 0, "all_class": []}
    for owners in edges.values():
        if len(owners) != 2 or owners[0][0] == owners[1][0]:
            continue
        (i, pa, pb), (j, _, _) = owners
        out["links"] += 1
        c = cls(i, j)
        out["all_class"].append(c)
        d_now = math.dist(centre[i], centre[j])
        d_ref = math.dist(ref[i], ref[j])
        if d_now - d_ref > CRACK_OPENING:
            out["segments"].append((pa, pb))
            out["class"].append(c)
    _CRACK_CACHE[f] = out
    return out


def draw_crack_map(ax, run, title, stage=None):
    """Particles coloured by phase (aggregate dark), opened links black (paper Figs. 8, 10b, 12b)."""
    from matplotlib.collections import LineCollection, PolyCollection
    pf = last_vtp(run, "particles", stage)
    if pf is None:
        ax.set_title(title + " (no snapshot)")
        return
    p = vtp.read(pf)
    phase = p["cell"].get("phase", [0] * len(p["polys"]))
    polys = [[p["points"][k] for k in poly] for poly in p["polys"]]
    colours = ["#6f6f6f" if ph == 1 else "#d9d9d9" for ph in phase]
    ax.add_collection(PolyCollection(polys, facecolors=colours, edgecolors="#f4f4f4", linewidths=0.2))
    c = crack_data(run, stage)
    if c and c["segments"]:
        ax.add_collection(LineCollection(c["segments"], colors="k", linewidths=1.0))
    xs = [q[0] for q in p["points"]]
    ys = [q[1] for q in p["points"]]
    # The specimen's extent (fragments flung far away would shrink the picture).
    xs.sort()
    ys.sort()
    k = len(xs) // 100
    pad = 0.05 * (xs[-1 - k] - xs[k])
    ax.set_xlim(xs[k] - pad, xs[-1 - k] + pad)
    ax.set_ylim(ys[k] - pad, ys[-1 - k] + pad)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title(title, fontsize=8)


def crack_band(run):
    """(opened links, height of the band holding 90 % of them / specimen height)."""
    c = crack_data(run)
    if not c or not c["segments"]:
        return 0, None
    ys = sorted(0.5 * (a[1] + b[1]) for a, b in c["segments"])
    n = len(ys)
    k = max(1, int(math.ceil(0.9 * n)))
    band = min(ys[i + k - 1] - ys[i] for i in range(n - k + 1))
    return n, band / run.height


def save(fig, folder, name):
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(folder, name)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return os.path.join("figures", name)


def curve_figure(folder, name, runs, x_of, y_of, xlabel, ylabel, title, extra=None):
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    for r in runs:
        ax.plot(x_of(r), y_of(r), label=r.label, lw=1.2)
    if extra:
        extra(ax)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    return save(fig, folder, name)


def mpa(r):
    return [s / 1e6 for s in r.stress]


def post_peak(r, xs):
    return xs[r.ipeak:], r.stress[r.ipeak:]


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
    xs, ys = history.monotone(ref.dw[ref.dw_ipeak:], ref.dw_stress[ref.dw_ipeak:])
    gf = sum(0.5 * (ys[i] + ys[i + 1]) * (xs[i + 1] - xs[i]) for i in range(len(xs) - 1))
    wc = 5.136 * gf / ref.peak if ref.peak > 0 else 0
    def hord(ax):
        if wc > 0:
            w = [wc * i / 100 for i in range(101)]
            ax.plot([v * 1e6 for v in w], [hordijk(v / wc) for v in w], "k--", label="Hordijk (w_c = %.0f µm)" % (wc * 1e6))
    fh = curve_figure(figs, "fig6b_normalised_hordijk.png", runs,
                      lambda r: [(w - r.dw[r.dw_ipeak]) * 1e6 for w in r.dw[r.dw_ipeak:]],
                      lambda r: [s / r.peak for s in r.dw_stress[r.dw_ipeak:]], "crack opening after the peak [µm]",
                      "σ / σ_peak", "Softening branch against Hordijk", hord)
    crack_run = runs[-1]
    fig, axes = plt.subplots(1, len(runs), figsize=(2.0 * len(runs), 4.0))
    for ax, r in zip(axes, runs):
        draw_crack_map(ax, r, r.label)
    fc = save(fig, figs, "crack_maps.png")

    peaks = [r.peak for r in runs]
    mean = sum(peaks) / len(peaks)
    dev = max(abs(p / mean - 1) for p in peaks)
    # Post-peak steepness: secant slope from the peak to the lowest drop level every run reaches.
    level = min(0.8, max(r.final_fraction() for r in runs) + 0.02)
    slopes = []
    for r in runs:
        d = r.post_peak_strain_to(level)
        slopes.append((1 - level) * r.peak / d if d and d > 0 else None)
    ordered = None
    if all(s is not None for s in slopes):
        inversions = sum(1 for i in range(len(slopes)) for j in range(i + 1, len(slopes)) if slopes[j] < slopes[i])
        ordered = inversions == 0
        slope_txt = ", ".join("%.2g" % (s / 1e9) for s in slopes) + " GPa (%d inversions)" % inversions
    else:
        slope_txt = "not every plate fell to %.2f σ_peak" % level
    # Coincidence of the σ–Δw post-peak branches on their common Δw range.
    branches = []
    for r in runs:
        x, y = history.monotone([w - r.dw[r.dw_ipeak] for w in r.dw[r.dw_ipeak:]], r.dw_stress[r.dw_ipeak:])
        branches.append((x, y))
    wmax = min(b[0][-1] for b in branches)
    grid = [wmax * i / 50 for i in range(51)]
    vals = [history.interpolate(x, y, grid) for x, y in branches]
    diff = 0.0
    for k in range(len(grid)):
        col = [v[k] for v in vals if not math.isnan(v[k])]
        if len(col) > 1:
            diff = max(diff, (max(col) - min(col)) / mean)
    # Hordijk at the deepest common point of the reference run.
    tail = None
    if wc > 0:
        w_end = (ref.dw[-1] - ref.dw[ref.dw_ipeak])
        tail = (w_end / wc, ref.dw_stress[-1] / ref.peak, hordijk(min(w_end / wc, 1.0)))
    bands = [crack_band(r) for r in runs]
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


def summary_numbers(run):
    import yaml
    p = os.path.join(run.meta["specimen"], "micro.summary.yaml")
    if not os.path.exists(p):
        return None
    with open(p, encoding="utf-8") as f:
        return yaml.safe_load(f)


def flatten(d, prefix=""):
    out = {}
    for k, v in (d or {}).items():
        if isinstance(v, dict):
            out.update(flatten(v, prefix + k + "."))
        else:
            out[prefix + k] = v
    return out


def composition_row(run, paper):
    s = flatten(summary_numbers(run))
    keys = [k for k in s if any(w in k for w in ("particles", "aggregate", "matrix", "fraction", "macro", "bonds"))]
    txt = ", ".join("%s = %s" % (k, s[k]) for k in sorted(keys)[:8]) if keys else "no summary"
    return ("Sample composition (%s)" % run.label, paper, txt, None)


def ensemble(runs, n=200):
    emax = min(max(r.strain) for r in runs)
    grid = [emax * i / n for i in range(n + 1)]
    vals = [history.interpolate(*history.monotone(r.strain, r.stress), grid) for r in runs]
    mean = [sum(v[k] for v in vals) / len(vals) for k in range(len(grid))]
    lo = [min(v[k] for v in vals) for k in range(len(grid))]
    hi = [max(v[k] for v in vals) for k in range(len(grid))]
    return grid, mean, lo, hi


def sibling_runs(meta, study_name):
    """The runs (with a history) of another study in the same OUT, or [] if it did not run."""
    path = os.path.join(os.path.dirname(os.path.dirname(meta["runs"][0]["dir"])), "..", study_name, "study.json")
    if not os.path.exists(path):
        return []
    with open(path, encoding="utf-8") as fh:
        other = json.load(fh)
    return [history.Run(m) for m in other["runs"] if os.path.exists(os.path.join(m["dir"], "run", "history.csv"))]


def coefficient_of_variation(values):
    m = sum(values) / len(values)
    return math.sqrt(sum((v - m) ** 2 for v in values) / max(1, len(values) - 1)) / m


def cv_interval(values):
    """90 % interval of the coefficient of variation of the population `values` come from, by normal
    theory: (n − 1) s²/σ² is χ² with n − 1 degrees of freedom, so σ lies in
    s·√((n − 1)/χ²(0.95)) … s·√((n − 1)/χ²(0.05)); the quantiles by Wilson and Hilferty's cube-root
    approximation (within 1 % of the tables from 3 degrees of freedom on), the mean taken as exact
    (its own error is a factor 1/√n smaller). With seven values the interval is wide (0.69 … 1.92 × the
    sample's value): seven samples say little about the scatter of the population."""
    n = len(values)
    cv = coefficient_of_variation(values)
    k = n - 1

    def chi2(z):
        return k * (1.0 - 2.0 / (9.0 * k) + z * math.sqrt(2.0 / (9.0 * k))) ** 3

    z95 = 1.6448536
    return cv * math.sqrt(k / chi2(z95)), cv * math.sqrt(k / chi2(-z95))


# ---------------------------------------------------------------- §5.2.1
def micro_compression(meta, runs, figs):
    grid, mean, lo, hi = ensemble(runs)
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
    e0 = history.initial_slope(grid, mean)
    secant = mean[ip] / grid[ip] if grid[ip] > 0 else float("nan")
    peaks = [r.peak for r in runs]
    cv = coefficient_of_variation(peaks)
    cv_lo, cv_hi = cv_interval(peaks) if len(peaks) >= 3 else (float("nan"), float("nan"))
    # The same scatter before any seed peaks (docs/microstructure.md: the curves split after ε ≈ 2e-3).
    early = [history.interpolate(r.strain, r.stress, [2.0e-3])[0] for r in runs]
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
    c = crack_data(runs[0])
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
        x, y = history.monotone([w - r.dw[r.dw_ipeak] for w in r.dw[r.dw_ipeak:]],
                                [s / r.peak for s in r.dw_stress[r.dw_ipeak:]])
        tails.append(history.interpolate(x, y, [wmax * 0.999])[0])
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


HANDLERS = {"tension_size": tension_size, "compression_platens": compression_platens,
            "micro_compression": micro_compression, "micro_compression_more_seeds": micro_compression_more_seeds,
            "micro_tension": micro_tension,
            "beams_vs_interfaces": beams_vs_interfaces}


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
    runs = [history.Run(m) for m in meta["runs"]]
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


def assemble(out_dir, report, parts, figures=None):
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
        if figures:
            # Figures go to figures/<variant of this part>/<study>, so a report
            # that mixes full and quick studies keeps the two apart.
            dest = os.path.join(os.path.dirname(os.path.abspath(figures)), part_variant[part], name)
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


def main(argv):
    if len(argv) >= 2 and argv[0] == "study":
        study(argv[1])
        return 0
    if len(argv) >= 3 and argv[0] == "assemble":
        figures = None
        args = argv[1:]
        if "--figures" in args:
            k = args.index("--figures")
            figures = args[k + 1]
            args = args[:k] + args[k + 2:]
        assemble(args[0], args[1], args[2:], figures)
        return 0
    if len(argv) >= 3 and argv[0] == "check":
        return check(argv[1], argv[2:])
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
