#!/bin/sh
# Seed ensemble of the six tension plates (docs/uniaxial.md, "Seed ensemble"):
# every plate height with mesh seeds 1 … N (and the same number as run seed,
# i.e. its own strength scatter), so that the acceptance of paper §4.4 —
# stress–Δw curves of all heights coincide, one crack perpendicular to the
# load — can be judged on the mean behaviour and not on one random specimen
# per height. Run from the repository root:
#   studies/uniaxial/run_ensemble.sh [BUILD_DIR] [N] [JOBS] [PLATENS]   (defaults build/release, 5, 1, paper)
# then  /usr/bin/python3 studies/uniaxial/analyse.py out/uniaxial --ensemble [PLATENS]
# PLATENS: paper (the configs' unrestricted, non-rotating rows; out/uniaxial/ensemble),
# restricted (rows glued, non-rotating) or hinged (rows glued to platens that turn freely:
# the configs tension_40x<h>_hinged.yaml); the latter two in out/uniaxial/ensemble_<PLATENS>.
# HEIGHTS (environment) limits the plates, e.g. HEIGHTS="20 40 72"; default all six.
# EXTRA_SETS (environment) adds dem-solve overrides to every run, TAG then names the output
# out/uniaxial/ensemble[_<PLATENS>]_<TAG>, e.g. EXTRA_SETS="--set time.dt=2.5e-7" TAG=dt_half
# (analyse.py … --ensemble dt_half, or restricted_dt_half).
# A run whose status.txt exists is not repeated; one thread per run.
set -eu
BUILD=${1:-build/release}
N=${2:-5}
JOBS=${3:-1}
PLATENS=${4:-paper}
HEIGHTS=${HEIGHTS:-72 64 40 30 20 10}
SUFFIX="" # of the scene config: configs/tests/paper/tension_40x<h>$SUFFIX.yaml
# (the paper's Gear 6 at 5e-7 s, with which docs/uniaxial.md's ensembles were run;
# docs/time-to-solution.md)
case "$PLATENS" in
  paper) OUT=out/uniaxial/ensemble; SETS="" ;;
  restricted) OUT=out/uniaxial/ensemble_restricted; SETS="--set uniaxial.platen=restricted" ;;
  hinged) OUT=out/uniaxial/ensemble_hinged; SETS=""; SUFFIX=_hinged ;;
  *) echo "run_ensemble.sh: PLATENS must be paper, restricted or hinged, not '$PLATENS'" >&2; exit 2 ;;
esac
EXTRA_SETS=${EXTRA_SETS:-}
if [ -n "${TAG:-}" ]; then OUT=${OUT}_$TAG; fi
mkdir -p "$OUT" out/uniaxial/ensemble/mesh
one() { # height seed
  h=$1; s=$2
  mesh=out/uniaxial/ensemble/mesh/plate_40x${h}_s$s.vtp # the same specimens for every PLATENS
  dir=$OUT/tension_40x${h}_s$s
  [ -f "$dir/status.txt" ] && return 0
  [ -f "$mesh" ] || "$BUILD/bin/dem-mesh" --config configs/mesh/plate_40x$h.yaml --set seeds.random_seed=$s \
    --set output.file="$PWD/$mesh" --force > "$dir.mesh.log" 2>&1
  nice -n 5 "$BUILD/bin/dem-solve" --config configs/tests/paper/tension_40x$h$SUFFIX.yaml --force --set run.threads=1 \
    --set run.seed=$s --set mesh.file="$PWD/$mesh" --set output.progress=false --set output.snapshot_every=0 \
    $SETS $EXTRA_SETS --set output.run_dir="$PWD/$dir" > "$dir.log" 2>&1 || echo "FAILED: plate 40x$h seed $s ($dir.log)"
  # dem-solve's ledger check (stability.energy_tolerance): the run finished but is not to be trusted.
  if grep -q '^warning:' "$dir/status.txt" 2>/dev/null; then echo "WARNING: plate 40x$h seed $s: $(grep '^warning:' "$dir/status.txt")"; fi
}
jobs=""
for s in $(seq 1 "$N"); do
  for h in $HEIGHTS; do
    one "$h" "$s" &
    jobs="$jobs $!"
    if [ "$(echo $jobs | wc -w)" -ge "$JOBS" ]; then wait $jobs; jobs=""; fi
  done
done
wait
