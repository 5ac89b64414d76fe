#!/bin/sh
# Timings of issue 9 §1 on the current tree (docs/accuracy.md §1.4): the default settings against
# the paper's (Gear 6, Δt = 5e-7 s) on the two work-precision scenes (tension REPEATS times), CPU and
# wall time of the whole dem-solve process, one thread; then the whole compression test of the
# §5 sample to twice the peak strain with the defaults, on 1 and 2 threads.
#   bench/accuracy/timing.sh BUILD_DIR [REPEATS]
set -e
BUILD=${1:?usage: timing.sh BUILD_DIR [REPEATS]}
REPEATS=${2:-2}
HERE=$(cd "$(dirname "$0")" && pwd)
OUT=$HERE/../../out/accuracy/timing
mkdir -p "$OUT"
SOLVE=$BUILD/bin/dem-solve
run() { # name threads args...
  name=$1; threads=$2; shift 2
  /usr/bin/time -f "%e %U %S" -o "$OUT/$name.time" env OMP_NUM_THREADS=$threads nice -n 5 "$SOLVE" --force \
    --set run.threads=$threads --set output.run_dir="$OUT/$name" "$@" > "$OUT/$name.log" 2>&1
  set -- $(cat "$OUT/$name.time")
  steps=$(grep '^profile:' "$OUT/$name.log" | awk '{print $2}')
  banner=$(grep 'dt/dt_crit' "$OUT/$name.log" | sed 's/.*dt = //')
  echo "$name,$threads,$steps,$1,$(echo "$2 + $3" | bc),$(cut -d' ' -f1 /proc/loadavg),$banner"
}
echo "run,threads,steps,wall_s,cpu_s,load1,dt"
for k in $(seq 1 "$REPEATS"); do
  run tension_default_$k 1 --config "$HERE/tension_40x40.yaml"
  run tension_paper_$k 1 --config "$HERE/tension_40x40.yaml" --set integrator.scheme=gear6 --set time.dt=5e-7
done
# Compression to 1.3e-3 (before the peak), twice.
for k in 1 2; do
  run compression_default_$k 1 --config "$HERE/compression_75x75.yaml" --set uniaxial.stop_strain=-1.3e-3
  run compression_paper_$k 1 --config "$HERE/compression_75x75.yaml" --set uniaxial.stop_strain=-1.3e-3 \
    --set integrator.scheme=gear6 --set time.dt=5e-7
done
# The whole compression test to twice the peak strain (ε_peak = 1.555e-3) with the defaults, at
# the sweep's 0.2 1/s on 1 and 2 threads, and at 0.05 1/s (closer to quasi-static) on 1 thread.
for threads in 1 2; do
  run compression_whole_${threads}t $threads --config "$HERE/compression_75x75.yaml" --set uniaxial.stop_strain=-3.1e-3
done
run compression_whole_rate0.05_1t 1 --config "$HERE/compression_75x75.yaml" --set uniaxial.strain_rate=0.05 \
  --set uniaxial.stop_strain=-3.0e-3 --set output.history_every=400
