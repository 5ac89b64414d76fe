# Paper §4.4.2 / issue 5: uniaxial compression of the 40 cm × 40 cm plate with a platen
# friction in between the two limits: Coulomb μ = 0.2 between platen and boundary
# particles, rotation free (unrestricted: boundary particles free sideways and in rotation, teflon/brush
# platens; restricted: sideways motion and rotation fixed, high-friction platens),
# the §4 parameter set as in tension; docs/uniaxial.md.
#   dem-mesh --config configs/mesh/plate_40x40.yaml
#   dem-solve --config configs/tests/compression_40x40_friction.yaml
include: [../materials/paper-s4-interface.yaml]
mesh:
  file: ../../out/mesh/plate_40x40.vtp
material:
  density: 2500          # kg/m³
contact:
  stiffness: 1.0e9       # Pa (paper: E_p = 100 kN/cm²): particles meeting again after their bonds broke
  friction: 0.0          # μ = 0: §4.4.1 sets damping and friction to zero, §4.4.2 uses "the same
                         # parameter set" (and §5.2.1 again μ = 0); one rule for tests and studies
gravity: [0.0, 0.0]
# Integrator: the default velocity Verlet at 1.4 × its estimated Δt_crit (docs/time-to-solution.md);
# the paper's Gear 6 at 5e-7 s: configs/tests/paper/.
time:
  end: 0.12              # s
uniaxial:
  enabled: true
  load: compression
  drive: symmetric
  platen: friction
  platen_friction: 0.2   # steel platen on concrete, dry: μ ≈ 0.2 (teflon ≈ 0.02: unrestricted, glued: restricted)
  strain_rate: 0.05      # 1/s, as in tension
  ramp_time: 1.0e-3      # s
  stop_strain: -5.0e-3   # well past the peak
  stop_stress_fraction: 0.3    # the sudden breakdown after the peak
  gauge_length: 0.05
loading:                 # adaptive loading rate (docs/time-to-solution.md): up to 10 × the written
  rate_control: kinetic_share   # rate while the fluctuating kinetic energy stays below 1e-4 of the
  kinetic_target: 1.0e-4   # stored elastic energy and no bond detaches; the written rate otherwise
  max_factor: 10.0
output:
  run_dir: ../../out/uniaxial/compression_40x40_friction
  history_every: 100
  snapshot_every: 2000
