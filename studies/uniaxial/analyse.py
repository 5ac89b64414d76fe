#!/usr/bin/env python3
"""Acceptance numbers of the uniaxial study (docs/uniaxial.md, paper §4.4).

Usage: analyse.py OUT_DIR   (the run directories written by run_study.sh: OUT_DIR/tension_40x72, ...;
                             or the studies Makefile's tree, e.g. out/studies/full, whose
                             tension_size/runs/h72/run, compression_platens/runs/<platen>/run are the
                             same runs; the rate checks and the friction platen exist only in the first)

Prints, per tension plate: peak stress, rate check, post-peak slope, energy
balance, crack band; then the stress-Δw coincidence, the Hordijk comparison and
the compression summary. Only the standard library (and matplotlib, if present,
for studies/uniaxial figures written next to the runs)."""
import csv
import math
import os
import re
import struct
import sys

HEIGHTS = [10, 20, 30, 40, 64, 72]
G_FN = 59.4  # N/m, §4
# A gauge holds a crack once its inelastic elongation exceeds a quarter of the interface's plastic
# range 2 G_f,n / σ_n^max = 99 µm: well above the distributed pre-peak level (5–10 µm) of the
# gauges without a crack.
CRACK_THRESHOLD = 0.25 * 2 * G_FN / 1.2e6


def run_dir(out, name):
    """Run directory of `name` (run_study.sh's names) under `out`, in either layout."""
    m = re.match(r'tension_40x(\d+)$', name)
    if m and os.path.isdir(os.path.join(out, 'tension_size', 'runs')):
        return os.path.join(out, 'tension_size', 'runs', 'h' + m.group(1), 'run')
    m = re.match(r'compression_40x40_(\w+)$', name)
    if m and os.path.isdir(os.path.join(out, 'compression_platens', 'runs')):
        return os.path.join(out, 'compression_platens', 'runs', m.group(1), 'run')
    return os.path.join(out, name)


def history(path):
    rows = [l for l in open(path) if not l.startswith('#')]
    r = list(csv.reader(rows))
    head = [c.split(' [')[0] for c in r[0]]
    data = [list(map(float, x)) for x in r[1:] if len(x) == len(head)]
    return {h: [row[i] for row in data] for i, h in enumerate(head)}


def snapshot(path):
    b = open(path, 'rb').read()
    assert b[:8] == b'DEM2DSNP'
    count = struct.unpack_from('<I', b, 12)[0]
    off, out = 16, {}
    for _ in range(count):
        (ln,) = struct.unpack_from('<H', b, off); off += 2
        name = b[off:off + ln].decode(); off += ln
        typ = b[off]; off += 1
        (n,) = struct.unpack_from('<Q', b, off); off += 8
        fmt, size = {1: ('d', 8), 2: ('q', 8), 3: ('i', 4), 4: ('B', 1)}[typ]
        out[name] = b[off:off + n * size] if typ == 4 else struct.unpack_from('<%d%s' % (n, fmt), b, off)
        off += n * size
    return out


def broken_bond_points(s):
    """Midpoints (x, y) of the detached bonds at the current poses."""
    n = len(s['mass'])
    x = s['derivative_0']
    pts = []
    for b, st in enumerate(s['bond_state']):
        if st != 2:
            continue
        m = s['bond_master'][b]
        e = s['bond_edge'][4 * b:4 * b + 4]
        c, si = math.cos(x[2 * n + m]), math.sin(x[2 * n + m])
        mx, my = 0.5 * (e[0] + e[2]), 0.5 * (e[1] + e[3])
        pts.append((x[m] + c * mx - si * my, x[n + m] + si * mx + c * my))
    return pts


def interp(xs, ys, x):
    for k in range(1, len(xs)):
        if (xs[k - 1] - x) * (xs[k] - x) <= 0 and xs[k] != xs[k - 1]:
            return ys[k - 1] + (ys[k] - ys[k - 1]) * (x - xs[k - 1]) / (xs[k] - xs[k - 1])
    return None


