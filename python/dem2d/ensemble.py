"""Several runs together: their mean curve, and how far apart curves lie at equal abscissa.

A curve is a pair (x, y) of lists. Two families of use:
  - the seeds of one specimen type: mean_curve (⟨sim*i⟩ of paper §5.2.1, Fig. 10a: the seeds'
    σ(ε) averaged on common strains);
  - the plate heights of §4.4.1 (Fig. 6b: "the stress–Δw curves coincide"): the spread between
    curves or between the heights' seed means at equal Δw, in units of a mean peak.
"""
import math

from .curves import crossing, interpolate, monotone_in_x


def mean_curve(curves, n=200):
    """(grid, mean, min, max) of curves (x, y) on n + 1 points from 0 to the smallest of their
    largest x, each curve interpolated with x made non-decreasing."""
    emax = min(max(x) for x, _ in curves)
    grid = [emax * i / n for i in range(n + 1)]
    vals = [interpolate(*monotone_in_x(x, y), grid) for x, y in curves]
    mean = [sum(v[k] for v in vals) / len(vals) for k in range(len(grid))]
    lo = [min(v[k] for v in vals) for k in range(len(grid))]
    hi = [max(v[k] for v in vals) for k in range(len(grid))]
    return grid, mean, lo, hi


def spread_on_common_range(branches, scale, n=50):
    """(largest (max − min) / scale of the branches' y at equal x, x range) on n + 1 points from 0 to
    the smallest of the branches' last x; each branch (x non-decreasing) interpolated, points where
    fewer than two have a value skipped."""
    xmax = min(b[0][-1] for b in branches)
    grid = [xmax * i / n for i in range(n + 1)]
    vals = [interpolate(x, y, grid) for x, y in branches]
    diff = 0.0
    for k in range(len(grid)):
        col = [v[k] for v in vals if not math.isnan(v[k])]
        if len(col) > 1:
            diff = max(diff, (max(col) - min(col)) / scale)
    return diff, xmax


def max_spread(curves, grid, scale):
    """(largest (max − min) / scale of the curves' y at equal x over grid, the x where it is; None
    if nowhere two curves have a value); each curve read with curves.crossing, so a curve counts
    only where it reaches."""
    worst, at = 0.0, None
    for wq in grid:
        vals = [y for y in (crossing(w, s, wq) for w, s in curves) if y is not None]
        if len(vals) >= 2 and (max(vals) - min(vals)) / scale > worst:
            worst, at = (max(vals) - min(vals)) / scale, wq
    return worst, at


def seed_mean_curves(groups, grid):
    """For each group of curves (the seeds of one height) the mean y at the grid points where every
    curve of the group has a value (curves.crossing), as (x list, mean list)."""
    means = []
    for curves in groups:
        ys = []
        for wq in grid:
            v = [crossing(w, s, wq) for w, s in curves]
            ys.append(sum(v) / len(v) if all(y is not None for y in v) else None)
        pts = [(wq, y) for wq, y in zip(grid, ys) if y is not None]
        means.append(([q for q, _ in pts], [y for _, y in pts]))
    return means


def sample_on_grid(groups, grid):
    """{group key: [[y of each curve at each grid point, None where it does not reach]]} of
    {group key: [(x, y), ...]} (curves.crossing)."""
    return {key: [[crossing(w, s, wq) for wq in grid] for w, s in curves] for key, curves in groups.items()}


def spread_of_means(tables, pick, scale, n_grid):
    """Largest spread (max − min) / scale between the groups' means of the picked curves
    ({group key: [curve index, ...]}) over the grid of sample_on_grid; a grid point counts only
    where every picked curve has a value and there are two groups or more."""
    best = 0.0
    for g in range(n_grid):
        vals = []
        for key, idx in pick.items():
            col = [tables[key][i][g] for i in idx]
            if any(v is None for v in col):
                break
            vals.append(sum(col) / len(col))
        else:
            if len(vals) >= 2:
                best = max(best, (max(vals) - min(vals)) / scale)
    return best


def bootstrap_spread(tables, scale, n_grid, resamples, rng):
    """spread_of_means over `resamples` bootstrap resamples (each group's curves drawn with
    replacement from rng, a random.Random), sorted."""
    return sorted(spread_of_means(tables, {key: [rng.randrange(len(rows)) for _ in rows]
                                           for key, rows in tables.items()}, scale, n_grid)
                  for _ in range(resamples))
