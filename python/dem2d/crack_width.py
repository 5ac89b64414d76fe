"""The crack width Δw of a tension run (paper §4.4.1, Fig. 6b; §5.2.2, Fig. 12a), by the rules the
studies use. h is a history as read by history.read_history; every Δw is in m.

The uniaxial test's gauges (docs/uniaxial.md): `gauge_<k>` is the elongation over the gauge
length l_me of the k-th full-width extensometer along the height, `gauge_<k>_inelastic` the same
less its elastic part; with `uniaxial.gauge_columns` the same per column c across the width,
`col<c>_gauge_<k>` and `col<c>_gauge_<k>_inelastic`. `dw_rows` is the opening of the top and
bottom rows less their elastic part (the §5 definition).

    column_gauges               per column the gauge that opens most by the end holds that column's
                                crack segment; Δw = the mean over the columns of those gauges'
                                inelastic elongations, so an inclined crack is measured whole
                                (the extensometer of §4.4.1 placed at several positions)
    column_gauges_every_crack   the same, but every distinct crack of a column summed
    widest_gauge                one full-width gauge: the one whose elongation is largest at the end
    elongation_less_elastic     Δl − σ·H/E₀ of the whole specimen (runs without gauges or rows)
"""


def column_gauges(h):
    """(gauge chosen in each column, Δw per row) by the column rule, or (None, None) for a run
    without column gauges. Ties go to the lower gauge."""
    chosen, cols = [], []
    c = 0
    while "col%d_gauge_0_inelastic" % c in h:
        k, best, pick = 0, -1e300, 0
        while "col%d_gauge_%d_inelastic" % (c, k) in h:
            final = h["col%d_gauge_%d_inelastic" % (c, k)][-1]
            if final > best:
                best, pick = final, k
            k += 1
        chosen.append(pick)
        cols.append(h["col%d_gauge_%d_inelastic" % (c, pick)])
        c += 1
    if not cols:
        return None, None
    return chosen, [sum(v) / len(v) for v in zip(*cols)]


def column_gauges_every_crack(h, threshold, gauge_overlap=4):
    """Variant of column_gauges for columns crossed by more than one crack (two partial cracks from
    opposite sides that overlap across part of the width): per column every distinct crack is
    taken — greedily the gauge with the largest final inelastic elongation, then the largest among
    the gauges not overlapping those taken (gauges k and k' overlap when |k − k'| < gauge_overlap =
    l_me / gauge spacing), as long as its final inelastic elongation exceeds `threshold` (m); the
    column's Δw is the sum over its cracks, Δw the mean over the columns. Returns (sorted gauges per
    column, Δw) or (None, None)."""
    chosen, cols = [], []
    c = 0
    while "col%d_gauge_0_inelastic" % c in h:
        finals = []
        while "col%d_gauge_%d_inelastic" % (c, len(finals)) in h:
            finals.append(h["col%d_gauge_%d_inelastic" % (c, len(finals))][-1])
        picked = []
        for k in sorted(range(len(finals)), key=lambda k: -finals[k]):
            if picked and finals[k] <= threshold:
                break
            if all(abs(k - q) >= gauge_overlap for q in picked):
                picked.append(k)
        chosen.append(sorted(picked))
        series = [h["col%d_gauge_%d_inelastic" % (c, k)] for k in picked]
        cols.append([sum(v) for v in zip(*series)])
        c += 1
    if not cols:
        return None, None
    return chosen, [sum(v) / len(v) for v in zip(*cols)]


def widest_gauge(h):
    """(k, Δw per row): the full-width gauge k whose elongation gauge_<k> is largest at the end (the
    one holding the crack) and its inelastic elongation."""
    k = 0
    best, gauge = -1e30, 0
    while "gauge_%d" % k in h:
        if h["gauge_%d" % k][-1] > best:
            best, gauge = h["gauge_%d" % k][-1], k
        k += 1
    return gauge, h["gauge_%d_inelastic" % gauge]


def elongation_less_elastic(strain, stress, height, e0):
    """Δw = ε·H − σ·H/E₀ per row: the specimen's elongation less its elastic part (for a single
    macroscopic crack the crack opening); the elongation alone when E₀ <= 0."""
    return [eps * height - (sig / e0 * height if e0 > 0 else 0.0) for eps, sig in zip(strain, stress)]
