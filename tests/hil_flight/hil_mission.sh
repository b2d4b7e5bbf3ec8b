#!/usr/bin/env bash
# hil_mission.sh HIL ELF MISSION: flies MISSION on the ARM flight binary; passes when the mission
# succeeds (exit 0). Exit 77 (skipped) when the image has not been built.
set -u
hil=$1 elf=$2 mission=$3
if [[ ! -f $elf ]]; then
  echo "SKIP: $elf not built (cmake --preset mps2-an386 && cmake --build build/mps2-an386)"
  exit 77
fi
"$hil" --firmware "$elf" --mission "$mission"