def hordijk(w_rel):
    c1, c2 = 3.0, 6.93
    return (1 + (c1 * w_rel) ** 3) * math.exp(-c2 * w_rel) - w_rel * (1 + c1 ** 3) * math.exp(-c2)


def crack_width(h):
    """Inelastic elongation of the gauge that opens most by the end (the crack)."""
    k = 0
    best, gauge = -1e30, 0
    while 'gauge_%d' % k in h:
        if h['gauge_%d' % k][-1] > best:
            best, gauge = h['gauge_%d' % k][-1], k
        k += 1
    return gauge, h['gauge_%d_inelastic' % gauge]


def crack_width_columns(h):
    """Δw across the width: per column c the gauge k whose inelastic elongation is largest at the
    end (the one holding that column's crack segment), Δw = the mean over the columns of those
    gauges' inelastic elongations (as a laboratory with extensometers at several positions across
    the width and along the height would take it). Returns (chosen gauge per column, Δw), or
    (None, None) if the run has no column gauges."""
    chosen, cols = [], []
    c = 0
    while 'col%d_gauge_0' % c in h:
        k, best, g = 0, -1e30, 0
        while 'col%d_gauge_%d' % (c, k) in h:
            v = h['col%d_gauge_%d_inelastic' % (c, k)][-1]
            if v > best:
                best, g = v, k
            k += 1
        chosen.append(g)
        cols.append(h['col%d_gauge_%d_inelastic' % (c, g)])
        c += 1
    if not cols:
        return None, None
    return chosen, [sum(v) / len(v) for v in zip(*cols)]


def crack_width_columns_all(h, threshold, gauge_overlap=4):
    """Variant of crack_width_columns for columns crossed by more than one crack (two partial
    cracks from opposite sides that overlap across part of the width): per column, every
    distinct crack is taken, i.e. greedily the gauge with the largest final inelastic elongation,
    then the largest among the gauges not overlapping it (gauges k and k' overlap when
    |k − k'| < gauge_overlap = l_me / spacing), … as long as its final inelastic elongation
    exceeds `threshold` (m); the column's Δw is the sum over its cracks, Δw the mean over the
    columns. Returns (gauges per column, Δw) or (None, None)."""
    chosen, cols = [], []
    c = 0
    while 'col%d_gauge_0' % c in h:
        finals = []
        while 'col%d_gauge_%d' % (c, len(finals)) in h:
            finals.append(h['col%d_gauge_%d_inelastic' % (c, len(finals))][-1])
        picked = []
        for k in sorted(range(len(finals)), key=lambda k: -finals[k]):
            if picked and finals[k] <= threshold:
                break
            if all(abs(k - q) >= gauge_overlap for q in picked):
                picked.append(k)
        chosen.append(sorted(picked))
        series = [h['col%d_gauge_%d_inelastic' % (c, k)] for k in picked]
        cols.append([sum(v) for v in zip(*series)])
        c += 1
    if not cols:
        return None, None
    return chosen, [sum(v) / len(v) for v in zip(*cols)]


def ledger_error(h):
    """Largest |energy balance error| / prescribed work over a run, on the rows where the work is
    above 1e-3 of its final value (before, both are at the rounding level)."""
    w = h['prescribed_work']
    wmax = max(w)
    return max(abs(a) / b for a, b in zip(h['energy_error'], w) if b > 1e-3 * wmax)


def post_peak_slope(h):
    """Post-peak secant slope of the stress–strain curve between 0.8 and 0.4 of the peak on the
    descending branch (Pa), NaN if the run does not get there."""
    s, e = h['stress'], h['strain']
    ip = max(range(len(s)), key=lambda i: s[i])
    peak, post_e, post_s = s[ip], e[ip:], s[ip:]
    e8, e4 = interp(post_s, post_e, 0.8 * peak), interp(post_s, post_e, 0.4 * peak)
    return (0.4 * peak - 0.8 * peak) / (e4 - e8) if e8 is not None and e4 is not None and e4 != e8 else float('nan')


