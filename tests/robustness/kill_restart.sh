#!/usr/bin/env bash
# Kills a real dem-solve run part-way, restarts it with --restart and checks
# that every file of the finished run is byte-identical to those of a run
# that was never interrupted (history.csv, snapshots and final state included).
#   kill_restart.sh DEM_SOLVE MESH WORK_DIR SIGNAL
#   SIGNAL = TERM or INT: the run writes a checkpoint at the next step and exits 7;
#   SIGNAL = KILL: no chance to write anything; the restart uses the last
#   periodic checkpoint (output.checkpoint_every) and redoes the steps since.
set -euo pipefail
solve=$1 mesh=$2 work=$3 sig=$4
scene=$(dirname "$0")/../../configs/scenes/settle_box.yaml
rm -rf "$work"
mkdir -p "$work"
run="$work/run"
# About 2 s of work on 2 cores: long enough to be killed part-way.
args=(--config "$scene" --set "mesh.file=$mesh" --set time.end=0.08 --set stop.kinetic_energy_below=0
      --set output.snapshot_every=10000 --set output.history_every=500 --set output.checkpoint_every=3000
      --set "output.run_dir=$run")

"$solve" "${args[@]}" > "$work/reference.log"
mv "$run" "$work/reference"

"$solve" "${args[@]}" > "$work/interrupted.log" 2>&1 &
pid=$!
# Kill once the run is well under way: after its first periodic checkpoint.
for _ in $(seq 1 200); do
  [[ -f "$run/checkpoint.dsnap" ]] && break
  sleep 0.05
done
sleep 0.3
kill -"$sig" "$pid" || { echo "the run finished before it could be killed; make it longer"; exit 1; }
set +e
wait "$pid"
code=$?
set -e
case "$sig" in
  TERM|INT)
    [[ $code -eq 7 ]] || { echo "exit code $code after SIG$sig, expected 7 (interrupted)"; cat "$work/interrupted.log"; exit 1; }
    grep -q "^interrupted by signal" "$run/status.txt" || { echo "status.txt does not say why the run stopped"; exit 1; }
    tail -n 1 "$run/history.csv" | grep -q "^# interrupted by signal" || { echo "history.csv does not say why"; exit 1; }
    ;;
  KILL)
    [[ $code -eq 137 ]] || { echo "exit code $code after SIGKILL, expected 137"; exit 1; }
    # A kill during a write leaves the writer's temporary (NAME.tmp.PID); the
    # restart must remove it (the file lists are compared below). Make sure
    # there is one, whatever the moment of the kill was.
    : > "$run/history.csv.tmp.$pid"
    : > "$run/snapshots/step_0000000001.dsnap.tmp.$pid"
    ;;
esac
[[ -f "$run/checkpoint.dsnap" ]] || { echo "no checkpoint after SIG$sig"; exit 1; }
[[ ! -f "$run/final.dsnap" ]] || { echo "the run finished before it could be killed; make it longer"; exit 1; }

"$solve" --restart "$run" > "$work/restart.log"
grep -q "restarting .* at step [1-9]" "$work/restart.log" || { echo "restart did not start part-way"; cat "$work/restart.log"; exit 1; }
[[ ! -f "$run/checkpoint.dsnap" ]] || { echo "the finished run kept its checkpoint"; exit 1; }

# Same list of files, same bytes in each.
(cd "$work/reference" && find . -type f | sort) > "$work/files.reference"
(cd "$run" && find . -type f | sort) > "$work/files.restarted"
diff "$work/files.reference" "$work/files.restarted"
count=0
while read -r f; do
  cmp "$work/reference/$f" "$run/$f"
  count=$((count + 1))
done < "$work/files.reference"
echo "restart after SIG$sig: $count files byte-identical ($(grep -o 'restarting .* at step [0-9]*' "$work/restart.log" | head -1))"
