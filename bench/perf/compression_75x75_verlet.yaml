# Copy of compression_75x75.yaml with integrator.scheme: verlet (issue 9 §5: both integrator paths).
# Profiling scene (issue 9 §1, §5): the paper's §5 compression sample,
# 75 × 75 cm², ≈5,500 particles, ≈16,500 interfaces with the §4 parameter set,
# compressed by the top boundary row (velocity ramp), bottom row fixed in y
# (unrestricted platens: free sideways, one particle pinned in x below).
#   build/perf/bin/dem-mesh  --config configs/mesh/plate_75x75.yaml
#   build/perf/bin/dem-solve --config bench/perf/compression_75x75.yaml --force
# The stage profile is printed at the end of the run.
mesh:
  file: ../../out/mesh/plate_75x75.vtp
material:
  density: 2500
contact:
  stiffness: 1.0e9          # E_p, paper: 100 kN/cm²
  damping_normal: 0.0
  damping_tangential: 0.0
  friction: 0.0
gravity: [0.0, 0.0]
integrator:
  scheme: verlet
time:
  dt: 5.0e-7                # s, the paper's step
  end: 0.001                # s (2000 steps; a profile, not a whole test)
output:
  run_dir: ../../out/perf/compression_75x75
  history_every: 100
  progress: false
bonds:
  model: interface
  n_ip: 8
  interface:
    stiffness_reading: whole_bond
    k_n: 1.2e10
    k_t: 3.6e9
    sigma_n_max: 1.2e6
    sigma_t_max: 1.2e6
    gamma: 10.0
    phi: 26.6
    psi: 0.0
    G_fn: 59.4
    G_ft: 298.0
    scatter: 0.10
    scatter_mode: same
groups:
  - name: bottom
    select: side
    side: bottom
    y: {mode: fixed}
  - name: top
    select: side
    side: top
    y: {mode: velocity, velocity: -0.075, ramp_time: 0.0005}   # strain rate 0.1 1/s