def max_difference(curves, grid, scale):
    """Largest spread (max − min) of the stress at equal Δw over `grid`, in units of `scale`;
    each curve is (w, s) from its peak on; only points where at least two curves exist count."""
    worst, at = 0.0, None
    for wq in grid:
        vals = [y for y in (interp(w, s, wq) for w, s in curves) if y is not None]
        if len(vals) >= 2 and (max(vals) - min(vals)) / scale > worst:
            worst, at = (max(vals) - min(vals)) / scale, wq
    return worst, at


def main(out):
    summary = {}
    print('## Tension')
    print('plate | peak [MPa] | strain@peak | half-rate peak [MPa] | diff [%] | post-peak slope [GPa] | '
          'max |err|/W | broken | crack band y-spread [cm] | status')
    for hgt in HEIGHTS:
        d = run_dir(out, 'tension_40x%d' % hgt)
        if not os.path.exists(d + '/status.txt'):
            print('40x%d: missing or still running' % hgt)
            continue
        h = history(d + '/history.csv')
        s, e = h['stress'], h['strain']
        ip = max(range(len(s)), key=lambda i: s[i])
        peak = s[ip]
        half = None  # the rate check: the same plate at half the scene's strain rate
        dq = run_dir(out, 'tension_40x%d_rate_quarter' % hgt)
        if os.path.exists(dq + '/status.txt'):
            half = max(history(dq + '/history.csv')['stress'])
        slope = post_peak_slope(h)
        err = ledger_error(h)
        snap = snapshot(d + '/final.dsnap')
        pts = broken_bond_points(snap)
        ys = sorted(p[1] for p in pts)
        # y-spread of the central 90 % of the broken bonds: a single crack across the width is a narrow band.
        spread = (ys[int(0.95 * (len(ys) - 1))] - ys[int(0.05 * (len(ys) - 1))]) * 100 if ys else float('nan')
        status = open(d + '/status.txt').read().split(' at step')[0]
        print('40x%d | %.4f | %.3e | %s | %s | %.2f | %.2e | %d | %.1f | %s' % (
            hgt, peak / 1e6, e[ip], '%.4f' % (half / 1e6) if half else '-',
            '%.3f' % (100 * (half - peak) / peak) if half else '-', slope / 1e9, err, len(pts), spread, status))
        g, wi = crack_width(h)
        cg, wc_ = crack_width_columns(h)
        ca, wa = crack_width_columns_all(h, CRACK_THRESHOLD)
        summary[hgt] = dict(peak=peak, ip=ip, s=s, w=wi, gauge=g, wcol=wc_, cgauges=cg, wall=wa, agauges=ca)
    if summary:
        peaks = [v['peak'] for v in summary.values()]
        mean = sum(peaks) / len(peaks)
        print('\npeak: mean %.4f MPa, range %+.1f %% / %+.1f %% of the mean' % (
            mean / 1e6, 100 * (min(peaks) - mean) / mean, 100 * (max(peaks) - mean) / mean))
        # Stress-Δw coincidence on the post-peak branch.
        print('\n## Stress–Δw (post-peak, gauge with the crack, inelastic elongation)')
        grid = [k * 1e-6 for k in range(5, 201)]
        sets = (('all plates', lambda hh: True), ('plates >= 20 cm', lambda hh: hh >= 20),
                ('plates <= 64 cm', lambda hh: hh <= 64), ('without 40x30', lambda hh: hh != 30))
        print('(Δw range 5 … 200 µm in 1 µm steps, from each plate\'s peak on; differences in units of the mean peak)')
        print('measure | ' + ' | '.join(l for l, _ in sets))
        measures = [('one full-width gauge (the widest at the end)', 'w'),
                    ('column gauges: per column the gauge with its crack, mean over the columns', 'wcol'),
                    ('column gauges, every crack of a column (> %.0f µm) summed' % (CRACK_THRESHOLD * 1e6), 'wall')]
        for name, key in measures:
            cells = []
            for label, keep in sets:
                curves = [(v[key][v['ip']:], v['s'][v['ip']:]) for hh, v in summary.items()
                          if keep(hh) and v[key] is not None]
                worst, at = max_difference(curves, grid, mean)
                cells.append('%.3f (at %s µm)' % (worst, '%.0f' % (at * 1e6) if at else '-'))
            print('%s | %s' % (name, ' | '.join(cells)))
        for hh, v in summary.items():
            if v['cgauges'] is not None:
                print('40x%d: column gauges chosen %s (full-width gauge %d); every crack: %s' % (
                    hh, v['cgauges'], v['gauge'], v['agauges']))
        # The same on the range each plate's curve covers in common.
        ends = [max(v['wcol'][v['ip']:]) for v in summary.values() if v['wcol'] is not None]
        if ends:
            print('Δw reached by every plate: %.0f µm' % (min(ends) * 1e6))
        rate_check(out, summary, grid)
        print('\n## Normalised tension vs Hordijk (w_c = 5.136 G_F/f_t, G_F = %.1f N/m, f_t = peak; '
              'w: column gauges)' % G_FN)
        print('plate | ' + ' | '.join('w/w_c=%.2f' % r for r in (0.05, 0.1, 0.2, 0.5)))
        for hgt, v in summary.items():
            wc = 5.136 * G_FN / v['peak']
            wv = v['wcol'] if v['wcol'] is not None else v['w']
            ww, ss = wv[v['ip']:], v['s'][v['ip']:]
            cells = []
            for r in (0.05, 0.1, 0.2, 0.5):
                y = interp(ww, ss, r * wc)
                cells.append('%.3f (H %.3f)' % (y / v['peak'], hordijk(r)) if y is not None else '-')
            print('40x%d | %s' % (hgt, ' | '.join(cells)))
    print('\n## Compression')
    for p in ('unrestricted', 'friction', 'restricted'):
        d = run_dir(out, 'compression_40x40_%s' % p)
        if not os.path.exists(d + '/status.txt'):
            print(p, 'missing or still running')
            continue
        h = history(d + '/history.csv')
        s, e = h['stress'], h['strain']
        ip = min(range(len(s)), key=lambda i: s[i])
        br = h['bonds_broken']
        yl = h['bonds_yielding']
        err = ledger_error(h)
        # Broken bonds at 80 % of the peak on the rising branch: damage before the peak.
        i80 = next(i for i in range(ip + 1) if s[i] <= 0.8 * s[ip])
        print('%s: peak %.3f MPa at strain %.3e; broken at 0.8 peak (pre-peak) %d, at peak %d, at the end %d '
              '(yielding at peak %d); final stress %.3f MPa at strain %.3e; max |err|/W %.2e; %s' % (
                  p, s[ip] / 1e6, e[ip], br[i80], br[ip], br[-1], yl[ip], s[-1] / 1e6, e[-1], err,
                  open(d + '/status.txt').read().split(' at step')[0]))


