#!/bin/bash
# A/B of two bench_perf binaries in the real §5 compression test's own states (docs/performance.md,
# "Session 4"): for each snapshot of RUN, REPS alternating runs of A and B, one thread, 5 × 400
# steps; prints state, binary, load, stage and µs/step (or steps/s) as CSV; take the minima.
#   bench/perf/ab_real_states.sh A_BENCH_PERF B_BENCH_PERF RUN [REPS]
# RUN: dem-solve --config bench/accuracy/compression_75x75.yaml --set uniaxial.strain_rate=0.05 \
#        --set output.snapshot_every=2000 --set time.end=0.045 --set output.run_dir=RUN --force
set -euo pipefail
cd "$(dirname "$0")/../.."
A=$1 B=$2 RUN=$3 REPS=${4:-3}
echo "rep,step,binary,load,stage,value"
for rep in $(seq 1 "$REPS"); do
  for snap in "$RUN"/snapshots/step_*.dsnap; do
    step=$(basename "$snap" .dsnap | sed 's/step_0*//')
    for v in A B; do
      bin=$A; [ $v = B ] && bin=$B
      load=$(cut -d' ' -f1 /proc/loadavg)
      BENCH_PERF_SNAPSHOT=$snap "$bin" bench/accuracy/compression_75x75.yaml 1 5 400 uniaxial.strain_rate=0.05 2>&1 |
        awk -F, -v r="$rep" -v s="$step" -v v="$v" -v l="$load" '$6 ~ /^(bonds|total|steps_per_s)$/ {print r "," s "," v "," l "," $6 "," $7}'
    done
  done
done
