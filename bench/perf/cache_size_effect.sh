#!/bin/bash
# Does the bond stage pay for its working set falling out of the cache? (docs/performance.md,
# "Session 7"). The same compression scene and rate on the 75 × 75 cm² sample (16,006 bonds,
# ≈ 4–7 MB touched per step) and on the 40 × 40 cm² plate (4,597 bonds, ≈ 1.5 MB), each in a
# state of its own drop with a similar mix of bond paths; REPS alternating runs of 3 × 300
# steps, one thread, CPU time; prints scene, stage, µs/step and ns per bond. Take the minima.
#   bench/perf/cache_size_effect.sh BUILD RUN75 RUN40 [REPS]
# RUN75: dem-solve --config bench/accuracy/compression_75x75.yaml --set uniaxial.strain_rate=0.05 \
#          --set output.snapshot_every=2000 --set time.end=0.045 --set output.run_dir=RUN75 --force
# RUN40: the same with --set mesh.file=$PWD/out/mesh/plate_40x40.vtp --set output.snapshot_every=1000
#          --set output.run_dir=RUN40 (the 40 × 40 peak is at step 16,600; step 18,000 is in its drop)
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=$1 RUN75=$2 RUN40=$3 REPS=${4:-5}
echo "rep,scene,bonds,stage,us_per_step,ns_per_bond"
for rep in $(seq 1 "$REPS"); do
  for scene in 75 40; do
    if [ "$scene" = 75 ]; then snap=$RUN75/snapshots/step_0000020000.dsnap; extra=""; nb=16006
    else snap=$RUN40/snapshots/step_0000018000.dsnap; extra="mesh.file=$PWD/out/mesh/plate_40x40.vtp"; nb=4597; fi
    BENCH_PERF_CPU=1 BENCH_PERF_SNAPSHOT=$snap "$BUILD/bench/perf/bench_perf" bench/accuracy/compression_75x75.yaml \
      1 3 300 uniaxial.strain_rate=0.05 $extra 2>&1 |
      awk -F, -v r="$rep" -v s="$scene" -v n="$nb" '$6 ~ /^(bonds|total)$/ {printf "%s,%s,%s,%s,%s,%.1f\n", r, s, n, $6, $7, 1000 * $7 / n}'
  done
done
