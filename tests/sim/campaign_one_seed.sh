#!/usr/bin/env bash
# campaign_one_seed.sh CAMPAIGN SITL: a one-seed campaign of the 3 m sonar landing gives a report
# with its success row, a figures table and no failures; an unknown condition is refused.
set -u
campaign=$1
sitl=$2
raw=$(mktemp)
trap 'rm -f "$raw"' EXIT
out=$("$campaign" --seeds 1 --start 1 --jobs 1 --only sonar_landing_3m --sitl "$sitl" --raw "$raw" 2>/dev/null)
status=$?
fail() { echo "FAIL: $*"; echo "$out"; exit 1; }
[ $status -eq 0 ] || fail "exit status $status"
grep -q '^| sonar_landing_3m | 1/1 (100.0 %) | 20.7-100.0 % |' <<<"$out" || fail "no success row"
grep -q '^| platform_touchdown_error_m | ' <<<"$out" || fail "no platform figure"
grep -qx 'none' <<<"$out" || fail "failures listed"
[ "$(wc -l < "$raw")" -eq 1 ] || fail "raw file does not hold one line"
"$campaign" --only nosuch --sitl "$sitl" >/dev/null 2>&1 && fail "unknown condition accepted"
echo "ok"
