# exit: 3
# message: bad.yaml:5: include: given twice \(first at line 3\)
include: ["@BAD@/duplicate_key.yaml"]
mesh: {file: "@MESH@"}
include: ["@BAD@/duplicate_key.yaml"]
output: {run_dir: "@OUT@/run"}
time: {end: 0.001}
