# exit: 3
# message: bad.yaml:5: output.summary: is the same file as output.mesh
# args: --force
input: {mesh: "@MESH@"}
output: {mesh: "@OUT@/micro.vtp", summary: "@OUT@/./micro.vtp"}
