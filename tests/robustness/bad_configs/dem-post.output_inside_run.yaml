# exit: 3
# message: bad.yaml:4: output_dir: .* is, contains or lies inside the run
runs: ["@RUN@"]
output_dir: "@RUN@/snapshots/post"
