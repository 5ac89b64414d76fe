# Beam-enhanced bonds (paper §3; Kun & Herrmann 1996; D'Addetta, Kun & Ramm 2002):
# the model's default parameter set, in SI. See docs/beams.md for the meaning
# of every key. The paper (D'Addetta & Ramm 2006) gives no beam parameters; these
# are calibrated against its §4 interface set so that the two bond models can be
# compared on the same specimen (same elastic axial stiffness, same tensile
# strain at first failure).
# Time step: the critical-step estimate is not conservative for beams (their bending couples
# rotation and translation): velocity Verlet at the default 1.4 × the estimate blows up on the
# 20 × 20 cm plate at step 36, 1.0 runs there and on the 40 × 40 plate; use time.dt_fraction ≤ 1.0, or the paper's Gear 6 at 5e-7 s as the
# beams-vs-interfaces study does (docs/time-to-solution.md).
bonds:
  model: beam
  beam:
    E: 1.2e10                 # Pa; E·b/l = 1.2e10 N/m² = the §4 interface k_n (1200 kN/cm²) when b = l
    nu: 0.2                   # 1; G = E/(2(1+nu)) = 5.0e9 Pa
    G: 0.0                    # Pa; 0: from nu
    shear_factor: 0.8333333333333334  # 1; 5/6, rectangular section
    width_factor: 1.0         # 1; beam width = length of the shared edge
    eps_th: 1.0e-4            # 1; = sigma_n^max/E = 1.2e6/1.2e10: the §4 tensile strength reached in pure stretching
    theta_th: 1.0e-3          # rad; end-rotation threshold
    break_in_compression: true
    threshold_distribution: fixed
    scatter: 0.0
    weibull_modulus: 6.0
