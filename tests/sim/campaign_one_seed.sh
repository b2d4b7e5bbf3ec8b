#!/usr/bin/env bash
# campaign_one_seed.sh CAMPAIGN SITL: a two-seed campaign of the 3 m sonar landing gives a report
# with its success row, a figures table and no failures, one raw line per run (two seeds: one
# run's line must not swallow the next's); with --set the setting reaches every run and the
# report names it; an unknown condition is refused.
set -u
campaign=$1
sitl=$2
raw=$(mktemp)
trap 'rm -f "$raw"' EXIT
out=$("$campaign" --seeds 2 --start 1 --jobs 1 --only sonar_landing_3m --sitl "$sitl" --raw "$raw" 2>/dev/null)
status=$?
fail() { echo "FAIL: $*"; echo "$out"; exit 1; }
[ $status -eq 0 ] || fail "exit status $status"
grep -q '^| sonar_landing_3m | 2/2 (100.0 %) | 34.2-100.0 % |' <<<"$out" || fail "no success row"
grep -q '^| platform_touchdown_error_m | ' <<<"$out" || fail "no platform figure"
grep -qx 'none' <<<"$out" || fail "failures listed"
[ "$(wc -l < "$raw")" -eq 2 ] || fail "raw file does not hold two lines"
# A setting for every run: an out-of-range one makes each run refuse (exit 2), which the report
# shows as failures, so the setting demonstrably reached the runs.
out=$("$campaign" --seeds 2 --start 1 --jobs 1 --only sonar_landing_3m --sitl "$sitl" --raw "$raw" \
      --set SL_PATTERN=7 2>/dev/null)
grep -q '^Every run with: --set SL_PATTERN=7$' <<<"$out" || fail "setting not named"
grep -q '^| sonar_landing_3m | 0/2 (0.0 %) |' <<<"$out" || fail "setting did not reach the runs"
[ "$(wc -l < "$raw")" -eq 2 ] || fail "raw file does not hold two lines with --set"
"$campaign" --only nosuch --sitl "$sitl" >/dev/null 2>&1 && fail "unknown condition accepted"
echo "ok"
