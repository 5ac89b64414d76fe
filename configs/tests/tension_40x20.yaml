# Paper §4.4.1, plate ② (40 cm × 20 cm, 800 particles of 1 cm²): uniaxial tension with
# the §4 parameter set (configs/materials/paper-s4-interface.yaml); docs/uniaxial.md.
#   dem-mesh --config configs/mesh/plate_40x20.yaml
#   dem-solve --config configs/tests/tension_40x20.yaml
include: [../materials/paper-s4-interface.yaml]
mesh:
  file: ../../out/mesh/plate_40x20.vtp
material:
  density: 2500          # kg/m³ (paper: 2.5 g/cm³)
contact:
  stiffness: 1.0e9       # Pa (paper: E_p = 100 kN/cm²); no contact damping given in §4
gravity: [0.0, 0.0]      # off for the plate tests
# Integrator: the default velocity Verlet at 1.4 × its estimated Δt_crit (3.2 × fewer steps than
# the paper's Gear 6 at 5e-7 s; plate ④: peak within 1.2e-4, σ–Δw within 1e-3 σ_peak,
# docs/time-to-solution.md). The paper's settings: configs/tests/paper/ (docs/time-to-solution.md).
time:
  end: 0.15              # s; a stop condition normally ends the run first
uniaxial:
  enabled: true
  load: tension
  drive: symmetric       # top and bottom rows move apart, each at half the velocity
  platen: unrestricted
  strain_rate: 0.025     # 1/s: halving it changes the peak by < 1 % and the post-peak stress-Δw
                         # curve by < 0.05 σ_peak (measured 0.043 for ④, ≤ 0.015 for ⑤ ⑥); 0.05 is quasi-static before the peak only (docs/uniaxial.md)
  ramp_time: 2.0e-3      # s: linear velocity ramp (paper's ref. [33]), scaled with the rate
  stop_stress_fraction: 0.1    # stop when the stress has fallen to 10 % of its peak (w/w_c ≈ 0.5 on Hordijk)
  gauge_length: 0.05     # m, l_me = 5 cm
output:
  run_dir: ../../out/uniaxial/tension_40x20
  history_every: 100
  snapshot_every: 4000