def rate_check(out, summary, grid):
    """Post-peak rate dependence: the stress–Δw curve (column gauges) of a plate run at half the
    scene's strain rate (0.0125 1/s, run dir tension_40x<h>_rate_quarter) against the scene's
    (0.025 1/s), and the peak."""
    print('\n## Rate check (half the scene rate; stress–Δw with column gauges, same Δw range)')
    print('plate | rate [1/s] | peak [MPa] | peak change [%] | max |Δσ| at equal Δw vs 0.025 1/s [σ_peak] | at [µm]')
    for hgt in HEIGHTS:
        if hgt not in summary or summary[hgt]['wcol'] is None:
            continue
        base = summary[hgt]
        for name, rate in (('rate_quarter', 0.0125),):
            d = run_dir(out, 'tension_40x%d_%s' % (hgt, name))
            if not os.path.exists(d + '/status.txt'):
                continue
            h = history(d + '/history.csv')
            s = h['stress']
            ip = max(range(len(s)), key=lambda i: s[i])
            _, w = crack_width_columns(h)
            worst, at = max_difference([(base['wcol'][base['ip']:], base['s'][base['ip']:]), (w[ip:], s[ip:])],
                                       grid, base['peak'])
            print('40x%d | %g | %.4f | %+.2f | %.3f | %s' % (hgt, rate, s[ip] / 1e6, 100 * (s[ip] - base['peak']) /
                                                           base['peak'], worst, '%.0f' % (at * 1e6) if at else '-'))


