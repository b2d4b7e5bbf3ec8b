#!/usr/bin/env bash
# campaign_slurm_task.sh CONDITIONS SITL START SEEDS TASKS OUTDIR: one task of campaign_slurm.sh's
# job array (sbatch --array=1-TASKS). Task K flies, of every condition ('NAME|ARGS' a line), its
# share of seeds START..START+SEEDS-1 (dronecourse-sitl --batch SEEDS --shard K/TASKS) and writes
# their JSON lines, the condition put in front, to OUTDIR/task_K.jsonl. A failed flight is a
# result, not a failed task; a run that could not start (exit 2) or crashed fails the task.
set -euo pipefail
conditions=$1 sitl=$2 start=$3 seeds=$4 tasks=$5 out=$6
k=${SLURM_ARRAY_TASK_ID:?not run as a Slurm array task}
part="$out/task_$k.jsonl.part"
: > "$part"
while IFS= read -r c; do
    [ -n "$c" ] || continue
    name=${c%%|*}
    read -r -a args <<<"${c#*|}"
    rc=0
    # As many runs at a time as the task was given cores (Slurm's count; one when it says none).
    "$sitl" "${args[@]}" --seed "$start" --batch "$seeds" --shard "$k/$tasks" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
        --json > "$out/task_$k.$name.tmp" || rc=$?
    if [ $rc -gt 1 ]; then
        echo "campaign_slurm_task: $name: dronecourse-sitl exited $rc" >&2
        exit $rc
    fi
    sed "s/^{/{\"condition\":\"$name\",/" "$out/task_$k.$name.tmp" >> "$part"
    rm -f "$out/task_$k.$name.tmp"
done < "$conditions"
# Whole or absent: a task cut short leaves no file the merge would take for complete.
mv "$part" "$out/task_$k.jsonl"
