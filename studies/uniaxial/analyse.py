#!/usr/bin/python3
"""Acceptance numbers of the uniaxial study (docs/uniaxial.md, paper §4.4).

    analyse.py [OUT]                      tables of the six plates and the compression runs, figures
    analyse.py [OUT] --ensemble [PLATENS] the seed ensemble of run_ensemble.sh (paper, restricted, hinged)
    analyse.py [OUT] --compare A B        two ensembles of run_ensemble.sh, e.g. paper dt_half

OUT (default out/uniaxial) is the studies Makefile's tree, e.g. out/studies/full: tension_size/
runs/h<H>/run, compression_platens/runs/<platen>/run and, when the optional study uniaxial_checks ran,
its rate checks (uniaxial_checks/runs/h<H>_half_rate/run) and the friction platen
(uniaxial_checks/runs/friction/run); or a folder of run directories named tension_40x<H>,
tension_40x<H>_rate_quarter, compression_40x40_<platen> (the layout of the retired run_study.sh).
For --ensemble and --compare, OUT holds run_ensemble.sh's ensemble[_<PLATENS>] folders.

The default prints, per tension plate: peak stress, rate check, post-peak slope, energy balance,
crack band; then the stress–Δw coincidence, the Hordijk comparison and the compression summary,
and writes OUT/figures/tension_stress_strain.png, tension_stress_dw.png,
tension_softening_vs_hordijk.png (all six plates in one figure; needs matplotlib). The measures come
from the dem2d package (python/dem2d, docs/python.md).
"""
import argparse
import math
import os
import re
import sys

_REPO_PYTHON = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python")
if os.path.isdir(os.path.join(_REPO_PYTHON, "dem2d")):
    sys.path.insert(0, _REPO_PYTHON)  # the source tree's package; else the installed one
from dem2d.crack_width import column_gauges, column_gauges_every_crack, widest_gauge  # noqa: E402
from dem2d.cracks import detached_bond_midpoints  # noqa: E402
from dem2d.curves import crossing  # noqa: E402
from dem2d.ensemble import bootstrap_spread, max_spread, sample_on_grid, seed_mean_curves  # noqa: E402
from dem2d.history import read_history  # noqa: E402
from dem2d.measures import ledger_error, peak_index, post_peak_slope  # noqa: E402
from dem2d.reference import PAPER_S4_G_FN, PAPER_S4_SIGMA_N_MAX, hordijk, hordijk_critical_opening  # noqa: E402
from dem2d.snapshot import read_snapshot  # noqa: E402
from dem2d.statistics import coefficient_of_variation, mean_range_of_normals, standard_error_of_mean  # noqa: E402
from dem2d.summary import read_status, status_reason  # noqa: E402

HEIGHTS = [10, 20, 30, 40, 64, 72]
G_FN = PAPER_S4_G_FN  # N/m, §4
# A gauge holds a crack once its inelastic elongation exceeds a quarter of the interface's plastic
# range 2 G_f,n / σ_n^max = 99 µm: well above the distributed pre-peak level (5–10 µm) of the
# gauges without a crack.
CRACK_THRESHOLD = 0.25 * 2 * G_FN / PAPER_S4_SIGMA_N_MAX


def run_dir(out, name):
    """Run directory of `name` (tension_40x<H>, tension_40x<H>_rate_quarter, compression_40x40_<platen>)
    under `out`, in the studies Makefile's layout if `out` has it, else as a folder of its own."""
    m = re.match(r'tension_40x(\d+)$', name)
    if m and os.path.isdir(os.path.join(out, 'tension_size', 'runs')):
        return os.path.join(out, 'tension_size', 'runs', 'h' + m.group(1), 'run')
    m = re.match(r'tension_40x(\d+)_rate_quarter$', name)
    if m and os.path.isdir(os.path.join(out, 'uniaxial_checks', 'runs')):
        return os.path.join(out, 'uniaxial_checks', 'runs', 'h%s_half_rate' % m.group(1), 'run')
    if name == 'compression_40x40_friction' and os.path.isdir(os.path.join(out, 'uniaxial_checks', 'runs')):
        return os.path.join(out, 'uniaxial_checks', 'runs', 'friction', 'run')
    m = re.match(r'compression_40x40_(\w+)$', name)
    if m and os.path.isdir(os.path.join(out, 'compression_platens', 'runs')):
        return os.path.join(out, 'compression_platens', 'runs', m.group(1), 'run')
    return os.path.join(out, name)


