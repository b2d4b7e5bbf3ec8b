#!/usr/bin/env bash
# replay.sh SITL REPLAY ARGS...: flies once with a log, replays the log's raw sensor columns
# through the estimator: every estimate must come out byte for byte as logged; replayed with
# one estimator parameter changed, the estimates must differ (so the comparison can fail).
set -u
sitl=$1 replay=$2
shift 2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$sitl" "$@" --log "$dir/flight.csv" > "$dir/flight.txt" 2>&1 || { cat "$dir/flight.txt"; exit 1; }
# The flight's --set list goes to the replay too (its parameters and compass calibration).
sets=()
args=("$@")
for ((i = 0; i < ${#args[@]}; i++)); do
  [[ ${args[i]} == --set ]] && sets+=(--set "${args[i + 1]}")
done
out=$("$replay" "$dir/flight.csv" "${sets[@]}" --out "$dir/replayed.csv" 2>&1) || { echo "$out"; exit 1; }
echo "$out"
rows=$(($(wc -l < "$dir/replayed.csv") - 1))
[[ $rows -gt 1000 ]] || { echo "replayed only $rows rows"; exit 1; }
if changed=$("$replay" "$dir/flight.csv" "${sets[@]}" --set EST_ACC_NOISE=0.3 2>&1); then
  echo "a different EST_ACC_NOISE replayed identically: the comparison sees nothing"; echo "$changed"; exit 1
fi
echo "ok: identical replay of $rows rows; with EST_ACC_NOISE changed: ${changed##*first difference: }"