def spread_uncertainty(runs, grid, scale, at, resamples=1000, rng_seed=1):
    """How much of the spread between the heights' seed means is sampling noise of a finite
    ensemble: the standard error of each height's mean at the worst Δw (sample standard deviation
    of its runs / sqrt(n)), the spread that pure noise of that size gives for this many heights
    (the mean range of independent normal samples, by simulation), and a bootstrap of the whole
    statistic (the seeds of each height resampled with replacement, the max spread over the grid
    recomputed; fixed random seed, so the printed interval is reproducible)."""
    import random
    rng = random.Random(rng_seed)
    # σ of every run on the grid, computed once (None where the run does not reach).
    tables = {hgt: [[interp(r['w'], r['s'], wq) for wq in grid] for r in rs] for hgt, rs in runs.items()}

    def spread_of(pick):
        best = 0.0
        for g in range(len(grid)):
            vals = []
            for hgt, idx in pick.items():
                col = [tables[hgt][i][g] for i in idx]
                if any(v is None for v in col):
                    break
                vals.append(sum(col) / len(col))
            else:
                if len(vals) >= 2:
                    best = max(best, (max(vals) - min(vals)) / scale)
        return best

    if at is None:
        return
    g_at = min(range(len(grid)), key=lambda g: abs(grid[g] - at))
    ses = []
    for hgt, rows in tables.items():
        col = [row[g_at] / scale for row in rows if row[g_at] is not None]
        if len(col) > 1:
            m = sum(col) / len(col)
            ses.append(math.sqrt(sum((v - m) ** 2 for v in col) / (len(col) - 1) / len(col)))
    if not ses:
        return
    se = math.sqrt(sum(v * v for v in ses) / len(ses))
    k = len(tables)
    noise_range = sum(max(z) - min(z) for z in ([rng.gauss(0.0, 1.0) for _ in range(k)]
                                                   for _ in range(20000))) / 20000 * se
    boot = sorted(spread_of({hgt: [rng.randrange(len(rows)) for _ in rows] for hgt, rows in tables.items()})
                  for _ in range(resamples))
    lo, hi = boot[int(0.05 * resamples)], boot[int(0.95 * resamples) - 1]
    print('sampling noise at %.0f µm: standard error of a height\'s seed mean %.3f σ_peak (rms over the '
          'heights; per height %s), i.e. %d equal curves would spread by %.3f on average from noise alone; '
          'bootstrap of the max spread (%d resamples of the seeds): 90 %% interval %.3f … %.3f σ_peak' % (
              at * 1e6, se, ', '.join('%.3f' % v for v in ses), k, noise_range, resamples, lo, hi))


def ensemble_dir(out, platens):
    """run_ensemble.sh's output folder for PLATENS (paper, restricted, hinged, or with a _TAG)."""
    return os.path.join(out, 'ensemble' if platens == 'paper' else 'ensemble_' + platens)


def load_ensemble(base, max_seeds=50):
    """{height: [run]} of the ensemble under `base`, each run a dict of its seed, peak, the stress–Δw
    curve from the peak on (column gauges), the chosen and the cracked columns' gauges, the count of
    columns crossed by two cracks, the post-peak slope and the ledger error."""
    runs = {}
    for hgt in HEIGHTS:
        for k in range(1, max_seeds + 1):
            d = os.path.join(base, 'tension_40x%d_s%d' % (hgt, k))
            if not os.path.exists(d + '/status.txt'):
                continue
            h = history(d + '/history.csv')
            s = h['stress']
            ip = max(range(len(s)), key=lambda i: s[i])
            chosen, w = crack_width_columns(h)
            if w is None:
                continue
            picked, _ = crack_width_columns_all(h, CRACK_THRESHOLD)
            # The crack's columns: those whose chosen gauge opened past the threshold (a crack that
            # has not crossed the width leaves the others at the noise level, where the largest
            # gauge is anywhere).
            cracked = [g for c, g in enumerate(chosen) if h['col%d_gauge_%d_inelastic' % (c, g)][-1] > CRACK_THRESHOLD]
            runs.setdefault(hgt, []).append(dict(seed=k, peak=s[ip], w=w[ip:], s=s[ip:], chosen=chosen,
                                                 cracked=cracked, columns=len(chosen),
                                                 two=sum(1 for p in picked if len(p) > 1), slope=post_peak_slope(h),
                                                 ledger=ledger_error(h)))
    return runs