def finished(d):
    """A run directory whose run has ended (status.txt written)."""
    return read_status(d) is not None


def slope_of(h):
    """Post-peak secant slope 0.8 → 0.4 σ_peak of a run's stress–strain curve (Pa)."""
    return post_peak_slope(h['strain'], h['stress'])


def main(out):
    summary = {}
    print('## Tension')
    print('plate | peak [MPa] | strain@peak | half-rate peak [MPa] | diff [%] | post-peak slope [GPa] | '
          'max |err|/W | broken | crack band y-spread [cm] | status')
    for hgt in HEIGHTS:
        d = run_dir(out, 'tension_40x%d' % hgt)
        if not finished(d):
            print('40x%d: missing or still running' % hgt)
            continue
        h = read_history(d + '/history.csv')
        s, e = h['stress'], h['strain']
        ip = peak_index(s)
        peak = s[ip]
        half = None  # the rate check: the same plate at half the scene's strain rate
        dq = run_dir(out, 'tension_40x%d_rate_quarter' % hgt)
        if finished(dq):
            half = max(read_history(dq + '/history.csv')['stress'])
        slope = slope_of(h)
        err = ledger_error(h)
        pts = detached_bond_midpoints(read_snapshot(d + '/final.dsnap', verify_checksum=False))
        ys = sorted(p[1] for p in pts)
        # y-spread of the central 90 % of the broken bonds: a single crack across the width is a narrow band.
        spread = (ys[int(0.95 * (len(ys) - 1))] - ys[int(0.05 * (len(ys) - 1))]) * 100 if ys else float('nan')
        status = status_reason(read_status(d))
        print('40x%d | %.4f | %.3e | %s | %s | %.2f | %.2e | %d | %.1f | %s' % (
            hgt, peak / 1e6, e[ip], '%.4f' % (half / 1e6) if half else '-',
            '%.3f' % (100 * (half - peak) / peak) if half else '-', slope / 1e9, err, len(pts), spread, status))
        g, wi = widest_gauge(h)
        cg, wc_ = column_gauges(h)
        ca, wa = column_gauges_every_crack(h, CRACK_THRESHOLD)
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
                worst, at = max_spread(curves, grid, mean)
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
            wc = hordijk_critical_opening(G_FN, v['peak'])
            wv = v['wcol'] if v['wcol'] is not None else v['w']
            ww, ss = wv[v['ip']:], v['s'][v['ip']:]
            cells = []
            for r in (0.05, 0.1, 0.2, 0.5):
                y = crossing(ww, ss, r * wc)
                cells.append('%.3f (H %.3f)' % (y / v['peak'], hordijk(r)) if y is not None else '-')
            print('40x%d | %s' % (hgt, ' | '.join(cells)))
    print('\n## Compression')
    for p in ('unrestricted', 'friction', 'restricted'):
        d = run_dir(out, 'compression_40x40_%s' % p)
        if not finished(d):
            print(p, 'missing or still running')
            continue
        h = read_history(d + '/history.csv')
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
                  status_reason(read_status(d))))


