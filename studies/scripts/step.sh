#!/bin/sh
# One tool run of a study (studies/Makefile, docs/studies.md). The Makefile starts
# this script under RUN (e.g. `srun -n1 -c4`), so everything here happens inside
# the job, on the node that runs it: the thread count is read from the job's
# allocation, `--version` is recorded by the binary that runs, and an interrupted
# dem-solve run is resumed from its checkpoint.
#
#   step.sh [--threads N|auto] [--resume RUN_DIR INPUT... --] TOOL FOLDER STEP [ARG...]
#
# Runs TOOL ARG... with its output in FOLDER/STEP.log (printed on failure) after
# writing `TOOL --version` to FOLDER/versions_STEP.txt; exits with TOOL's code.
#
#   --threads N     OMP_NUM_THREADS=N for the run (default 1)
#   --threads auto  OMP_NUM_THREADS=$SLURM_CPUS_PER_TASK (the job's allocation), else 1
#   --resume RUN_DIR INPUT... --
#                   dem-solve only. If RUN_DIR/checkpoint.dsnap exists (a run
#                   interrupted by SIGTERM/SIGINT, e.g. scancel or a time limit,
#                   or killed after a periodic checkpoint) and it was started from
#                   the same inputs (the contents of INPUT..., i.e. the rule's
#                   prerequisites, and TOOL --version: recorded in FOLDER/STEP.inputs
#                   when a fresh run starts), run `TOOL --restart RUN_DIR` instead:
#                   dem-solve continues with the run's own config and the finished
#                   files are byte-identical to a run never interrupted. If dem-solve
#                   refuses the checkpoint (exit 3 or 4), or it belongs to other
#                   inputs, say so and run afresh with ARG... (which hold --force).
#
# SIGTERM, SIGINT and SIGHUP to this script are passed to the tool as SIGTERM,
# so that dem-solve writes its checkpoint whoever receives the signal.
set -u

me="step.sh"
threads=1
resume=""
inputs=""
while [ $# -gt 0 ]; do
    case $1 in
        --threads) threads=$2; shift 2 ;;
        --resume)
            resume=$2; shift 2
            n=0
            for a in "$@"; do
                [ "$a" = "--" ] && break
                n=$((n + 1))
            done
            [ $n -lt $# ] || { echo "$me: --resume RUN_DIR INPUT... needs a closing --" >&2; exit 2; }
            inputs=$(printf '%s\n' "$@" | head -n "$n")
            shift $((n + 1)) ;;
        --) shift; break ;;
        -*) echo "$me: unknown option $1" >&2; exit 2 ;;
        *) break ;;
    esac
done
[ $# -ge 3 ] || { echo "usage: $me [--threads N|auto] [--resume RUN_DIR INPUT... --] TOOL FOLDER STEP [ARG...]" >&2; exit 2; }
tool=$1 folder=$2 step=$3
shift 3
log=$folder/$step.log

if [ ! -x "$tool" ]; then
    echo "$me: $tool: no such executable (make's BIN names the folder of the tools;" \
         "a relative BIN is taken from the folder make was started in)" >&2
    exit 127
fi

case $threads in
    auto) threads=${SLURM_CPUS_PER_TASK:-1} ;;
esac
case $threads in
    ''|*[!0-9]*|0) echo "$me: threads must be a positive integer, not '$threads'" >&2; exit 2 ;;
esac
OMP_NUM_THREADS=$threads
export OMP_NUM_THREADS

# A signal to this shell (scancel, a time limit, Ctrl-C, make being killed) is passed
# on to the running tool as SIGTERM; once one has come, no further tool is started.
child=""
caught=""
trap 'caught=1; [ -n "$child" ] && kill -TERM "$child" 2>/dev/null' TERM INT HUP

# Runs "$@" with its output in $log (added to it if $append is set), in the
# background so that the trap above can pass a signal on; returns its exit code.
append=""
run() {
    [ -z "$caught" ] || return 143
    if [ -n "$append" ]; then "$@" >> "$log" 2>&1 & else "$@" > "$log" 2>&1 & fi
    child=$!
    [ -z "$caught" ] || kill -TERM "$child" 2>/dev/null
    while :; do
        wait "$child"
        rc=$?
        # wait returns early (status > 128) when a trapped signal arrives: wait again
        # until the tool itself has ended (a reaped child no longer answers kill -0).
        kill -0 "$child" 2>/dev/null || break
    done
    child=""
    return "$rc"
}

failed() {
    cat "$log" >&2
    exit "$1"
}

if ! "$tool" --version > "$folder/versions_$step.txt" 2>&1; then
    echo "$me: $tool --version failed:" >&2
    cat "$folder/versions_$step.txt" >&2
    exit 10
fi

if [ -n "$resume" ]; then
    stamp_file=$folder/$step.inputs
    # The inputs a run was started from: the tool's version and every prerequisite's checksum.
    stamp=$("$tool" --version 2>&1; printf '%s\n' "$inputs" | while IFS= read -r f; do cksum "$f" 2>&1; done)
    if [ -f "$resume/checkpoint.dsnap" ]; then
        if [ -f "$stamp_file" ] && [ "$stamp" = "$(cat "$stamp_file")" ]; then
            echo "$me: $resume: resuming the interrupted run from its checkpoint (dem-solve --restart)" >&2
            printf '# %s: resuming from %s/checkpoint.dsnap, %s\n' "$me" "$resume" "$(date -u '+%Y-%m-%d %H:%M:%S UTC')" >> "$log"
            append=1
            run "$tool" --restart "$resume"
            rc=$?
            append=""
            case $rc in
                0) exit 0 ;;
                3|4) echo "$me: $resume: dem-solve refused the checkpoint (exit $rc: $(tail -n 1 "$log")); starting the run afresh" >&2 ;;
                *) failed $rc ;;
            esac
        elif [ -f "$stamp_file" ]; then
            echo "$me: $resume: the checkpoint was written from other inputs (config, specimen or tool version changed); starting the run afresh" >&2
        else
            echo "$me: $resume: no record of the inputs the checkpoint was written from ($stamp_file); starting the run afresh" >&2
        fi
    fi
    # Afresh: a checkpoint left from other inputs must not pass for this run's if the new
    # run fails before it replaces the run folder.
    rm -f "$resume/checkpoint.dsnap" || exit 5
    printf '%s\n' "$stamp" > "$stamp_file.tmp.$$" && mv -f "$stamp_file.tmp.$$" "$stamp_file" || exit 5
fi

run "$tool" "$@" || failed $?
exit 0
