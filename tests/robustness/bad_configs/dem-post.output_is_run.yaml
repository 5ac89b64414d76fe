# exit: 3
# message: bad.yaml:5: output_dir: .* is, contains or lies inside the run
# args: --force
runs: ["@RUN@"]
output_dir: "@RUN@"
