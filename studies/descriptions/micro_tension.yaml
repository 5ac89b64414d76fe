# §5.2.2 tension of the microstructure sample (paper Fig. 12): 75 × 75 cm², 220
# aggregates, aggregate fraction 0.384, §5 parameters, yield stresses scattered
# uniformly by ±10, ±50 and ±90 % about each class's mean; curves normalised by
# the peak. Quick variant: 20 × 20 cm² (400 particles), 16 macro particles.
study: micro_tension
title: "§5.2.2 Microstructure tension, yield-stress dispersion ±10/±50/±90 % (Fig. 12)"
report: micro_tension
defaults:
  # The paper's gear6 with Δt = 5e-7 s blows up with the §5 stiffnesses (aggregate
  # k_n = 2.8 × 2e10 N/m²: dt/dt_crit = 5.6, energy blow-up at step 623 of the quick
  # sample); the scene configs' default velocity Verlet at 1.4 of its estimated limit is
  # stable (docs/accuracy.md), and their adaptive loading rate applies (docs/time-to-solution.md).
  solve:
    base: [configs/tests/tension_40x40.yaml, configs/materials/paper-s5-microstructure.yaml]
    set: {time.end: 0.1}
  quick:
    solve: {uniaxial.strain_rate: 0.5, uniaxial.ramp_time: 5.0e-4, time.end: 0.006}
settings:
  # SETTINGS=paper (studies/Makefile): the settings of this study before issue 20 (the
  # paper's Gear 6 at 5e-7 s is unstable here): Verlet at 0.5 of its limit, the loading as written.
  paper:
    solve: {time.dt_fraction: 0.5, loading.rate_control: "off"}
post:
  vtk.every: 2
  curves.crack_width: rows     # Δw from the top and bottom rows (paper §5)
specimens:
  sample:
    mesh: {base: configs/mesh/plate_75x75.yaml}
    micro: {base: configs/micro/tension.yaml}
    quick: {mesh: {domain.width: 0.20, domain.height: 0.20, particles.count: 400}, micro: {overlay.macro_count: 16}}
runs:
  d10: {specimen: sample, label: "±10 %", params: {scatter: 0.1}, solve: {set: {bonds.interface.scatter: 0.1}}}
  d50: {specimen: sample, label: "±50 %", params: {scatter: 0.5}, solve: {set: {bonds.interface.scatter: 0.5}}}
  d90: {specimen: sample, label: "±90 %", params: {scatter: 0.9}, solve: {set: {bonds.interface.scatter: 0.9}}}
