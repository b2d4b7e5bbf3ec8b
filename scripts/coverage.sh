#!/usr/bin/env bash
# Line coverage of the host unit tests, per folder. Configures its own build folder
# (build/coverage: gcc, Debug, --coverage), builds it, runs `ctest -L unit`, then prints with gcovr
# the lines covered per folder: firmware/core, each firmware/modules/*, firmware/app, each
# drivers/*, hal, boards/common, each sim_host/*, and the total over them.
#   scripts/coverage.sh [-j N] [--no-build] [--html DIR]
#     -j N        build and test jobs (default 2)
#     --no-build  reuse the counters of the last run (only print the table again)
#     --html DIR  also write an annotated HTML report (one page per source) into DIR
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

jobs=2
build=1
html=""
tests_ok=1
while (($# > 0)); do
  case "$1" in
    -j) jobs=$2; shift 2 ;;
    -j*) jobs=${1#-j}; shift ;;
    --no-build) build=0; shift ;;
    --html) html=$2; shift 2 ;;
    -h|--help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "coverage.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done

command -v gcovr > /dev/null || { echo "coverage.sh: gcovr not found (scripts/install-deps.sh installs it)" >&2; exit 2; }

dir=build/coverage
if ((build)); then
  # gcc and gcov must match: the counters' format is gcc's own.
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Debug \
        -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ \
        -DCMAKE_C_FLAGS=--coverage -DCMAKE_CXX_FLAGS=--coverage \
        -DCMAKE_EXE_LINKER_FLAGS=--coverage -DCMAKE_SHARED_LINKER_FLAGS=--coverage > /dev/null
  cmake --build "$dir" -j "$jobs"
  find "$dir" -name '*.gcda' -delete
  # A failing test still leaves its counters; the table is printed, the exit status says it failed.
  tests_ok=1
  ctest --test-dir "$dir" -L unit -j "$jobs" --output-on-failure > "$dir/unit-tests.log" 2>&1 || tests_ok=0
  tail -n 3 "$dir/unit-tests.log"
fi

summary="$dir/coverage-summary.json"
gcovr_args=(--root "$root" --object-directory "$dir" --gcov-executable gcov
            --filter '(firmware|drivers|hal|boards|sim_host)/'
            --exclude-directories '.*/CMakeFiles/[0-9][^/]*'
            --exclude-unreachable-branches -j "$jobs")
gcovr "${gcovr_args[@]}" --json-summary "$summary" > /dev/null
if [[ -n "$html" ]]; then
  mkdir -p "$html"
  gcovr "${gcovr_args[@]}" --html-details "$html/index.html" > /dev/null
  echo "coverage.sh: HTML report in $html/index.html"
fi

python3 - "$summary" <<'EOF'
import collections, json, sys
files = json.load(open(sys.argv[1]))['files']
def folder(path):
    parts = path.split('/')
    if parts[0] == 'firmware' and len(parts) > 2 and parts[1] == 'modules':
        return '/'.join(parts[:3]) if len(parts) > 3 else 'firmware/modules'
    if parts[0] in ('firmware', 'drivers', 'sim_host', 'boards') and len(parts) > 2:
        return '/'.join(parts[:2])
    return parts[0]
lines = collections.defaultdict(lambda: [0, 0])
for f in files:
    lines[folder(f['filename'])][0] += f['line_covered']
    lines[folder(f['filename'])][1] += f['line_total']
order = lambda name: ({'firmware': 0, 'drivers': 1, 'hal': 2, 'boards': 3, 'sim_host': 4}.get(name.split('/')[0], 5), name)
print(f"{'folder':32s} {'lines':>7s} {'covered':>8s} {'line coverage':>14s}")
total = [0, 0]
for name in sorted(lines, key=order):
    covered, count = lines[name]
    total[0] += covered; total[1] += count
    print(f"{name:32s} {count:7d} {covered:8d} {100.0 * covered / count if count else 100.0:13.1f} %")
print(f"{'total':32s} {total[1]:7d} {total[0]:8d} {100.0 * total[0] / total[1] if total[1] else 100.0:13.1f} %")
EOF

if ((build)) && ((tests_ok == 0)); then
  echo "coverage.sh: some unit tests failed (see $dir/unit-tests.log)" >&2
  exit 1
fi
