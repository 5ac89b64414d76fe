"""The fluctuating kinetic share: an affine velocity field carries none, a spin all of its energy."""
import pytest

from dem2d.kinetic import fluctuating_kinetic_share

pytest.importorskip("numpy")


def snap(spin):
    # four particles on a skewed quadrilateral, velocities v = G x + c (stretch, shear, drift)
    x = [0.0, 1.0, 1.2, 0.1]
    y = [0.0, 0.1, 1.0, 0.9]
    vx = [0.3 * a + 0.1 * b + 2.0 for a, b in zip(x, y)]
    vy = [-0.2 * a + 0.5 * b - 1.0 for a, b in zip(x, y)]
    return {"mass": [1.0, 2.0, 1.5, 0.5], "inertia": [0.1, 0.2, 0.3, 0.4],
            "derivative_0": x + y + [0.0] * 4, "derivative_1": vx + vy + [0.0, spin, 0.0, 0.0]}


def test_affine_motion_is_not_fluctuation():
    assert fluctuating_kinetic_share(snap(0.0), stored=1.0) == pytest.approx(0.0, abs=1e-13)


def test_a_spin_is_all_fluctuation():
    # ½ I ω² = ½ · 0.2 · 3² = 0.9 J/m over 2 J/m stored
    assert fluctuating_kinetic_share(snap(3.0), stored=2.0) == pytest.approx(0.45, rel=1e-12)