def rate_check(out, summary, grid):
    """Post-peak rate dependence: the stress–Δw curve (column gauges) of a plate run at half the
    scene's strain rate (0.0125 1/s; uniaxial_checks/runs/h<H>_half_rate, or a run dir
    tension_40x<H>_rate_quarter) against the scene's (0.025 1/s), and the peak."""
    print('\n## Rate check (half the scene rate; stress–Δw with column gauges, same Δw range)')
    print('plate | rate [1/s] | peak [MPa] | peak change [%] | max |Δσ| at equal Δw vs 0.025 1/s [σ_peak] | at [µm]')
    for hgt in HEIGHTS:
        if hgt not in summary or summary[hgt]['wcol'] is None:
            continue
        base = summary[hgt]
        for name, rate in (('rate_quarter', 0.0125),):
            d = run_dir(out, 'tension_40x%d_%s' % (hgt, name))
            if not finished(d):
                continue
            h = read_history(d + '/history.csv')
            s = h['stress']
            ip = peak_index(s)
            _, w = column_gauges(h)
            worst, at = max_spread([(base['wcol'][base['ip']:], base['s'][base['ip']:]), (w[ip:], s[ip:])],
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
    tables = sample_on_grid({hgt: [(r['w'], r['s']) for r in rs] for hgt, rs in runs.items()}, grid)
    if at is None:
        return
    g_at = min(range(len(grid)), key=lambda g: abs(grid[g] - at))
    ses = []
    for hgt, rows in tables.items():
        col = [row[g_at] / scale for row in rows if row[g_at] is not None]
        if len(col) > 1:
            ses.append(standard_error_of_mean(col))
    if not ses:
        return
    se = math.sqrt(sum(v * v for v in ses) / len(ses))
    k = len(tables)
    noise_range = mean_range_of_normals(k, 20000, rng) * se
    boot = bootstrap_spread(tables, scale, len(grid), resamples, rng)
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
            if not finished(d):
                continue
            h = read_history(d + '/history.csv')
            s = h['stress']
            ip = peak_index(s)
            chosen, w = column_gauges(h)
            if w is None:
                continue
            picked, _ = column_gauges_every_crack(h, CRACK_THRESHOLD)
            # The crack's columns: those whose chosen gauge opened past the threshold (a crack that
            # has not crossed the width leaves the others at the noise level, where the largest
            # gauge is anywhere).
            cracked = [g for c, g in enumerate(chosen) if h['col%d_gauge_%d_inelastic' % (c, g)][-1] > CRACK_THRESHOLD]
            runs.setdefault(hgt, []).append(dict(seed=k, peak=s[ip], w=w[ip:], s=s[ip:], chosen=chosen,
                                                 cracked=cracked, columns=len(chosen),
                                                 two=sum(1 for p in picked if len(p) > 1), slope=slope_of(h),
                                                 ledger=ledger_error(h)))
    return runs


def seed_means(runs, grid):
    """Per height (in the order of `runs`) the seed-mean stress at the Δw of `grid` where every run
    has a value, as (Δw list, stress list)."""
    return seed_mean_curves([[(r['w'], r['s']) for r in rs] for rs in runs.values()], grid)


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
        diff = max((abs(crossing(wb, sb, q) - y) for q, y in zip(wa, sa) if crossing(wb, sb, q) is not None),
                   default=0.0)
        print('40x%d | %d / %d | %.5f / %.5f | %.1e (5 … %.0f µm)' % (
            hgt, len(ra[hgt]), len(rb[hgt]), scale / 1e6, sum(r['peak'] for r in rb[hgt]) / len(rb[hgt]) / 1e6,
            diff / scale, reach * 1e6))


def ensemble(out, platens='paper', max_seeds=50):
    """Seed ensemble of the tension plates (run_ensemble.sh: OUT/ensemble/tension_40x<h>_s<k>).
    Per height the seed-mean stress–Δw curve (column gauges, each run from its peak on, on the Δw
    range every run of the ensemble reaches); the largest spread between the heights' mean curves,
    in units of the mean peak, against the spread of single realisations (one seed per height);
    the crack count per run (columns with a second crack, column_gauges_every_crack), how many
    columns the crack has crossed, and its band across them (range of the chosen gauges' centres
    over the cracked columns), the mean post-peak slope and the worst ledger error."""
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
        cv = coefficient_of_variation(pk)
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
    worst, at = max_spread(means, grid, scale)
    print('Δw range 5 … %.0f µm (reached by every run), 1 µm steps; mean peak %.4f MPa' % (reach * 1e6, scale / 1e6))
    print('seed-mean σ/σ_peak at equal Δw: Δw [µm] | ' + ' | '.join('40x%d' % hh for hh in runs))
    for wq in (20, 40, 60, 80, 100):
        cells = [crossing(w, y, wq * 1e-6) if w else None for w, y in means]
        print('%d | %s' % (wq, ' | '.join('%.3f' % (c / scale) if c is not None else '-' for c in cells)))
    print('seed-mean curves of the %d heights: max spread %.3f σ_peak (at %s µm)' % (
        len(means), worst, '%.0f' % (at * 1e6) if at else '-'))
    # The spread grows towards the end of the range, where the first runs approach their stop at
    # 10 % of the peak: the same on the first 60 / 80 / 90 % of the range.
    for frac in (0.6, 0.8, 0.9):
        sub = [wq for wq in grid if wq <= frac * reach]
        ws, wa = max_spread(means, sub, scale)
        print('  on 5 … %.0f µm: %.3f σ_peak (at %s µm)' % (frac * reach * 1e6, ws, '%.0f' % (wa * 1e6) if wa else '-'))
    spread_uncertainty(runs, grid, scale, at)
    seeds = sorted(set.intersection(*[set(r['seed'] for r in rs) for rs in runs.values()]))
    singles = []
    for k in seeds:
        curves = [(r['w'], r['s']) for rs in runs.values() for r in rs if r['seed'] == k]
        singles.append((max_spread(curves, grid, scale)[0], k))
    if singles:
        print('single realisations (the six plates of one seed): max spread %s σ_peak (seed: %s)' % (
            ', '.join('%.3f' % v for v, _ in singles), ', '.join(str(k) for _, k in singles)))
    return worst


def figures(out):
    """stress–strain and normalised stress–Δw of all six plates with Hordijk (OUT/figures/)."""
    try:
        from dem2d.figures import pyplot
        plt = pyplot()
    except ImportError:
        print('matplotlib missing: no figures')
        return
    os.makedirs(os.path.join(out, 'figures'), exist_ok=True)
    fig1, ax1 = plt.subplots(figsize=(6, 4.2))
    fig2, ax2 = plt.subplots(figsize=(6, 4.2))
    for hgt in HEIGHTS:
        d = run_dir(out, 'tension_40x%d' % hgt)
        if not finished(d):
            continue
        h = read_history(d + '/history.csv')
        s = h['stress']
        ip = peak_index(s)
        ax1.plot(h['strain'], [v / 1e6 for v in s], label='40x%d' % hgt)
        _, w = column_gauges(h)
        if w is None:
            _, w = widest_gauge(h)
        wc = hordijk_critical_opening(G_FN, s[ip])
        ax2.plot([x / wc for x in w[ip:]], [v / s[ip] for v in s[ip:]], label='40x%d' % hgt)
    r = [k / 200 for k in range(201)]
    ax2.plot(r, [hordijk(x) for x in r], 'k--', label='Hordijk')
    ax1.set_xlabel('strain [1]'); ax1.set_ylabel('stress [MPa]'); ax1.legend(); ax1.grid(alpha=0.3)
    ax2.set_xlabel('w / w_c [1] (w: inelastic elongation, column gauges)'); ax2.set_ylabel('stress / peak [1]')
    ax2.set_xlim(0, 1); ax2.legend(); ax2.grid(alpha=0.3)
    fig3, ax3 = plt.subplots(figsize=(6, 4.2))
    for hgt in HEIGHTS:
        d = run_dir(out, 'tension_40x%d' % hgt)
        if not finished(d):
            continue
        h = read_history(d + '/history.csv')
        _, w = column_gauges(h)
        if w is not None:
            ax3.plot([x * 1e6 for x in w], [v / 1e6 for v in h['stress']], label='40x%d' % hgt)
    ax3.set_xlabel('Δw [µm] (column gauges, inelastic)'); ax3.set_ylabel('stress [MPa]')
    ax3.set_xlim(0, 250); ax3.legend(); ax3.grid(alpha=0.3)
    fig3.savefig(os.path.join(out, 'figures', 'tension_stress_dw.png'), dpi=130)
    fig1.savefig(os.path.join(out, 'figures', 'tension_stress_strain.png'), dpi=130)
    fig2.savefig(os.path.join(out, 'figures', 'tension_softening_vs_hordijk.png'), dpi=130)
    print('figures in', os.path.join(out, 'figures'))


def parse_args(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('out', nargs='?', default='out/uniaxial', help='folder of the runs (default out/uniaxial)')
    mode = ap.add_mutually_exclusive_group()
    mode.add_argument('--ensemble', nargs='?', const='paper', metavar='PLATENS',
                      help='the seed ensemble of run_ensemble.sh: paper (default), restricted, hinged, or with a _TAG')
    mode.add_argument('--compare', nargs=2, metavar=('A', 'B'), help='two ensembles against each other')
    ap.add_argument('--no-figures', action='store_true', help='only the tables (default mode)')
    return ap.parse_args(argv)


if __name__ == '__main__':
    args = parse_args()
    if args.compare:
        compare_ensembles(args.out, *args.compare)
    elif args.ensemble:
        ensemble(args.out, args.ensemble)
    else:
        main(args.out)
        if not args.no_figures:
            figures(args.out)
