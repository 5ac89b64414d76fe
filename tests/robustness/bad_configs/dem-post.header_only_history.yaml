# exit: 4
# message: header_only_run/history.csv: has no data rows
runs: ["@BAD@/header_only_run"]
output_dir: "@OUT@/post"
