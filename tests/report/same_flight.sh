#!/bin/sh
# report.same_flight: a flight with --report is the flight without it: the same CSV log byte for
# byte and the same JSON summary but for the wall-clock figures.
#   same_flight.sh WORKDIR SITL [SITL ARGS...]
set -eu
work=$1; sitl=$2; shift 2
mkdir -p "$work"
"$sitl" "$@" --log "$work/plain.csv" --json > "$work/plain.json"
"$sitl" "$@" --log "$work/report.csv" --report "$work/report.html" --json > "$work/report.json"
cmp "$work/plain.csv" "$work/report.csv"
strip() { sed -e 's/"wall_time_s":[^,}]*//' -e 's/"real_time_factor":[^,}]*//' "$1"; }
if [ "$(strip "$work/plain.json")" != "$(strip "$work/report.json")" ]; then
  echo "FAIL: the JSON summaries differ"; diff "$work/plain.json" "$work/report.json"; exit 1
fi
test -s "$work/report.html"
echo "same flight with and without --report ($(wc -l < "$work/plain.csv") log lines)"
