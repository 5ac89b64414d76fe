# exit: 3
# message: bad.yaml:9: loading.max_change
mesh: {file: "@MESH@"}
time: {end: 0.001}
output: {run_dir: "@OUT@/run"}
run: {regime: quasi_static}
loading:
  rate_control: kinetic_share
  max_change: 5.0
