# exit: 3
# message: bad.yaml:7: time.end: given twice \(first at line 5\)
mesh: {file: "@MESH@"}
output: {run_dir: "@OUT@/run"}
time: {end: 0.001}
contact: {friction: 0.5}
time: {end: 0.002}
