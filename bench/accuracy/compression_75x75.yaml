# Work-precision scene (issue 9 §1, §2b), compression: the §5 sample, 75 × 75 cm², 5,501 particles,
# 16,006 interfaces (configs/mesh/plate_75x75.yaml), §4 interface parameters, strain-driven
# symmetric compression between unrestricted platens (as configs/tests/compression_40x40_unrestricted.yaml),
# no friction and no damping (the paper's μ = γ = 0). Integrator and Δt are set per run by
# bench/accuracy/work_precision.py; the strain rate is the sweep's (0.2 1/s: see docs/accuracy.md).
#   dem-mesh --config configs/mesh/plate_75x75.yaml
#   /usr/bin/python3 bench/accuracy/work_precision.py compression [BUILD_DIR]
include: [../../configs/materials/paper-s4-interface.yaml]
mesh:
  file: ../../out/mesh/plate_75x75.vtp
material:
  density: 2500
contact:
  stiffness: 1.0e9
  friction: 0.0          # μ = 0 as in the paper (§4.4, §5.2.1) and configs/tests/compression_40x40_*.yaml
gravity: [0.0, 0.0]
time:
  end: 0.1               # s; the strain stop ends the run first
uniaxial:
  enabled: true
  load: compression
  drive: symmetric
  platen: unrestricted
  strain_rate: 0.2       # 1/s
  ramp_time: 5.0e-4      # s
  stop_strain: -2.6e-3   # about twice the strain at the peak
  gauge_length: 0.05
output:
  run_dir: ../../out/accuracy/compression_75x75
  history_every: 100
  progress: false
