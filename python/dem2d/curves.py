"""Interpolation on sampled curves (lists of x and y of equal length).

Three rules, each where the scripts have used it (they differ outside the data and on curves whose
x goes back and forth, so they are kept apart):

    interpolate(x, y, xq)          x non-decreasing; NaN outside [x0, x_last]; a list of queries
    crossing(x, y, xq)             the first segment whose ends bracket xq, in the order of the
                                   samples (x may be any sequence, e.g. a falling stress); None if none
    interpolate_clamped(x, y, xq)  x increasing, bisection; the end values outside

monotone_in_x makes x non-decreasing (running maximum) so that interpolate applies to a measured
crack width that closes a little now and then.
"""


def interpolate(x, y, xq):
    """Linear interpolation at every value of xq on a curve whose x is non-decreasing (NaN outside)."""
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


def monotone_in_x(x, y):
    """The curve with x replaced by its running maximum (so non-decreasing), y unchanged."""
    xs, m = [], -float("inf")
    for v in x:
        m = max(m, v)
        xs.append(m)
    return xs, list(y)


def crossing(xs, ys, x):
    """y where the sampled curve first reaches x: on the first segment (k-1, k) with x between its
    ends, linearly; None if no segment brackets x. Works on a non-monotone x (the stress of a
    post-peak branch, to find the strain at 0.8 σ_peak)."""
    for k in range(1, len(xs)):
        if (xs[k - 1] - x) * (xs[k] - x) <= 0 and xs[k] != xs[k - 1]:
            return ys[k - 1] + (ys[k] - ys[k - 1]) * (x - xs[k - 1]) / (xs[k] - xs[k - 1])
    return None


def interpolate_clamped(xs, ys, x):
    """Linear interpolation on increasing xs by bisection; ys[0] below xs[0], ys[-1] above xs[-1]."""
    lo, hi = 0, len(xs) - 1
    if x <= xs[0]:
        return ys[0]
    if x >= xs[-1]:
        return ys[-1]
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if xs[mid] <= x:
            lo = mid
        else:
            hi = mid
    t = (x - xs[lo]) / (xs[hi] - xs[lo]) if xs[hi] > xs[lo] else 0.0
    return ys[lo] + t * (ys[hi] - ys[lo])
