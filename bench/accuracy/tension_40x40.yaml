# Work-precision scene (issue 9 §1), tension: the §4 plate ④ of configs/tests/tension_40x40.yaml
# (40 × 40 cm², 1600 particles of 1 cm², §4 interface parameters, 10 % scatter), strain-driven
# symmetric tension at 0.05 1/s to 10 % of the peak stress. Integrator and Δt are NOT set here:
# each run of bench/accuracy/work_precision.py sets them (or leaves the defaults of scene_config).
#   dem-mesh --config configs/mesh/plate_40x40.yaml
#   /usr/bin/python3 bench/accuracy/work_precision.py tension [BUILD_DIR]
include: [../../configs/materials/paper-s4-interface.yaml]
mesh:
  file: ../../out/mesh/plate_40x40.vtp
material:
  density: 2500
contact:
  stiffness: 1.0e9
gravity: [0.0, 0.0]
time:
  end: 0.06              # s; the stress stop ends the run first (≈ 0.0117 s)
uniaxial:
  enabled: true
  load: tension
  drive: symmetric
  platen: unrestricted
  strain_rate: 0.05      # 1/s, as configs/tests/tension_40x40.yaml
  ramp_time: 1.0e-3
  stop_stress_fraction: 0.1
  gauge_length: 0.05
output:
  run_dir: ../../out/accuracy/tension_40x40
  history_every: 100     # the sweep sets it per run for a fixed time between rows
  progress: false
