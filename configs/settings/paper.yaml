# The paper's integrator and loading (D'Addetta & Ramm 2006, §2: the 6-value Gear
# predictor-corrector; Δt = 5e-7 s; no damping of the particles; the strain rate as written).
# Included last by configs/tests/paper/*.yaml; docs/time-to-solution.md.
integrator:
  scheme: gear6
time:
  dt: 5.0e-7             # s
damping:
  local: 0.0
  viscous: 0.0
loading:
  rate_control: "off"
