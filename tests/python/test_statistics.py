"""Coefficient of variation and its interval (normal theory, Wilson–Hilferty), standard error."""
import math
import random

import pytest

from dem2d import statistics

PEAKS7 = [18.40, 18.97, 20.20, 21.89, 25.04, 25.55, 25.56]  # MPa, the §5.2.1 seeds' scale


def test_coefficient_of_variation_by_hand():
    # 1, 2, 3, 4: mean 2.5, s = √(5/3)
    assert statistics.coefficient_of_variation([1.0, 2.0, 3.0, 4.0]) == pytest.approx(math.sqrt(5 / 3) / 2.5, rel=1e-14)
    assert statistics.coefficient_of_variation([7.0]) == 0.0


def test_standard_error_of_the_mean():
    assert statistics.standard_error_of_mean([1.0, 2.0, 3.0, 4.0]) == pytest.approx(math.sqrt(5 / 3) / 2, rel=1e-14)


@pytest.mark.parametrize("n, chi2_95, chi2_05", [(7, 12.592, 1.635), (14, 22.362, 5.892)])
def test_cv_interval_against_the_chi2_tables(n, chi2_95, chi2_05):
    # tabulated χ² quantiles for n − 1 = 6 and 13 degrees of freedom; the docstring claims 1 %
    values = PEAKS7 if n == 7 else PEAKS7 + [v * 1.1 for v in PEAKS7]
    cv = statistics.coefficient_of_variation(values)
    lo, hi = statistics.cv_interval(values)
    assert lo / cv == pytest.approx(math.sqrt((n - 1) / chi2_95), rel=0.01)
    assert hi / cv == pytest.approx(math.sqrt((n - 1) / chi2_05), rel=0.01)


def test_mean_range_of_two_normals():
    # E|z1 − z2| = 2/√π = 1.128; the standard error of 20000 draws is 0.006: 5 of them
    r = statistics.mean_range_of_normals(2, 20000, random.Random(1))
    assert r == pytest.approx(2 / math.sqrt(math.pi), abs=0.03)
