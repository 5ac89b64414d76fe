# exit: 3
# message: bad.yaml:6: output_dir: given twice \(first at line 4\)
runs: ["@RUN@"]
output_dir: "@OUT@/post"
vtk: {every: 2}
output_dir: "@OUT@/post2"
