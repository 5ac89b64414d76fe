# exit: 3
# message: bad.yaml:7: damping.local: particle damping changes a dynamic answer
mesh: {file: "@MESH@"}
time: {end: 0.001}
output: {run_dir: "@OUT@/run"}
damping:
  local: 0.3
