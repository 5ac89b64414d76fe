# Plate 40 cm × 30 cm of configs/tests/tension_40x30.yaml between hinged platens: the boundary rows
# glued (x and rotation fixed) to rigid platens that turn freely about the rows' mass centres
# (uniaxial.platen_rotation = free, docs/uniaxial.md "Hinged platens"). The paper's rows do not
# turn; with them about half the taller plates crack twice from opposite sides, with these one
# crack runs across (docs/uniaxial.md, "Twenty seeds between hinged platens").
#   dem-mesh --config configs/mesh/plate_40x30.yaml
#   dem-solve --config configs/tests/tension_40x30_hinged.yaml
include: [tension_40x30.yaml]
uniaxial:
  platen: restricted
  platen_rotation: free
output:
  run_dir: ../../out/uniaxial/tension_40x30_hinged
