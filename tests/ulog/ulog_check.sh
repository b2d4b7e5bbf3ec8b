#!/bin/sh
# ulog_check.sh scenario|flight SOURCE_DIR EXECUTABLE: writes a ULog and has @foxglove/ulog read
# it back (ulog_check.js). Needs Node.js and the npm packages (scripts/install-deps.sh).
set -eu
kind=$1 src=$2 exe=$3
here=$(dirname "$0")
command -v node >/dev/null || exec "$src/tests/skip_or_fail.sh" "node not installed (scripts/install-deps.sh)"
[ -d "$src/node_modules/@foxglove/ulog" ] ||
  exec "$src/tests/skip_or_fail.sh" "@foxglove/ulog not installed (scripts/install-deps.sh runs npm ci)"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
case $kind in
scenario)
  "$exe" "$dir/s.ulg" "$dir/counts.txt"
  ULOG_CHECK_CHANGES=1 node "$here/ulog_check.js" "$dir/s.ulg" "$dir/counts.txt" \
    --expect-info sys_name=dronecourse --expect-info ver_hw=scenario --expect-info sim_seed=7 \
    --expect-param TST_GAIN=1.5 --expect-param TST_COUNT=3 --expect-log "scenario: gain changed to 2.25"
  ;;
flight)
  # The waypoint mission with one parameter set: every topic, every parameter, the mission's log
  # lines, and the sensors equal to the CSV log of the same run.
  "$exe" --params --set POS_ACCEPT_RAD=2.5 >"$dir/params.txt"
  "$exe" --mission waypoints --seed 4 --set POS_ACCEPT_RAD=2.5 --ulog "$dir/f.ulg" --log "$dir/f.csv" \
    >"$dir/out.txt" 2>"$dir/counts.txt"
  ULOG_CHECK_CHANGES=0 node "$here/ulog_check.js" "$dir/f.ulg" "$dir/counts.txt" "$dir/params.txt" "$dir/f.csv" \
    --expect-info sys_name=dronecourse --expect-info sim_seed=4 --expect-info sim_mission=waypoints \
    --expect-param POS_ACCEPT_RAD=2.5 --expect-log "trajectory: waypoint 3 reached" --expect-log "mission: "
  ;;
*) echo "ulog_check.sh: unknown kind '$kind'" >&2; exit 2 ;;
esac
