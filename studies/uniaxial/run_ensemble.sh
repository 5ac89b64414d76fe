#!/bin/sh
# Seed ensemble of the six tension plates (docs/uniaxial.md, "Seed ensemble"):
# every plate height with mesh seeds 1 … N (and the same number as run seed,
# i.e. its own strength scatter), so that the acceptance of paper §4.4 —
# stress–Δw curves of all heights coincide, one crack perpendicular to the
# load — can be judged on the mean behaviour and not on one random specimen
# per height. Run from the repository root:
#   studies/uniaxial/run_ensemble.sh [BUILD_DIR] [N] [JOBS]   (defaults build/release, 5, 1)
# then  /usr/bin/python3 studies/uniaxial/analyse.py out/uniaxial --ensemble
# A run whose status.txt exists is not repeated; one thread per run.
set -eu
BUILD=${1:-build/release}
N=${2:-5}
JOBS=${3:-1}
OUT=out/uniaxial/ensemble
mkdir -p "$OUT/mesh"
one() { # height seed
  h=$1; s=$2
  mesh=$OUT/mesh/plate_40x${h}_s$s.vtp
  dir=$OUT/tension_40x${h}_s$s
  [ -f "$dir/status.txt" ] && return 0
  [ -f "$mesh" ] || "$BUILD/bin/dem-mesh" --config configs/mesh/plate_40x$h.yaml --set seeds.random_seed=$s \
    --set output.file="$PWD/$mesh" --force > "$dir.mesh.log" 2>&1
  nice -n 5 "$BUILD/bin/dem-solve" --config configs/tests/tension_40x$h.yaml --force --set run.threads=1 \
    --set run.seed=$s --set mesh.file="$PWD/$mesh" --set output.progress=false --set output.snapshot_every=0 \
    --set output.run_dir="$PWD/$dir" > "$dir.log" 2>&1 || echo "FAILED: plate 40x$h seed $s ($dir.log)"
}
jobs=""
for s in $(seq 1 "$N"); do
  for h in 72 64 40 30 20 10; do
    one "$h" "$s" &
    jobs="$jobs $!"
    if [ "$(echo $jobs | wc -w)" -ge "$JOBS" ]; then wait $jobs; jobs=""; fi
  done
done
wait
