#!/usr/bin/env bash
# hil_fault.sh HIL ELF: the ARM flight binary hovers and loses its position fix for good at 8 s
# (SIM_POS_LOST_*, injected where the simulated navigation node publishes on the bus): its own
# failsafe must bring it down level and disarm it, which the referee judges from the truth as
# "safe" (on the ground, disarmed, at rest, inside the geofence). Exit 77 (skipped) when the
# image has not been built; a failure under CI=true and scripts/test.sh.
set -u
hil=$1 elf=$2
if [[ ! -f $elf ]]; then
  exec "$(dirname "$0")/../skip_or_fail.sh" "$elf not built (cmake --preset mps2-an386 && cmake --build build/mps2-an386)"
fi
json=$("$hil" --firmware "$elf" --mission hover --seed 1 --time-limit 24 --json \
         --set SIM_POS_LOST_S=8 --set SIM_POS_LOST_D=100000 | grep '^{')
echo "$json" | cut -c1-400
if [[ $json != *'"outcome":"safe"'* ]]; then
  echo "expected the board to end safe after losing its fix"
  exit 1
fi
echo "PASS: fix lost at 8 s; the board's failsafe landed it: safe"
