#!/bin/sh
# ulog_check.sh scenario|flight SOURCE_DIR EXECUTABLE: writes a ULog and has @foxglove/ulog read
# it back (ulog_check.js). Needs Node.js and the npm packages (scripts/install-deps.sh).
# ulog_check.sh hil SOURCE_DIR DRONECOURSE-HIL BOARD.elf DRONECOURSE-SITL: the same of the ARM
# binary under QEMU (also needs qemu-system-arm and the mps2-an386 image).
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
hil)
  # The board's own logger, its bytes out by semihosting, in two seconds of a hover with one
  # parameter set over the console: every topic with the board's publication counts (its
  # `listener`), every parameter at the host build's default (dronecourse-sitl --params) but the
  # one set and the HIL's own (the board's CAN_LINK among them), the mission's log lines, and the IMU, fix and magnetometer samples
  # the simulator sent the board (the HIL's --log). The magnetometer crosses CAN in tesla (two
  # float roundings: 3e-7 relative); the board stamps IMU samples on arrival (matched by order).
  elf=$4 sitl=$5
  [ -f "$elf" ] || exec "$src/tests/skip_or_fail.sh" "$elf not built (cmake --preset mps2-an386 && cmake --build build/mps2-an386)"
  command -v qemu-system-arm >/dev/null || exec "$src/tests/skip_or_fail.sh" "qemu-system-arm not installed (scripts/install-deps.sh)"
  "$sitl" --params --set POS_ACCEPT_RAD=2.5 >"$dir/params.txt"
  status=0
  "$exe" --firmware "$elf" --mission hover --seed 4 --time-limit 2 --set POS_ACCEPT_RAD=2.5 --ulog "$dir/h.ulg"     --log "$dir/h.csv" >"$dir/out.txt" 2>"$dir/counts.txt" || status=$?
  # Exit 1 is the referee's (a hover cut at 2 s is not finished); 2 is a run that went wrong.
  if [ $status -gt 1 ] || ! grep -q "^ulog: on the board: stopped: " "$dir/counts.txt"; then
    echo "dronecourse-hil --ulog: exit $status"; cat "$dir/out.txt" "$dir/counts.txt"; exit 1
  fi
  grep "^ulog: on the board" "$dir/counts.txt"
  ULOG_CHECK_CHANGES=0 ULOG_CHECK_REL_TOL=3e-7 ULOG_CHECK_IMU_BY_ORDER=1 node "$here/ulog_check.js" "$dir/h.ulg" \
    "$dir/counts.txt" "$dir/params.txt" "$dir/h.csv" \
    --expect-info sys_name=dronecourse --expect-info ver_hw=mps2-an386 --expect-info ver_sw=dronecourse-hil \
    --expect-info sim_seed=4 --expect-info sim_mission=hover --expect-param POS_ACCEPT_RAD=2.5 \
    --expect-param HIL_LOCKSTEP=1 --expect-param HIL_TIME_SUBJ=1500 --expect-param HIL_DONE_SUBJ=1501 \
    --expect-param CAN_LINK=1 --expect-log "mission: idle -> takeoff" --expect-log "control: takeoff to 5.0 m"
  ;;
*) echo "ulog_check.sh: unknown kind '$kind'" >&2; exit 2 ;;
esac
