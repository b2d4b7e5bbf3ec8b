#!/usr/bin/env bash
# Fuzzing as a campaign: builds every libFuzzer target (tests/fuzz/: the CAN receive path, the
# candump/pcap reader, SLCAN lines, parameter store images, the Cyphal message decoders, the
# console, the MAVLink parser), runs each for N executions from its corpus, and prints
# executions, coverage (edges and features) and corpus size per target. New inputs that add coverage are merged into the
# corpus in the tree (tests/fuzz/*/seeds_<target>/), so a run leaves the next one further; a
# crash stops with the target's name and the input libFuzzer wrote: copy it into the target's
# regressions_<target>/ folder (replayed by CTest's fuzz_*_regressions) and make it a unit test
# of the code it broke. The CTest fuzz label (in the default suite) is the short pass.
#   scripts/fuzz.sh [--runs N] [--only TARGET] [--no-merge]
#     --runs N     executions per target (default 1000000)
#     --only T     one target (cyphal_rx, can_log, slcan, param_image, cyphal_types, console,
#                  mavlink)
#     --no-merge   leave the corpora in the tree as they are
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
runs=1000000
only=""
merge=1
while (($# > 0)); do
  case "$1" in
    --runs) runs=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    --no-merge) merge=0; shift ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "fuzz.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done

# target -> its corpus folder in the tree
declare -A corpus=(
  [cyphal_rx]=tests/fuzz/cyphal/seeds_rx
  [can_log]=tests/fuzz/cyphal/seeds_log
  [slcan]=tests/fuzz/firmware/seeds_slcan
  [param_image]=tests/fuzz/firmware/seeds_param_image
  [cyphal_types]=tests/fuzz/firmware/seeds_cyphal_types
  [console]=tests/fuzz/firmware/seeds_console
  [mavlink]=tests/fuzz/firmware/seeds_mavlink
)
targets=(cyphal_rx can_log slcan param_image cyphal_types console mavlink)
if [[ -n $only ]]; then
  [[ -n ${corpus[$only]:-} ]] || { echo "fuzz.sh: unknown target $only (${targets[*]})" >&2; exit 2; }
  targets=("$only")
fi

cmake --preset host > /dev/null
cmake --build --preset host -j2 --target $(printf '%s_build ' "${targets[@]}")
bin=build/host/tests/fuzz/cyphal
[[ -x $bin/${targets[0]} ]] || { echo "fuzz.sh: targets not built (clang++ with libFuzzer: scripts/install-deps.sh)" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '| target | executions | exec/s | edges | features | corpus (tree) | new inputs kept |\n|---|---|---|---|---|---|---|\n' > "$work/table"
status=0
for t in "${targets[@]}"; do
  tree=${corpus[$t]}
  mkdir -p "$work/$t"
  before=$(find "$tree" -type f | wc -l)
  echo "=== $t: $runs executions from $tree" >&2
  if ! "$bin/$t" -seed=1 -runs="$runs" -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$work/$t-" \
        "$work/$t" "$tree" > "$work/$t.log" 2>&1; then
    echo "fuzz.sh: $t FAILED; the input that broke it:" >&2
    ls "$work/$t-"* >&2 || true
    mkdir -p build/fuzz-crashes && cp "$work/$t-"* build/fuzz-crashes/ 2>/dev/null || true
    tail -30 "$work/$t.log" >&2
    status=1
    continue
  fi
  done_line=$(grep -E "DONE" "$work/$t.log" | tail -1)
  edges=$(sed -nE 's/.*cov: ([0-9]+).*/\1/p' <<< "$done_line")
  features=$(sed -nE 's/.*ft: ([0-9]+).*/\1/p' <<< "$done_line")
  execs=$(sed -nE 's/^stat::number_of_executed_units: *([0-9]+)/\1/p' "$work/$t.log")
  rate=$(sed -nE 's/^stat::average_exec_per_sec: *([0-9]+)/\1/p' "$work/$t.log")
  kept=0
  if ((merge)); then
    # Only what adds coverage to the tree's corpus joins it (libFuzzer's -merge=1).
    "$bin/$t" -merge=1 -rss_limit_mb=2048 "$tree" "$work/$t" > "$work/$t.merge" 2>&1 || true
    kept=$(($(find "$tree" -type f | wc -l) - before))
  fi
  printf '| %s | %s | %s | %s | %s | %s | %s |\n' "$t" "$execs" "$rate" "$edges" "$features" \
    "$(find "$tree" -type f | wc -l)" "$kept" >> "$work/table"
done
cat "$work/table"
exit $status
