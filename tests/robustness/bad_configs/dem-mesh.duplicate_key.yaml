# exit: 3
# message: bad.yaml:6: domain.width: given twice \(first at line 5\)
output: {file: "@OUT@/mesh.vtp"}
domain:
  width: 0.4
  width: 0.2
