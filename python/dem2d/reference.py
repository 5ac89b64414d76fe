"""Reference curves and the paper's numbers the analysis compares against.

Hordijk's softening curve (Cornelissen, Hordijk & Reinhardt 1986), as in the model notes §4:

    σ/f_t = (1 + (c1·w/w_c)³)·exp(−c2·w/w_c) − (w/w_c)·(1 + c1³)·exp(−c2),   c1 = 3, c2 = 6.93,

with the critical opening w_c = 5.136 G_F / f_t (G_F in N/m = J/m², f_t in Pa, w_c in m), which
makes the area under the curve G_F.
"""
import math

HORDIJK_C1 = 3.0
HORDIJK_C2 = 6.93

# The §4 interface parameter set (configs/materials/paper-s4-interface.yaml; paper §4): normal
# fracture energy G_f,n (J/m² = N/m) and mean normal strength σ_n^max (Pa).
PAPER_S4_G_FN = 59.4
PAPER_S4_SIGMA_N_MAX = 1.2e6


def hordijk(w_over_wc):
    """Hordijk's σ/f_t at the normalised opening w/w_c (1 at 0; 0 at 1)."""
    c1, c2, x = HORDIJK_C1, HORDIJK_C2, w_over_wc
    return (1 + (c1 * x) ** 3) * math.exp(-c2 * x) - x * (1 + c1 ** 3) * math.exp(-c2)


def hordijk_critical_opening(fracture_energy, tensile_strength):
    """w_c = 5.136 G_F / f_t (m), from G_F (N/m) and f_t (Pa)."""
    return 5.136 * fracture_energy / tensile_strength
