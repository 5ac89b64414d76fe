"""The three interpolation rules, inside and outside the data."""
import math

from dem2d import curves


def test_interpolate_nan_outside():
    v = curves.interpolate([0.0, 1.0, 2.0], [0.0, 10.0, 0.0], [-0.5, 0.0, 0.25, 1.5, 2.0, 2.5])
    assert math.isnan(v[0]) and math.isnan(v[-1])
    assert v[1:5] == [0.0, 2.5, 5.0, 0.0]


def test_monotone_in_x_is_the_running_maximum():
    assert curves.monotone_in_x([0, 2, 1, 3], [5, 6, 7, 8]) == ([0, 2, 2, 3], [5, 6, 7, 8])


def test_crossing_on_a_falling_abscissa_takes_the_first_bracket():
    # x falls 3 → 1 then rises again to 3: x = 2 is first crossed on the first segment
    assert curves.crossing([3.0, 1.0, 3.0], [0.0, 1.0, 2.0], 2.0) == 0.5
    assert curves.crossing([3.0, 1.0], [0.0, 1.0], 5.0) is None


def test_interpolate_clamped():
    xs, ys = [0.0, 1.0, 2.0, 4.0], [0.0, 1.0, 4.0, 16.0]
    assert curves.interpolate_clamped(xs, ys, -1.0) == 0.0
    assert curves.interpolate_clamped(xs, ys, 5.0) == 16.0
    assert curves.interpolate_clamped(xs, ys, 3.0) == 10.0