def seed_means(runs, grid):
    """Per height (in the order of `runs`) the seed-mean stress at the Δw of `grid` where every run
    has a value, as (Δw list, stress list)."""
    means = []
    for rs in runs.values():
        ys = []
        for wq in grid:
            v = [interp(r['w'], r['s'], wq) for r in rs]
            ys.append(sum(v) / len(v) if all(y is not None for y in v) else None)
        pts = [(wq, y) for wq, y in zip(grid, ys) if y is not None]
        means.append(([q for q, _ in pts], [y for _, y in pts]))
    return means


def compare_ensembles(out, a, b):
    """Two ensembles of the same specimens (e.g. paper and dt_half): per height the peak means and the
    largest difference of the seed-mean stress–Δw curves, in units of a's mean peak, on the Δw range
    every run of both reaches."""
    ra, rb = load_ensemble(ensemble_dir(out, a)), load_ensemble(ensemble_dir(out, b))
    print('\n## Ensembles %s against %s' % (a, b))
    print('plate | seeds | peak mean %s / %s [MPa] | max |difference| of the seed means [σ_peak] (Δw range)' % (a, b))
    for hgt in HEIGHTS:
        if hgt not in ra or hgt not in rb:
            continue
        scale = sum(r['peak'] for r in ra[hgt]) / len(ra[hgt])
        reach = min(max(r['w']) for r in ra[hgt] + rb[hgt])
        grid = [k * 1e-6 for k in range(5, int(reach * 1e6) + 1)]
        (wa, sa), = seed_means({hgt: ra[hgt]}, grid)
        (wb, sb), = seed_means({hgt: rb[hgt]}, grid)
        diff = max((abs(interp(wb, sb, q) - y) for q, y in zip(wa, sa) if interp(wb, sb, q) is not None), default=0.0)
        print('40x%d | %d / %d | %.5f / %.5f | %.1e (5 … %.0f µm)' % (
            hgt, len(ra[hgt]), len(rb[hgt]), scale / 1e6, sum(r['peak'] for r in rb[hgt]) / len(rb[hgt]) / 1e6,
            diff / scale, reach * 1e6))


