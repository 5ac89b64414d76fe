# Checks of the §4.4 scenes that docs/uniaxial.md reports (they were runs of the retired
# studies/uniaxial/run_study.sh): the rate check — every tension plate, and the unrestricted
# compression, again at half the scene's strain rate to the same stop — and the platen friction
# μ = 0.2 between the unrestricted and restricted platens. The report compares them with the
# tension_size and compression_platens runs of the same OUT. Not in the Makefile's default STUDIES
# (about 1 CPU-minute at full size):
#   make -C studies -j2 VARIANT=full STUDIES="tension_size compression_platens uniaxial_checks" BIN=...
# then `studies/uniaxial/analyse.py OUT` prints the rate check and the friction platen too.
study: uniaxial_checks
title: "§4.4 checks of the scenes: half the strain rate, platen friction"
report: uniaxial_checks
settings:
  # SETTINGS=paper (studies/Makefile): the paper's Gear 6 at 5e-7 s, the loading as written.
  paper:
    solve: {integrator.scheme: gear6, time.dt: 5.0e-7, loading.rate_control: "off"}
post:
  vtk.enabled: false
# The keys of every tension run at half the rate (an anchor used below).
half_rate: &half_rate {uniaxial.strain_rate: 0.0125, uniaxial.ramp_time: 4.0e-3, time.end: 0.3, output.snapshot_every: 0}
specimens:
  # As tension_size's (the compression runs use h40, as compression_platens' plate).
  h10: {mesh: {base: configs/mesh/plate_40x10.yaml}, quick: {mesh: {domain.width: 0.20, domain.height: 0.05}}}
  h20: {mesh: {base: configs/mesh/plate_40x20.yaml}, quick: {mesh: {domain.width: 0.20, domain.height: 0.10}}}
  h30: {mesh: {base: configs/mesh/plate_40x30.yaml}, quick: {mesh: {domain.width: 0.20, domain.height: 0.15}}}
  h40: {mesh: {base: configs/mesh/plate_40x40.yaml}, quick: {mesh: {domain.width: 0.20, domain.height: 0.20}}}
  h64: {mesh: {base: configs/mesh/plate_40x64.yaml}, quick: {mesh: {domain.width: 0.20, domain.height: 0.32}}}
  h72: {mesh: {base: configs/mesh/plate_40x72.yaml}, quick: {mesh: {domain.width: 0.20, domain.height: 0.36}}}
runs:
  # Tension at 0.0125 1/s (the scenes' 0.025 halved), the ramp doubled, twice the time to the stop;
  # quick: half tension_size's quick rate, its gauge.
  h10_half_rate:
    specimen: h10
    label: "① half rate"
    solve: {base: configs/tests/tension_40x10.yaml, set: *half_rate}
    quick: &quick_half {solve: {uniaxial.gauge_length: 0.025, uniaxial.strain_rate: 0.1, uniaxial.ramp_time: 2.0e-3, time.end: 0.02}}
  h20_half_rate:
    specimen: h20
    label: "② half rate"
    solve: {base: configs/tests/tension_40x20.yaml, set: *half_rate}
    quick: *quick_half
  h30_half_rate:
    specimen: h30
    label: "③ half rate"
    solve: {base: configs/tests/tension_40x30.yaml, set: *half_rate}
    quick: *quick_half
  h40_half_rate:
    specimen: h40
    label: "④ half rate"
    solve: {base: configs/tests/tension_40x40.yaml, set: *half_rate}
    quick: *quick_half
  h64_half_rate:
    specimen: h64
    label: "⑤ half rate"
    solve: {base: configs/tests/tension_40x64.yaml, set: *half_rate}
    quick: *quick_half
  h72_half_rate:
    specimen: h72
    label: "⑥ half rate"
    solve: {base: configs/tests/tension_40x72.yaml, set: *half_rate}
    quick: *quick_half
  # Compression of plate ④ with unrestricted platens at 0.025 1/s (the scene's 0.05 halved).
  unrestricted_half_rate:
    specimen: h40
    label: "unrestricted, half rate"
    solve:
      base: configs/tests/compression_40x40_unrestricted.yaml
      set: {contact.friction: 0.0, uniaxial.strain_rate: 0.025, uniaxial.ramp_time: 2.0e-3, time.end: 0.12,
            output.snapshot_every: 0}
    quick:
      solve: {uniaxial.gauge_length: 0.025, uniaxial.strain_rate: 0.25, uniaxial.stop_strain: -5.0e-3, time.end: 0.024}
  # Platen friction μ = 0.2 (configs/tests/compression_40x40_friction.yaml), μ = 0 between
  # particles whose bonds broke, as compression_platens.
  friction:
    specimen: h40
    label: "platen friction μ = 0.2"
    solve:
      base: configs/tests/compression_40x40_friction.yaml
      set: {contact.friction: 0.0}
    quick:
      solve: {uniaxial.gauge_length: 0.025, uniaxial.strain_rate: 0.5, uniaxial.stop_strain: -5.0e-3, time.end: 0.012}
