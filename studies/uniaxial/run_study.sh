#!/bin/sh
# Reproduces the uniaxial study of docs/uniaxial.md (paper §4.4): meshes, the
# six tension plates, the rate check (every plate, and the unrestricted
# compression, again at half the strain rate, to the same stop), the compression runs (unrestricted, restricted and
# the platen friction in between), then the analysis (analyse.py). Run from
# the repository root:
#   studies/uniaxial/run_study.sh [BUILD_DIR]     (default build/release)
# One run at a time (the machine is shared), one thread each (results do not
# depend on the thread count). A run whose status.txt exists is not repeated
# (delete it to redo). The scenes are configs/tests/paper/ (the paper's Gear 6
# at 5e-7 s and the loading as written), with which docs/uniaxial.md was measured. The studies Makefile's tension_size and
# compression_platens (docs/studies.md) run the same six plates and two
# platen runs (without the rate check and the friction platen).
set -eu
BUILD=${1:-build/release}
OUT=out/uniaxial
mkdir -p out/mesh "$OUT"
for h in 10 20 30 40 64 72; do
  [ -f out/mesh/plate_40x$h.vtp ] || "$BUILD/bin/dem-mesh" --config configs/mesh/plate_40x$h.yaml
done
run() { # config, run dir, extra --set arguments
  cfg=$1; dir=$2; shift 2
  [ -f "$dir/status.txt" ] && return 0
  nice -n 5 "$BUILD/bin/dem-solve" --config "$cfg" --force --set run.threads=1 --set output.progress=false \
    --set output.run_dir="$dir" "$@" > "$dir.log" 2>&1 || echo "FAILED: $cfg ($dir.log)"
}
# Rate check: half the scene's strain rate (0.025 -> 0.0125 1/s), twice the
# ramp, the whole run to the same stop (peak and post-peak stress-dw).
rate_quarter() {
  run configs/tests/paper/tension_40x$1.yaml "$OUT/tension_40x$1_rate_quarter" --set uniaxial.strain_rate=0.0125 \
    --set uniaxial.ramp_time=4.0e-3 --set time.end=0.3 --set output.snapshot_every=0
}
for h in 72 64 40 30 20 10; do run configs/tests/paper/tension_40x$h.yaml "$OUT/tension_40x$h"; done
for p in unrestricted friction restricted; do
  run configs/tests/paper/compression_40x40_$p.yaml "$OUT/compression_40x40_$p"
done
for h in 72 64 40 30 20 10; do rate_quarter $h; done
run configs/tests/paper/compression_40x40_unrestricted.yaml "$OUT/compression_40x40_unrestricted_rate_half" \
  --set uniaxial.strain_rate=0.025 --set uniaxial.ramp_time=2.0e-3 --set time.end=0.12 --set output.snapshot_every=0
/usr/bin/python3 studies/uniaxial/analyse.py "$OUT"
