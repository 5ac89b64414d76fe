"""Measures of a stress–strain curve and of a run's energy ledger.

Conventions: stress and strain are the uniaxial test's nominal values (paper §4.4.1): the stress is
the reaction of the driven rows over the specimen width (Pa, per unit thickness), the strain the
change of the specimen length over its initial length (1). Compression is taken positive where a
function says so (compression_positive). Curves are lists sampled at the history rows; "the peak"
is the first row of the largest stress, not interpolated (parabolic_peak refines it).
"""
import math

from .curves import crossing, interpolate, interpolate_clamped, monotone_in_x


def is_compression(strain):
    """A compression run: its strain goes further below zero than above it."""
    return min(strain) < -abs(max(strain))


def compression_positive(strain, stress):
    """(strain, stress) with their sign turned for a compression run, so that the curve rises to a
    positive peak in either test."""
    sign = -1.0 if is_compression(strain) else 1.0
    return [sign * e for e in strain], [sign * s for s in stress]


def peak_index(values):
    """Index of the first largest value."""
    return max(range(len(values)), key=lambda i: values[i])


def first_index_below(values, start, level):
    """First index k >= start with values[k] < level, None if there is none."""
    return next((k for k in range(start, len(values)) if values[k] < level), None)


def initial_slope_index(strain, stress, fraction):
    """First row whose stress reaches `fraction` of the peak at a positive strain, None if none."""
    peak = max(stress)
    return next((k for k, (e, s) in enumerate(zip(strain, stress)) if s >= fraction * peak and e > 0), None)


def initial_slope(strain, stress, fraction=0.3):
    """E0: the secant slope σ/ε at the first row where σ reaches `fraction` of the peak (Pa); the
    elastic branch for fraction 0.3 (study reports) or 0.1 (phases of a run). 0 if never reached."""
    k = initial_slope_index(strain, stress, fraction)
    return stress[k] / strain[k] if k is not None else 0.0


def strain_drop_to(strain, stress, ipeak, fraction):
    """Strain from the peak (row ipeak) to the first row after it where the stress falls below
    fraction·σ_peak; None if it never does."""
    k = first_index_below(stress, ipeak, fraction * stress[ipeak])
    return strain[k] - strain[ipeak] if k is not None else None


def secant_slope_to(strain, stress, ipeak, fraction):
    """Post-peak secant modulus from the peak to fraction·σ_peak, (1 − fraction)·σ_peak / Δε (Pa,
    positive for a falling branch); None if the stress never falls that far."""
    d = strain_drop_to(strain, stress, ipeak, fraction)
    return (1 - fraction) * stress[ipeak] / d if d and d > 0 else None


def post_peak_slope(strain, stress, upper=0.8, lower=0.4):
    """Post-peak secant slope of σ(ε) between upper·σ_peak and lower·σ_peak on the descending
    branch, each strain interpolated where the branch first crosses the level (Pa, negative);
    NaN if the run does not get there."""
    ip = peak_index(stress)
    peak, post_e, post_s = stress[ip], strain[ip:], stress[ip:]
    e_hi, e_lo = crossing(post_s, post_e, upper * peak), crossing(post_s, post_e, lower * peak)
    if e_hi is None or e_lo is None or e_lo == e_hi:
        return float("nan")
    return (lower * peak - upper * peak) / (e_lo - e_hi)


def softening_ratio(strain, stress, ipeak, fraction=0.8):
    """Strain from the peak to fraction·σ_peak over the peak strain (REPORT.md's "softening less
    pronounced" measure, 0.8); NaN if the stress never falls that far."""
    d = strain_drop_to(strain, stress, ipeak, fraction)
    return d / strain[ipeak] if d is not None else float("nan")


def parabolic_peak(strain, stress):
    """(σ_peak, ε_peak) from a parabola through the largest sample and its two neighbours (in the
    row index, uniform in time and so in strain under a prescribed rate), so that the row spacing
    does not limit the peak; the largest sample itself at either end."""
    k = peak_index(stress)
    if 0 < k < len(stress) - 1:
        y0, y1, y2 = stress[k - 1], stress[k], stress[k + 1]
        den = y0 - 2.0 * y1 + y2
        if den < 0.0:
            t = 0.5 * (y0 - y2) / den  # vertex offset in rows, within (-1, 1)
            peak = y1 - 0.25 * (y0 - y2) * t
            x = strain[k] + t * (strain[k + 1] - strain[k - 1]) * 0.5
            return peak, x
    return stress[k], strain[k]


def fracture_energy(dw, stress):
    """Area under a σ–Δw branch by the trapezoid rule, with Δw made non-decreasing (J/m², i.e. N/m:
    per unit crack area). Given the branch from the peak on it is the simulated G_F of Hordijk's
    w_c = 5.136 G_F / f_t (reference.hordijk_critical_opening)."""
    xs, ys = monotone_in_x(dw, stress)
    return sum(0.5 * (ys[i] + ys[i + 1]) * (xs[i + 1] - xs[i]) for i in range(len(xs) - 1))


def ledger_error(h):
    """Largest |energy balance error| / prescribed work over a run (history columns energy_error,
    prescribed_work, J/m), on the rows where the work is above 1e-3 of its largest value (before,
    both are at the rounding level)."""
    w = h["prescribed_work"]
    wmax = max(w)
    return max(abs(a) / b for a, b in zip(h["energy_error"], w) if b > 1e-3 * wmax)


def ledger_error_of_final_work(h):
    """Largest |energy balance error| over the final |prescribed work| (the work–precision sweep's
    measure)."""
    work = max(abs(h["prescribed_work"][-1]), 1e-30)
    return max(abs(v) for v in h["energy_error"]) / work


def relative_l2_on_points(xr, yr, x, y, lo, hi):
    """‖y − y_ref‖₂ / ‖y_ref‖₂ on the reference's sample points with lo <= x_ref <= hi, the run's
    curve interpolated there (x made non-decreasing; points outside it left out); NaN with fewer
    than two points."""
    xs, ys = monotone_in_x(x, y)
    q = [(a, b) for a, b in zip(xr, yr) if lo <= a <= hi]
    if len(q) < 2:
        return float("nan")
    yi = interpolate(xs, ys, [a for a, _ in q])
    pairs = [(b, c) for (_, b), c in zip(q, yi) if not math.isnan(c)]
    num = sum((c - b) ** 2 for b, c in pairs)
    den = sum(b * b for b, _ in pairs)
    return math.sqrt(num / den) if den > 0 else float("nan")


def relative_l2_trapezoid(ref_x, ref_y, x, y, x_from, x_to):
    """Relative L2 of y − y_ref over [x_from, x_to] by the trapezoid rule on the reference's
    intervals that lie inside it, the run's curve interpolated (clamped) at the reference's x;
    relative to the reference's norm on the same intervals."""
    num = den = 0.0
    for k in range(1, len(ref_x)):
        if ref_x[k - 1] < x_from or ref_x[k] > x_to:
            continue
        h = ref_x[k] - ref_x[k - 1]
        d0 = interpolate_clamped(x, y, ref_x[k - 1]) - ref_y[k - 1]
        d1 = interpolate_clamped(x, y, ref_x[k]) - ref_y[k]
        num += 0.5 * h * (d0 * d0 + d1 * d1)
        den += 0.5 * h * (ref_y[k - 1] ** 2 + ref_y[k] ** 2)
    return math.sqrt(num / den) if den > 0 else float("nan")
