#!/usr/bin/env bash
# Every tool's --print-default-config is accepted back by the same tool once
# its required inputs are given (issue 26 §6, issue 21 §4): the four tools
# chained on their own printed defaults, with only the inputs and outputs set.
#   printed_defaults.sh BIN_DIR WORK_DIR
set -euo pipefail
bin=$1 work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work"
for t in dem-mesh dem-microstructure dem-solve dem-post; do "$bin/$t" --print-default-config > "$t.yaml"; done
run() { "$@" > log.txt 2>&1 || { echo "refused: $*"; cat log.txt; exit 1; }; }
run "$bin/dem-mesh" --config dem-mesh.yaml --set output.file=mesh.vtp
run "$bin/dem-microstructure" --config dem-microstructure.yaml --set input.mesh=mesh.vtp --set output.mesh=micro.vtp
run "$bin/dem-solve" --config dem-solve.yaml --set mesh.file=micro.vtp --set time.end=1e-4 --set output.run_dir=run
run "$bin/dem-post" --config dem-post.yaml --set runs=[run] --set output_dir=post
# A required input left as printed (empty) is still refused, naming the key.
if "$bin/dem-solve" --config dem-solve.yaml --set time.end=1e-4 --set output.run_dir=run2 2> err.txt; then
  echo "dem-solve ran without mesh.file"; exit 1
fi
grep -q "mesh.file: required key is missing" err.txt || { echo "unexpected message:"; cat err.txt; exit 1; }
[[ ! -e run2 ]] || { echo "run2 written despite the error"; exit 1; }
echo "printed defaults: all four accepted back"
