"""Mean curves and spreads of known curves."""
import random

import pytest

from dem2d import ensemble


def test_mean_of_two_lines_on_their_common_range():
    # y = x up to x = 2 and y = 3x up to x = 1 (sampled at their ends and middles): on 0 … 1 the
    # mean is 2x, the band x … 3x
    curves = [([0.0, 1.0, 2.0], [0.0, 1.0, 2.0]), ([0.0, 0.5, 1.0], [0.0, 1.5, 3.0])]
    grid, mean, lo, hi = ensemble.mean_curve(curves, n=4)
    assert grid == [0.0, 0.25, 0.5, 0.75, 1.0]
    assert mean == pytest.approx([2 * x for x in grid], rel=1e-12)
    assert lo == pytest.approx(grid, rel=1e-12)
    assert hi == pytest.approx([3 * x for x in grid], rel=1e-12)


def test_spread_on_the_common_range():
    # 1 − x on 0 … 1 and 1 − x/2 on 0 … 2: apart by x/2, most (0.5) at the common end x = 1
    branches = [([0.0, 1.0], [1.0, 0.0]), ([0.0, 2.0], [1.0, 0.0])]
    diff, xmax = ensemble.spread_on_common_range(branches, scale=2.0, n=10)
    assert xmax == 1.0
    assert diff == pytest.approx(0.25, rel=1e-12)


def test_max_spread_and_where():
    # 1 − x on 0 … 1, 1 − x/2 on 0 … 2, 1.2 on 0 … 0.5: up to 0.5 the spread is 1.2 − (1 − x), 0.7 at
    # x = 0.5; beyond, only the first two: x/2, at most 0.5 (x = 1); beyond 1 one curve alone
    curves = [([0.0, 1.0], [1.0, 0.0]), ([0.0, 2.0], [1.0, 0.0]), ([0.0, 0.5], [1.2, 1.2])]
    grid = [0.1 * k for k in range(21)]
    worst, at = ensemble.max_spread(curves, grid, scale=2.0)
    assert worst == pytest.approx(0.35, rel=1e-12)
    assert at == pytest.approx(0.5, rel=1e-12)
    assert ensemble.max_spread(curves[:1], grid, 1.0) == (0.0, None)


def test_seed_means_only_where_every_seed_reaches():
    group = [([0.0, 1.0], [1.0, 0.0]), ([0.0, 2.0], [1.0, 0.0])]
    (x, y), = ensemble.seed_mean_curves([group], [0.0, 0.5, 1.0, 1.5])
    assert x == [0.0, 0.5, 1.0]
    assert y == pytest.approx([1.0, 0.625, 0.25], rel=1e-12)  # mean of 1 − x and 1 − x/2


def test_bootstrap_of_identical_seeds_has_no_spread_beyond_the_means():
    curves = {"a": [([0.0, 1.0], [1.0, 0.0])] * 3, "b": [([0.0, 1.0], [1.0, 0.5])] * 2}
    grid = [0.0, 0.5, 1.0]
    tables = ensemble.sample_on_grid(curves, grid)
    assert tables["b"][0] == [1.0, 0.75, 0.5]
    boot = ensemble.bootstrap_spread(tables, 1.0, len(grid), 20, random.Random(1))
    assert boot == [0.5] * 20  # every resample is the same two curves: 0.5 apart at x = 1
