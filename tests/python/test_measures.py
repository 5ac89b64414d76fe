"""Curve measures on a piecewise-linear stress–strain curve whose every number is known by hand.

    strain [1e-4]:  0    1    2    3    4    5    6
    stress [MPa]:   0    2    3    2.7  1.8  0.9  0.3      peak 3 MPa at 2e-4 (row 2)
"""
import math

import pytest

from dem2d import measures

E = [0.0, 1e-4, 2e-4, 3e-4, 4e-4, 5e-4, 6e-4]
S = [0.0, 2e6, 3e6, 2.7e6, 1.8e6, 0.9e6, 0.3e6]
REL = 1e-12  # every expected value below is a short sum or ratio of these numbers: rounding only


def test_peak():
    assert measures.peak_index(S) == 2
    assert measures.peak_index([1.0, 3.0, 3.0, 2.0]) == 1  # the first of equal maxima


def test_initial_slope_is_the_secant_where_the_stress_first_reaches_the_fraction():
    assert measures.initial_slope(E, S) == pytest.approx(2e6 / 1e-4, rel=REL)  # 0.3 σ_peak reached at row 1: 20 GPa
    assert measures.initial_slope(E, S, 0.7) == pytest.approx(3e6 / 2e-4, rel=REL)  # 2.1 MPa only at row 2: 15 GPa
    assert measures.initial_slope([0.0, 1.0], [0.0, 0.0], 0.3) == 0.0  # never reached
    # the default fraction is the report's 0.3: 0.27 σ_peak at row 1 is not yet enough
    assert measures.initial_slope([0.0, 1.0, 2.0, 3.0], [0.0, 0.27, 0.5, 1.0]) == 0.25
    assert measures.initial_slope_index(E, S, 0.1) == 1


def test_drop_from_the_peak():
    # 0.8 σ_peak = 2.4 MPa: row 3 (2.7) is above, row 4 (1.8) the first below
    assert measures.first_index_below(S, 2, 2.4e6) == 4
    assert measures.first_index_below([3.0, 2.4, 1.2], 0, 2.4) == 2  # strictly below: 2.4 is not
    assert measures.strain_drop_to(E, S, 2, 0.8) == pytest.approx(2e-4, rel=REL)
    assert measures.strain_drop_to(E, S, 2, 0.05) is None
    assert measures.secant_slope_to(E, S, 2, 0.8) == pytest.approx(0.2 * 3e6 / 2e-4, rel=REL)  # 3 GPa
    assert measures.secant_slope_to(E, S, 2, 0.05) is None
    assert measures.softening_ratio(E, S, 2) == pytest.approx(1.0, rel=REL)  # Δε 2e-4 over ε_peak 2e-4
    assert math.isnan(measures.softening_ratio(E, S, 2, 0.05))


def test_post_peak_slope_between_interpolated_crossings():
    # 2.4 MPa on (3e-4, 2.7) - (4e-4, 1.8): ε = 3e-4 + 1e-4/3; 1.2 MPa on (4e-4, 1.8) - (5e-4, 0.9): ε = 4e-4 + 2e-4/3
    e8, e4 = 3e-4 + 1e-4 / 3, 4e-4 + 2e-4 / 3
    assert measures.post_peak_slope(E, S) == pytest.approx((1.2e6 - 2.4e6) / (e4 - e8), rel=1e-9)  # -9 GPa
    assert measures.post_peak_slope(E, S) == pytest.approx(-9e9, rel=1e-9)
    assert math.isnan(measures.post_peak_slope(E, S, 0.8, 0.05))  # never falls to 0.05 σ_peak


def test_compression_taken_positive():
    e, s = measures.compression_positive([-v for v in E], [-v for v in S])
    assert e == E and s == S
    assert measures.is_compression([0.0, -1e-4, -2e-4]) and not measures.is_compression(E)


def test_parabolic_peak_finds_the_vertex_between_rows():
    x = [0.1 * k for k in range(7)]
    y = [1.0 - (v - 0.33) ** 2 for v in x]  # vertex (0.33, 1) between rows 3 and 4
    peak, at = measures.parabolic_peak(x, y)
    assert peak == pytest.approx(1.0, rel=1e-12)
    assert at == pytest.approx(0.33, rel=1e-12)
    assert measures.parabolic_peak(E[:3], S[:3]) == (3e6, 2e-4)  # the peak at the last row: the sample itself


def test_fracture_energy_is_the_area_with_the_opening_made_monotone():
    assert measures.fracture_energy([0.0, 1e-4], [3e6, 0.0]) == pytest.approx(150.0, rel=REL)  # ½·3 MPa·100 µm
    # the opening closes from 100 to 90 µm: that interval adds nothing, 225 + 70 J/m²
    dw, s = [0.0, 1e-4, 0.9e-4, 2e-4], [3e6, 1.5e6, 1.4e6, 0.0]
    assert measures.fracture_energy(dw, s) == pytest.approx(295.0, rel=REL)


def test_ledger_errors():
    h = {"prescribed_work": [0.0, 1e-6, 1.0, 2.0, 4.0], "energy_error": [1e-9, 1e-6, 0.01, -0.03, 0.02]}
    # rows with W > 1e-3 W_max = 4e-3 only: 0.01/1, 0.03/2, 0.02/4 (row 1's 1e-6/1e-6 = 1 is left out)
    assert measures.ledger_error(h) == pytest.approx(0.015, rel=REL)
    assert measures.ledger_error_of_final_work(h) == pytest.approx(0.03 / 4.0, rel=REL)


def test_relative_l2_of_a_curve_ten_percent_high():
    xr = [0.0, 0.5, 1.0, 1.5, 2.0]
    yr = list(xr)
    x, y = [0.0, 1.0, 2.0], [0.0, 1.1, 2.2]
    assert measures.relative_l2_on_points(xr, yr, x, y, 0.0, 2.0) == pytest.approx(0.1, rel=1e-12)
    assert measures.relative_l2_trapezoid(xr, yr, x, y, 0.0, 2.0) == pytest.approx(0.1, rel=1e-12)
    assert math.isnan(measures.relative_l2_on_points(xr, yr, x, y, 0.2, 0.4))  # fewer than two points
