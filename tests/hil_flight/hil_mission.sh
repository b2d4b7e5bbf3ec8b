#!/usr/bin/env bash
# hil_mission.sh HIL ELF MISSION [--expect TEXT] [HIL OPTIONS...]: flies MISSION on the ARM flight
# binary; passes when the mission succeeds (exit 0) and, with --expect, its summary contains TEXT.
# Exit 77 (skipped) when the image has not been built; a failure under CI=true and scripts/test.sh.
set -u
hil=$1 elf=$2 mission=$3
shift 3
expect=""
if [[ ${1:-} == --expect ]]; then
  expect=$2
  shift 2
fi
if [[ ! -f $elf ]]; then
  exec "$(dirname "$0")/../skip_or_fail.sh" "$elf not built (cmake --preset mps2-an386 && cmake --build build/mps2-an386)"
fi
output=$("$hil" --firmware "$elf" --mission "$mission" "$@")
status=$?
echo "$output"
if [[ $status -ne 0 ]]; then
  exit 1
fi
if [[ -n $expect && "$output" != *"$expect"* ]]; then
  echo "expected the summary to contain: $expect"
  exit 1
fi
