"""Hordijk's curve against its closed form at known points, and w_c."""
import math

import pytest

from dem2d.reference import PAPER_S4_G_FN, PAPER_S4_SIGMA_N_MAX, hordijk, hordijk_critical_opening


def test_ends():
    assert hordijk(0.0) == 1.0
    # at w = w_c both terms are 28·exp(-6.93): zero up to rounding of a 1e-2 sized difference
    assert hordijk(1.0) == pytest.approx(0.0, abs=1e-15)


def test_closed_form_at_half_the_critical_opening():
    # (1 + 1.5³)·e^(-3.465) − 0.5·28·e^(-6.93) = 4.375·e^(-3.465) − 14·e^(-6.93)
    assert hordijk(0.5) == pytest.approx(4.375 * math.exp(-3.465) - 14.0 * math.exp(-6.93), rel=1e-14)


def test_the_values_docs_uniaxial_quotes():
    # docs/uniaxial.md, "Hordijk": 0.708, 0.511, 0.299, 0.123 at w/w_c = 0.05, 0.1, 0.2, 0.5 (3 digits)
    for x, want in ((0.05, 0.708), (0.1, 0.511), (0.2, 0.299), (0.5, 0.123)):
        assert hordijk(x) == pytest.approx(want, abs=5e-4)


def test_area_is_one_over_5_136():
    # w_c = 5.136 G_F/f_t makes ∫σ dw = G_F, i.e. ∫₀¹ hordijk = 1/5.136 (5.136 has 4 digits: 1e-4)
    n = 20000
    area = sum(hordijk((i + 0.5) / n) for i in range(n)) / n  # midpoint rule, error ~1e-9 here
    assert area == pytest.approx(1 / 5.136, rel=1e-4)


def test_critical_opening_of_the_paper_s4_material():
    # 5.136 · 59.4 N/m / 1.2 MPa = 254.2 µm
    assert hordijk_critical_opening(PAPER_S4_G_FN, PAPER_S4_SIGMA_N_MAX) == pytest.approx(254.232e-6, rel=1e-6)
