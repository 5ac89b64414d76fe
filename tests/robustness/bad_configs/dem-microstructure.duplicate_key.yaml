# exit: 3
# message: bad.yaml:8: overlay.macro_count: given twice \(first at line 6\)
input: {mesh: "@MESH@"}
output: {mesh: "@OUT@/micro.vtp"}
overlay:
  macro_count: 4
overlay:
  macro_count: 5
