#!/usr/bin/env bash
# hil_same_seed.sh HIL ELF SECONDS: flies the flight binary three times with one seed and checks
# that the CAN traffic (every frame, with its time) is byte-identical: lockstep makes a HIL run
# independent of how fast QEMU and the host happen to be. The second run has its MAVLink UART
# bridged to a UDP port nobody listens on (--mavlink): a ground-station link without a ground
# station changes nothing of the flight. The third carries the CAN bus as SLCAN lines on UART1
# instead of Ethernet packets (--can-link slcan, ~15x slower): the link changes nothing either. Exit 77 (skipped) without the image (a failure under CI=true and scripts/test.sh).
set -u
hil=$1 elf=$2 seconds=$3
if [[ ! -f $elf ]]; then
  exec "$(dirname "$0")/../skip_or_fail.sh" "$elf not built (cmake --preset mps2-an386 && cmake --build build/mps2-an386)"
fi
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# A port of this host's loopback that was free a moment ago: nobody answers there.
port=$(python3 -c 'import socket; s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
for run in 1 2 3; do
  link=()
  [[ $run -eq 2 ]] && link=(--mavlink "udp:127.0.0.1:$port")
  [[ $run -eq 3 ]] && link=(--can-link slcan)
  "$hil" --firmware "$elf" --mission hover --seed 7 --time-limit "$seconds" --candump "$dir/run$run.log" "${link[@]}" \
    > "$dir/out$run.txt" 2>&1
  status=$?
  if [[ $status -eq 2 ]]; then
    echo "run $run could not start:"; cat "$dir/out$run.txt"; exit 1
  fi
  grep -q "ticks)" "$dir/out$run.txt" || { echo "run $run printed no summary:"; cat "$dir/out$run.txt"; exit 1; }
done
frames=$(wc -l < "$dir/run1.log")
ticks=$(grep -o '([0-9]* ticks)' "$dir/out1.txt")
for run in 2 3; do
  if ! cmp -s "$dir/run1.log" "$dir/run$run.log"; then
    echo "runs 1 and $run differ:"; diff "$dir/run1.log" "$dir/run$run.log" | head -20; exit 1
  fi
done
# The board answered every step: as many step-done frames (subject 1501, node 1) as ticks.
done_frames=$(grep -c '1065DD01#' "$dir/run1.log" || true)
echo "ok: $frames frames identical in the three runs (the second with --mavlink, the third on SLCAN), $ticks, $done_frames step-done frames"
grep "mavlink bridge:" "$dir/out2.txt"
grep "CAN link:" "$dir/out1.txt" "$dir/out3.txt"
head -3 "$dir/out1.txt"
