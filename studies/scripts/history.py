"""Curves of one run directory of dem-solve, for the study reports.

Nominal stress and strain (paper §4.4.1): the stress is the reaction force of
the boundary rows over the specimen width (per unit thickness: Pa), the strain
the change of the specimen length over its initial length. When history.csv
has the uniaxial test's own columns (`stress`, `strain`, `gauge_<k>`,
`dw_rows`; issue 5) they are used as they are. Otherwise they are derived from
the `top`/`bottom` group columns that every scene of the studies defines:

    stress = (R_bottom,y − R_top,y) / (2 W)      (mean of both rows; tension > 0)
    strain = (u_top,y − u_bottom,y) / H

and the crack width from the whole specimen's elongation less its elastic part,
Δw = Δl − σ·H/E₀ with E₀ the initial slope of the stress–strain curve (for a
single macroscopic crack this is the crack opening; it is the paper's §5
variant "from the top and bottom rows" with the elastic part removed).
Compression curves are returned with compression positive.
"""
import csv
import os

import yaml


def deep_merge(a, b):
    out = dict(a)
    for k, v in b.items():
        out[k] = deep_merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def resolved_yaml(path):
    """A config with its `include:` files merged (the file's own keys win), as the tools read it."""
    with open(path, encoding="utf-8") as f:
        doc = yaml.safe_load(f) or {}
    base = {}
    for inc in doc.pop("include", []) or []:
        base = deep_merge(base, resolved_yaml(os.path.join(os.path.dirname(path), inc)))
    return deep_merge(base, doc)


def read_history(path):
    with open(path, encoding="utf-8") as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    names = [c.split(" [")[0].strip() for c in rows[0]]
    cols = {n: [] for n in names}
    for r in rows[1:]:
        if len(r) != len(names):
            continue
        for n, v in zip(names, r):
            cols[n].append(float(v))
    return cols


def specimen_size(specimen_dir):
    m = resolved_yaml(os.path.join(specimen_dir, "mesh.yaml"))
    return float(m["domain"]["width"]), float(m["domain"]["height"])


def initial_slope(x, y, frac=0.3):
    """Secant slope of the curve up to `frac` of its peak (the elastic branch)."""
    peak = max(y)
    for xi, yi in zip(x, y):
        if yi >= frac * peak and xi > 0:
            return yi / xi
    return 0.0


class Run:
    def __init__(self, meta):
        self.meta = meta
        self.name, self.label, self.dir = meta["name"], meta["label"], meta["dir"]
        h = read_history(os.path.join(self.dir, "run", "history.csv"))
        self.h = h
        self.width, self.height = specimen_size(meta["specimen"])
        if "stress" in h and "strain" in h:
            s, e = h["stress"], h["strain"]
            self.source = "history.csv stress/strain (issue 5)"
        else:
            s = [(b - t) / (2.0 * self.width) for b, t in zip(h["bottom_reaction_y"], h["top_reaction_y"])]
            e = [(t - b) / self.height for t, b in zip(h["top_displacement_y"], h["bottom_displacement_y"])]
            self.source = "top/bottom group reactions and displacements"
        self.compression = sum(e) < 0
        sign = -1.0 if self.compression else 1.0
        self.strain = [sign * v for v in e]
        self.stress = [sign * v for v in s]
        self.time = h["time"]
        self.E0 = initial_slope(self.strain, self.stress)
        if "dw_rows" in h:
            self.dw = h["dw_rows"]
        else:
            self.dw = [eps * self.height - (sig / self.E0 * self.height if self.E0 > 0 else 0.0)
                       for eps, sig in zip(self.strain, self.stress)]
        self.ipeak = max(range(len(self.stress)), key=lambda i: self.stress[i])
        # dem-post's stress–Δw curve (the extensometer gauge that holds the crack, paper §4.4.1)
        # replaces the fallback when the run has gauges.
        self.dw_source = "dw_rows column" if "dw_rows" in h else "elongation less the elastic part σ·H/E₀"
        self.dw_stress = self.stress
        curve = os.path.join(self.dir, "post", "curves", "run_stress_dw.csv")
        if os.path.exists(curve):
            c = read_history(curve)
            if c.get("dw") and c.get("stress"):
                sign = -1.0 if self.compression else 1.0
                self.dw, self.dw_stress = c["dw"], [sign * v for v in c["stress"]]
                self.dw_source = "dem-post extensometer gauge (curves.gauge: auto)"
        # Column gauges (uniaxial.gauge_columns, issue 5): per column across the width the gauge
        # that opens most by the end holds that column's crack segment; Δw is the mean over the
        # columns of those gauges' inelastic elongations, so an inclined crack is measured whole.
        cols = []
        c = 0
        while "col%d_gauge_0_inelastic" % c in h:
            k, best, pick = 0, -1e300, 0
            while "col%d_gauge_%d_inelastic" % (c, k) in h:
                final = h["col%d_gauge_%d_inelastic" % (c, k)][-1]
                if final > best:
                    best, pick = final, k
                k += 1
            cols.append(h["col%d_gauge_%d_inelastic" % (c, pick)])
            c += 1
        if cols and not self.compression:
            self.dw = [sum(v) / len(v) for v in zip(*cols)]
            self.dw_stress = self.stress
            self.dw_source = "column gauges (%d columns across the width, each the gauge holding its crack)" % len(cols)
        self.dw_ipeak = max(range(len(self.dw_stress)), key=lambda i: self.dw_stress[i])
        self.peak = self.stress[self.ipeak]
        self.peak_strain = self.strain[self.ipeak]
        self.steps_per_second, self.seconds, self.steps = profile(os.path.join(self.dir, "solve.log"))

    def post_peak_strain_to(self, fraction):
        """Strain increment from the peak to where the stress first falls below fraction·peak (None if never)."""
        for i in range(self.ipeak, len(self.stress)):
            if self.stress[i] < fraction * self.peak:
                return self.strain[i] - self.peak_strain
        return None

    def post_peak_dw_to(self, fraction):
        for i in range(self.ipeak, len(self.stress)):
            if self.stress[i] < fraction * self.peak:
                return self.dw[i] - self.dw[self.ipeak]
        return None

    def final_fraction(self):
        return self.stress[-1] / self.peak if self.peak > 0 else float("nan")

    def at_peak(self, column):
        return self.h[column][self.ipeak] if column in self.h else None

    def last(self, column):
        return self.h[column][-1] if column in self.h else None


def profile(log):
    """(steps per second, seconds, steps) from dem-solve's profile line, or (None, None, None)."""
    try:
        with open(log, encoding="utf-8") as f:
            for line in f:
                if line.startswith("profile:"):
                    parts = line.split()
                    steps, secs = float(parts[1]), float(parts[3])
                    return steps / secs if secs > 0 else None, secs, int(steps)
    except FileNotFoundError:
        pass
    return None, None, None


def interpolate(x, y, xq):
    """Linear interpolation on a curve whose x is non-decreasing (NaN outside)."""
    out = []
    j = 0
    for q in xq:
        while j + 1 < len(x) and x[j + 1] < q:
            j += 1
        if j + 1 >= len(x) or q < x[0]:
            out.append(float("nan"))
            continue
        x0, x1 = x[j], x[j + 1]
        t = 0.0 if x1 == x0 else (q - x0) / (x1 - x0)
        out.append(y[j] + t * (y[j + 1] - y[j]))
    return out


def monotone(x, y):
    """The curve with x made non-decreasing (running maximum), for interpolation."""
    xs, m = [], -float("inf")
    for v in x:
        m = max(m, v)
        xs.append(m)
    return xs, list(y)
