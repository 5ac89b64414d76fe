#!/usr/bin/env bash
# bench_perf before and after a refactor (issue 21: "bench_perf within 2 %"),
# in two states of the §5 compression of sample s1 that same_bytes.sh runs:
# its start and its snapshot at step 18,000 (8,763 intact, 7,159 yielding,
# 84 broken bonds). Alternates A and B REPS times, one thread, thread CPU time
# (BENCH_PERF_CPU=1), 5 blocks of 200 steps, and prints the minima of the
# bonds stage and the total (µs per step) — the VM's speed drifts 20–30 %, so
# only alternated minima compare. SIMD: the CPU's widest path unless DEM_SIMD
# caps it. For a count that does not drift, run the same bench_perf under
# `valgrind --tool=callgrind` for 50 and 150 steps and divide the difference
# by 100 (valgrind has no AVX-512: it measures the AVX2 path).
#   bench/refactor/perf_ab.sh A_BENCH_PERF B_BENCH_PERF SAME_BYTES_OUT [REPS]
set -euo pipefail
a=$1 b=$2 out=$3 reps=${4:-12}
run=$out/${DEM_SIMD:-avx512}/s5_compression_s1
[ -d "$run" ] || run=$(ls -d "$out"/*/s5_compression_s1 | head -1)
snap=$run/snapshots/step_0000018000.dsnap
for rep in $(seq 1 "$reps"); do
  for v in A B; do
    bin=$a; [ $v = B ] && bin=$b
    BENCH_PERF_SNAPSHOT=$snap BENCH_PERF_CPU=1 "$bin" "$run/config.yaml" 1 5 200 2>/dev/null |
      awk -F, -v v=$v '$6=="bonds"||$6=="total"{print "yield18000," v "," $6 "," $7}'
    BENCH_PERF_CPU=1 "$bin" "$run/config.yaml" 1 5 200 2>/dev/null |
      awk -F, -v v=$v '$6=="bonds"||$6=="total"{print "start," v "," $6 "," $7}'
  done
done | awk -F, '{k=$1 "," $2 "," $3; if (!(k in m) || $4 < m[k]) m[k] = $4} END {for (k in m) print k "," m[k]}' | sort
