#!/usr/bin/env bash
# The fault campaign of the failsafes: flies the fault matrix (scripts/fault_matrix.py: every
# simulator fault at two strengths and, where it is an event, at two phases of the full mission,
# plus the mild faults together) with an already built dronecourse-sitl, N seeds a case, J at a
# time, and prints per case the referee's outcome counts and whether the failsafe that fired was
# the one declared for the fault.
#   scripts/faults.sh [--seeds N] [--start S] [--jobs J] [--only TEXT] [--sitl PATH] [--raw FILE]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
sitl="$root/build/host/sim_host/dronecourse-sitl"
args=()
while (($# > 0)); do
  case $1 in
    --sitl) sitl=$2; shift 2 ;;
    --seeds|--start|--jobs|--only|--raw) args+=("$1" "$2"); shift 2 ;;
    -h|--help) sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "faults.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
[ -x "$sitl" ] || { echo "faults.sh: no SITL executable at $sitl (cmake --preset host && cmake --build --preset host)" >&2; exit 2; }
exec python3 "$root/scripts/fault_matrix.py" --sitl "$sitl" "${args[@]}"
