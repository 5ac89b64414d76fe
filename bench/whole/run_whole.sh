#!/bin/bash
# Issue 9 §5, the whole compression test of the §5 sample (75 × 75 cm², 5,501 particles):
# the rate check (0.08 vs 0.04 1/s: the peak must move by ≤ 1 %) and the timed whole test at
# 0.08 1/s to twice the peak strain on 1 and 2 threads. Appends rows to bench/whole/results.csv
# with the commit, the date and the load average.
#   bench/whole/run_whole.sh [BUILD_DIR]        (default build/perf; needs out/mesh/plate_75x75.vtp)
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=${1:-build/perf}
BIN=$BUILD/bench/whole/bench_whole
CFG=bench/accuracy/compression_75x75.yaml
OUT=bench/whole/results.csv
[ -f "$OUT" ] || echo "commit,date,load,policy,config,threads,segment,steps,wall_s,cpu_s,steps_per_s_wall,rate,peak_Pa,peak_strain" > "$OUT"
run() { # rate threads policy
  local load commit res
  load=$(cut -d' ' -f1 /proc/loadavg)
  commit=$(git rev-parse --short HEAD)
  res=$(OMP_WAIT_POLICY=$3 "$BIN" $CFG "$2" uniaxial.strain_rate=$1 uniaxial.stop_strain=-2.85e-3)
  local peak strain
  peak=$(echo "$res" | sed -n 's/^# peak stress \([^ ]*\) Pa.*/\1/p')
  strain=$(echo "$res" | sed -n 's/.*(strain \([^)]*\)).*/\1/p')
  echo "$res" | grep -v '^config\|^#' | while read -r line; do
    echo "$commit,$(date -u +%FT%TZ),$load,$3,$line,$1,$peak,$strain" >> "$OUT"
  done
  echo "rate $1, $2 thread(s), $3: $(echo "$res" | grep ',whole,' | cut -d, -f4-) peak $peak Pa"
}
run 0.04 1 passive
run 0.08 1 passive
run 0.08 2 passive
run 0.08 2 active
