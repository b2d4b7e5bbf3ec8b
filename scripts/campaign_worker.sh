#!/usr/bin/env bash
# campaign_worker.sh SITL NAME SEED ARGS...: one run of a campaign, its JSON line on stdout with
# the condition and exit status put in front; a run that printed none (a crash, a setup error)
# still gets a line, failed, with the tail of its stderr. Used by campaign.sh through GNU
# parallel (locally or on --sshlogin hosts, where the tree sits at the same path) and by
# campaign_slurm.sh's array tasks; it writes nothing but stdout, so it runs wherever it is sent.
set -u
sitl=$1 name=$2 seed=$3
shift 3
err=$(mktemp)
trap 'rm -f "$err"' EXIT
out=$("$sitl" "$@" --seed "$seed" --json 2>"$err") && rc=0 || rc=$?
line=$(printf "%s\n" "$out" | grep "^{" | head -n 1 || true)
if [ -n "$line" ]; then
    printf '{"condition":"%s","exit_code":%d,%s\n' "$name" "$rc" "${line#\{}"
else
    why=$(tail -n 1 "$err" | tr -d '"\\' | tr -cd '[:print:]' | cut -c1-200)
    printf '{"condition":"%s","exit_code":%d,"seed":%d,"success":false,"failure_reason":"no result (exit %d): %s"}\n' \
        "$name" "$rc" "$seed" "$rc" "$why"
fi
