"""The Δw rules on synthetic gauge columns (values in m; three rows: start, middle, end)."""
import pytest

from dem2d import crack_width

UM = 1e-6


def gauges():
    h = {}
    inelastic = {
        # column 0: gauge 1 holds the crack (40 µm at the end), gauge 3 a second one (30 µm),
        # gauge 2 (10 µm) only the distributed level
        (0, 0): [0, 1, 2], (0, 1): [0, 5, 40], (0, 2): [0, 3, 10], (0, 3): [0, 2, 30],
        # column 1: gauge 0 holds the crack
        (1, 0): [0, 2, 60], (1, 1): [0, 1, 5], (1, 2): [0, 1, 1], (1, 3): [0, 0, 0],
    }
    for (c, k), v in inelastic.items():
        h["col%d_gauge_%d_inelastic" % (c, k)] = [x * UM for x in v]
        h["col%d_gauge_%d" % (c, k)] = [x * UM + 1e-7 for x in v]
    return h


def test_column_rule_takes_per_column_the_gauge_that_opens_most_and_averages():
    chosen, dw = crack_width.column_gauges(gauges())
    assert chosen == [1, 0]
    assert dw == pytest.approx([0.0, 3.5 * UM, 50 * UM], rel=1e-12)  # mean of 0/5/40 and 0/2/60 µm


def test_every_crack_of_a_column_summed():
    # column 0: gauge 1 (40 µm), gauge 2 overlaps it (|2 - 1| < 2), gauge 3 (30 µm > 25) does not;
    # column 1: gauge 0 only (the next, 5 µm, is below the threshold)
    chosen, dw = crack_width.column_gauges_every_crack(gauges(), 25 * UM, gauge_overlap=2)
    assert chosen == [[1, 3], [0]]
    assert dw == pytest.approx([0.0, 4.5 * UM, 65 * UM], rel=1e-12)  # mean of 0/7/70 and 0/2/60 µm


def test_no_columns():
    assert crack_width.column_gauges({"stress": [0.0]}) == (None, None)
    assert crack_width.column_gauges_every_crack({"stress": [0.0]}, 1.0) == (None, None)


def test_widest_full_width_gauge_by_its_total_elongation_first_of_ties():
    h = {"gauge_0": [0, 1e-5], "gauge_1": [0, 3e-5], "gauge_2": [0, 3e-5],
         "gauge_0_inelastic": [0, 1], "gauge_1_inelastic": [0, 2], "gauge_2_inelastic": [0, 3]}
    assert crack_width.widest_gauge(h) == (1, [0, 2])


def test_elongation_less_its_elastic_part():
    # H = 0.4 m, E0 = 20 GPa: ε·H = 0, 40, 80 µm; σ·H/E0 = 0, 40, 20 µm
    dw = crack_width.elongation_less_elastic([0.0, 1e-4, 2e-4], [0.0, 2e6, 1e6], 0.4, 2e10)
    assert dw == pytest.approx([0.0, 0.0, 60 * UM], abs=1e-18)
    assert crack_width.elongation_less_elastic([1e-4], [2e6], 0.4, 0.0) == pytest.approx([40 * UM], rel=1e-12)
