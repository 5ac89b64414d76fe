# exit: 3
# message: bad_files/duplicate_key.yaml:5: contact.friction: given twice \(first at line 4\)
include: ["@BAD@/duplicate_key.yaml"]
mesh: {file: "@MESH@"}
output: {run_dir: "@OUT@/run"}
time: {end: 0.001}
