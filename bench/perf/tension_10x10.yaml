# Reduced tension plate for the work-precision sweep (issue 9 §1): 10 × 10 cm²,
# ≈100 particles of 1 cm², the §4 interface parameters; bottom row fixed in y,
# top row pulled at 0.05 m/s (strain rate 0.5 1/s) after a 0.5 ms ramp.
#   build/perf/bin/dem-mesh --config configs/mesh/plate_40x40.yaml --set domain.width=0.10 \
#       --set domain.height=0.10 --set output.file=out/perf/plate_10x10.vtp --force
# Its sweep script was retired (issue 21) for bench/accuracy/work_precision.py, which runs the
# full-size scenes; the session-1 results stay in work_precision.{csv,png} (docs/performance.md §4).
mesh:
  file: ../../out/perf/plate_10x10.vtp
material:
  density: 2500
contact:
  stiffness: 1.0e9
gravity: [0.0, 0.0]
integrator:
  scheme: gear6
time:
  # Δt: time.dt_fraction (default 0.1) or time.dt, set by each run of the sweep
  end: 0.004               # s: strain 2e-3, past the peak
output:
  run_dir: ../../out/perf/tension_10x10
  history_every: 20
  progress: false
bonds:
  model: interface
  n_ip: 8
  interface:
    scatter: 0.10
groups:
  - name: bottom
    select: side
    side: bottom
    y: {mode: fixed}
  - name: top
    select: side
    side: top
    y: {mode: velocity, velocity: 0.05, ramp_time: 0.0005}
