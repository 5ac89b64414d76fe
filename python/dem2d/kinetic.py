"""The fluctuating kinetic share of a state (docs/time-to-solution.md), as dem-solve's load-rate
controller and quasi-static check compute it (libdem/scene/load_rate_controller.cpp):

    q = KE_f / E_stored,   KE_f = KE − KE of the mass-weighted best affine fit of the velocities,

the kinetic energy with rotations (J/m) less the part a homogeneous deformation rate and a mean
drift carry, over the elastic energy stored in bonds and contacts. Needs numpy (python3-numpy).
"""


def fluctuating_kinetic_share(snap, stored):
    """q of a snapshot (snapshot.read_snapshot) with the stored elastic energy `stored` (J/m)."""
    import numpy as np
    n = len(snap["mass"])
    m = np.array(snap["mass"])
    x = np.array(snap["derivative_0"])
    v = np.array(snap["derivative_1"])
    pos = np.stack([x[:n], x[n:2 * n]], 1)
    vel = np.stack([v[:n], v[n:2 * n]], 1)
    mt = m.sum()
    centre = (m[:, None] * pos).sum(0) / mt
    mean_v = (m[:, None] * vel).sum(0) / mt
    d, u = pos - centre, vel - mean_v
    a = (m[:, None, None] * d[:, :, None] * d[:, None, :]).sum(0)
    b = (m[:, None, None] * u[:, :, None] * d[:, None, :]).sum(0)
    g = b @ np.linalg.inv(a)
    ke = 0.5 * (m * (vel ** 2).sum(1)).sum() + 0.5 * (np.array(snap["inertia"]) * v[2 * n:] ** 2).sum()
    affine = 0.5 * mt * (mean_v ** 2).sum() + 0.5 * np.trace(g @ b.T)
    return (ke - affine) / stored
