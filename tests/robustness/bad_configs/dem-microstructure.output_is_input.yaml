# exit: 3
# message: bad.yaml:5: output.mesh: is the input mesh
# args: --force
input: {mesh: "@MESH@"}
output: {mesh: "@MESH@"}