def ensemble(out, platens='paper', max_seeds=50):
    """Seed ensemble of the tension plates (run_ensemble.sh: OUT/ensemble/tension_40x<h>_s<k>).
    Per height the seed-mean stress–Δw curve (column gauges, each run from its peak on, on the Δw
    range every run of the ensemble reaches); the largest spread between the heights' mean curves,
    in units of the mean peak, against the spread of single realisations (one seed per height);
    the crack count per run (columns with a second crack, crack_width_columns_all), how many columns
    the crack has crossed, and its band across them (range of the chosen gauges' centres over the
    cracked columns), the mean post-peak slope and the worst ledger error."""
    base = ensemble_dir(out, platens)
    runs = load_ensemble(base, max_seeds)
    if not runs:
        print('\n## Seed ensemble: no runs under %s' % base)
        return None
    print('\n## Seed ensemble, platens: %s (run_ensemble.sh; column gauges, inelastic)' % platens)
    print('plate | seeds | peak mean [MPa] | peak CV [%%] | runs with a column crossed by two cracks | '
          'columns cracked (> %.0f µm) at the stop, mean | crack band over its columns, median / max over the '
          'runs [gauge steps] | runs with the crack within one gauge length | post-peak secant slope 0.8→0.4 '
          'σ_peak, mean [GPa] | max |energy error|/W' % (CRACK_THRESHOLD * 1e6))
    for hgt, rs in runs.items():
        pk = [r['peak'] for r in rs]
        m = sum(pk) / len(pk)
        cv = math.sqrt(sum((x - m) ** 2 for x in pk) / (len(pk) - 1)) / m if len(pk) > 1 else 0.0
        bands = sorted(max(r['cracked']) - min(r['cracked']) if r['cracked'] else 0 for r in rs)
        frac = sum(len(r['cracked']) / r['columns'] for r in rs) / len(rs)
        # Gauge steps are l_me / 4 (run_ensemble.sh's configs): within 4 steps = within one gauge.
        slopes = [r['slope'] for r in rs if not math.isnan(r['slope'])]
        print('40x%d | %d | %.4f | %.1f | %d | %.2f | %d / %d | %d | %.2f | %.1e' % (
            hgt, len(rs), m / 1e6, 100 * cv, sum(1 for r in rs if r['two'] > 0), frac, bands[len(bands) // 2],
            bands[-1], sum(1 for b in bands if b <= 4), sum(slopes) / max(1, len(slopes)) / 1e9,
            max(r['ledger'] for r in rs)))
    # Issue 5: the energy balance within 1 % of the work throughout each run.
    off = [(hgt, r['seed'], r['ledger']) for hgt, rs in runs.items() for r in rs if r['ledger'] > 0.01]
    worst_ok = max((r['ledger'] for rs in runs.values() for r in rs if r['ledger'] <= 0.01), default=0.0)
    print('energy balance: %d of %d runs off by more than 1 %% of the work%s; the others within %.1e' % (
        len(off), sum(len(rs) for rs in runs.values()),
        (' (' + ', '.join('40x%d seed %d: %.1f %%' % (hh, k, 100 * e) for hh, k, e in off) + ')') if off else '',
        worst_ok))
    allpk = [r['peak'] for rs in runs.values() for r in rs]
    scale = sum(allpk) / len(allpk)
    reach = min(max(r['w']) for rs in runs.values() for r in rs)
    grid = [k * 1e-6 for k in range(5, int(reach * 1e6) + 1)]
    means = seed_means(runs, grid)
    worst, at = max_difference(means, grid, scale)
    print('Δw range 5 … %.0f µm (reached by every run), 1 µm steps; mean peak %.4f MPa' % (reach * 1e6, scale / 1e6))
    print('seed-mean σ/σ_peak at equal Δw: Δw [µm] | ' + ' | '.join('40x%d' % hh for hh in runs))
    for wq in (20, 40, 60, 80, 100):
        cells = [interp(w, y, wq * 1e-6) if w else None for w, y in means]
        print('%d | %s' % (wq, ' | '.join('%.3f' % (c / scale) if c is not None else '-' for c in cells)))
    print('seed-mean curves of the %d heights: max spread %.3f σ_peak (at %s µm)' % (
        len(means), worst, '%.0f' % (at * 1e6) if at else '-'))
    # The spread grows towards the end of the range, where the first runs approach their stop at
    # 10 % of the peak: the same on the first 60 / 80 / 90 % of the range.
    for frac in (0.6, 0.8, 0.9):
        sub = [wq for wq in grid if wq <= frac * reach]
        ws, wa = max_difference(means, sub, scale)
        print('  on 5 … %.0f µm: %.3f σ_peak (at %s µm)' % (frac * reach * 1e6, ws, '%.0f' % (wa * 1e6) if wa else '-'))
    spread_uncertainty(runs, grid, scale, at)
    seeds = sorted(set.intersection(*[set(r['seed'] for r in rs) for rs in runs.values()]))
    singles = []
    for k in seeds:
        curves = [(r['w'], r['s']) for rs in runs.values() for r in rs if r['seed'] == k]
        singles.append((max_difference(curves, grid, scale)[0], k))
    if singles:
        print('single realisations (the six plates of one seed): max spread %s σ_peak (seed: %s)' % (
            ', '.join('%.3f' % v for v, _ in singles), ', '.join(str(k) for _, k in singles)))
    return worst


if __name__ == '__main__':
    if '--compare' in sys.argv:
        # analyse.py OUT --compare A B   (two ensembles of run_ensemble.sh, e.g. paper dt_half)
        k = sys.argv.index('--compare')
        compare_ensembles(sys.argv[1] if k > 1 else 'out/uniaxial', sys.argv[k + 1], sys.argv[k + 2])
    elif '--ensemble' in sys.argv:
        # analyse.py OUT --ensemble [PLATENS]   (PLATENS as in run_ensemble.sh: paper, restricted, hinged)
        k = sys.argv.index('--ensemble')
        ens_out = sys.argv[1] if k > 1 else 'out/uniaxial'
        ensemble(ens_out, sys.argv[k + 1] if len(sys.argv) > k + 1 else 'paper')
    else:
        main(sys.argv[1] if len(sys.argv) > 1 else 'out/uniaxial')


def figures(out):
    """stress–strain and normalised stress–Δw of all six plates with Hordijk (out/uniaxial/figures/)."""
    try:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
    except ImportError:
        print('matplotlib missing: no figures')
        return
    os.makedirs(os.path.join(out, 'figures'), exist_ok=True)
    fig1, ax1 = plt.subplots(figsize=(6, 4.2))
    fig2, ax2 = plt.subplots(figsize=(6, 4.2))
    for hgt in HEIGHTS:
        d = run_dir(out, 'tension_40x%d' % hgt)
        if not os.path.exists(d + '/status.txt'):
            continue
        h = history(d + '/history.csv')
        s = h['stress']
        ip = max(range(len(s)), key=lambda i: s[i])
        ax1.plot(h['strain'], [v / 1e6 for v in s], label='40x%d' % hgt)
        _, w = crack_width_columns(h)
        if w is None:
            _, w = crack_width(h)
        wc = 5.136 * G_FN / s[ip]
        ax2.plot([x / wc for x in w[ip:]], [v / s[ip] for v in s[ip:]], label='40x%d' % hgt)
    r = [k / 200 for k in range(201)]
    ax2.plot(r, [hordijk(x) for x in r], 'k--', label='Hordijk')
    ax1.set_xlabel('strain [1]'); ax1.set_ylabel('stress [MPa]'); ax1.legend(); ax1.grid(alpha=0.3)
    ax2.set_xlabel('w / w_c [1] (w: inelastic elongation, column gauges)'); ax2.set_ylabel('stress / peak [1]')
    ax2.set_xlim(0, 1); ax2.legend(); ax2.grid(alpha=0.3)
    fig3, ax3 = plt.subplots(figsize=(6, 4.2))
    for hgt in HEIGHTS:
        d = run_dir(out, 'tension_40x%d' % hgt)
        if not os.path.exists(d + '/status.txt'):
            continue
        h = history(d + '/history.csv')
        _, w = crack_width_columns(h)
        if w is not None:
            ax3.plot([x * 1e6 for x in w], [v / 1e6 for v in h['stress']], label='40x%d' % hgt)
    ax3.set_xlabel('Δw [µm] (column gauges, inelastic)'); ax3.set_ylabel('stress [MPa]')
    ax3.set_xlim(0, 250); ax3.legend(); ax3.grid(alpha=0.3)
    fig3.savefig(os.path.join(out, 'figures', 'tension_stress_dw.png'), dpi=130)
    fig1.savefig(os.path.join(out, 'figures', 'tension_stress_strain.png'), dpi=130)
    fig2.savefig(os.path.join(out, 'figures', 'tension_softening_vs_hordijk.png'), dpi=130)
    print('figures in', os.path.join(out, 'figures'))


if __name__ == '__main__':
    figures(sys.argv[1] if len(sys.argv) > 1 else 'out/uniaxial')
