#!/usr/bin/env bash
# Runs the stage profiles of bench_perf on the 75 × 75 cm² compression sample
# (before the peak, and from a snapshot past the peak: step 40,000, 117 contacts) with 1 and
# 2 threads and both OpenMP wait policies, for the gear6 and the verlet copy of the scene;
# writes bench/perf/results_threads.csv (results.csv keeps the dated before/after rows).
#   bench/perf/run_bench.sh [BUILD_DIR] [SNAPSHOT]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build/perf}
snap=${2:-$root/out/perf/compression_full/snapshots/step_0000040000.dsnap}
bench=$build/bench/perf/bench_perf
# Both integrator paths (the scene with gear6, and its copy with verlet; the scene column tells them apart).
cfgs="bench/perf/compression_75x75.yaml bench/perf/compression_75x75_verlet.yaml"
out=$root/bench/perf/results_threads.csv
tmp=$(mktemp)
cd "$root"
{
  echo "# bench/perf/run_bench.sh: bench_perf stage profiles (us per step, minimum over 5 blocks of 300 steps; yielding: 3 of 200)"
  echo "# machine: $(scripts/machine-info.sh)"
  echo "# load average before: $(cut -d' ' -f1-3 /proc/loadavg); $(date -u +%Y-%m-%dT%H:%MZ)"
  echo "state,wait_policy,scene,particles,bonds,threads,steps,stage,value"
  for cfg in $cfgs; do
  for state in start yielding; do
    for policy in passive active; do
      for threads in 1 2; do
        if [ "$state" = yielding ]; then
          [ -f "$snap" ] || continue
          # A snapshot of another bond-state format is refused (bench_perf says why): noted, not fatal.
          BENCH_PERF_SNAPSHOT=$snap OMP_WAIT_POLICY=$policy "$bench" $cfg $threads 3 200 2>&1 | sed "s/^/$state,$policy,/" || true
        else
          OMP_WAIT_POLICY=$policy "$bench" $cfg $threads 5 300 | sed "s/^/$state,$policy,/"
        fi
      done
    done
  done
  done
  echo "# load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
} > "$tmp"
mv "$tmp" "$out"
