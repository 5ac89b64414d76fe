# The paper's integrator for configs/tests/tension_40x40_hinged.yaml: Gear 6 at Δt = 5e-7 s, no particle damping,
# the loading as written (D'Addetta & Ramm 2006, §2 and §4.4; docs/time-to-solution.md). Every
# uniaxial number documented before issue 20 was measured with these settings.
include: [../tension_40x40_hinged.yaml, ../../settings/paper.yaml]
output:
  run_dir: ../../../out/uniaxial/paper/tension_40x40_hinged
