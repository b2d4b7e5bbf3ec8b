#!/usr/bin/env bash
# Runs clang-tidy 14 with the repository's .clang-tidy over the sources of firmware/, drivers/
# and hal/ (hal/ is headers only: its findings come through the sources that include it), using
# the host build's compile_commands.json. Prints each finding once (a header included by many
# sources is reported once) and a count per check; exits 1 when there is any finding, 0 when
# there is none, 2 when it cannot run.
#   scripts/tidy.sh [--build-dir DIR] [-j N] [FILE...]
#     --build-dir DIR  build folder holding compile_commands.json (default build/host; configured
#                      with the host preset when missing)
#     -j N             clang-tidy processes at once (default 2)
#     --unity N        sources that share their compile flags checked N to a translation unit
#                      (default 12 for the whole tree, 1 when FILEs are given): Eigen and the
#                      project's headers are parsed and matched once a unit instead of once a
#                      source, about 4x less CPU; a unit that does not compile as one (two
#                      sources defining one internal name) is checked source by source instead
#     FILE...          only these sources (default: every .cpp under firmware/, drivers/)
# CLANG_TIDY names another binary.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

build_dir=build/host
jobs=2
unity=
files=()
while (($# > 0)); do
  case "$1" in
    --build-dir) build_dir=$2; shift 2 ;;
    -j) jobs=$2; shift 2 ;;
    -j*) jobs=${1#-j}; shift ;;
    --unity) unity=$2; shift 2 ;;
    -h|--help) sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "tidy.sh: unknown option $1" >&2; exit 2 ;;
    *) files+=("$1"); shift ;;
  esac
done

clang_tidy=${CLANG_TIDY:-}
if [[ -z "$clang_tidy" ]]; then
  for candidate in clang-tidy-14 clang-tidy; do
    if command -v "$candidate" > /dev/null; then clang_tidy=$candidate; break; fi
  done
fi
if [[ -z "$clang_tidy" ]] || ! command -v "$clang_tidy" > /dev/null; then
  echo "tidy.sh: clang-tidy not found (Debian package clang-tidy-14)" >&2
  exit 2
fi

if [[ ! -f "$build_dir/compile_commands.json" ]]; then
  if [[ "$build_dir" == build/host ]]; then
    cmake --preset host > /dev/null
  fi
  [[ -f "$build_dir/compile_commands.json" ]] || {
    echo "tidy.sh: no $build_dir/compile_commands.json (configure with CMAKE_EXPORT_COMPILE_COMMANDS=ON)" >&2
    exit 2
  }
fi

given_files=${#files[@]}
if ((${#files[@]} == 0)); then
  if git -C "$root" rev-parse --is-inside-work-tree > /dev/null 2>&1; then
    mapfile -t files < <(git ls-files --cached --others --exclude-standard -- firmware drivers hal |
                         grep -E '\.(c|cc|cpp)$' | sort -u)
  else
    mapfile -t files < <(find firmware drivers hal -type f | grep -E '\.(c|cc|cpp)$' | sort)
  fi
fi

if [[ -z "$unity" ]]; then
  if ((given_files)); then unity=1; else unity=12; fi
fi
[[ "$unity" =~ ^[1-9][0-9]*$ ]] || { echo "tidy.sh: --unity takes a count from 1, not '$unity'" >&2; exit 2; }

out=$(mktemp)
units=$(mktemp -d)
trap 'rm -rf "$out" "$units"' EXIT
# Diagnostics from headers count only for the project's own firmware, driver and HAL headers
# (Eigen and the standard library are system headers and never reported).
tidy_one() {  # database folder, source: its findings on stdout
  "$clang_tidy" -p "$1" --config-file="$root/.clang-tidy" --quiet --header-filter="^$root/(firmware|drivers|hal)/" "$2" 2> /dev/null || true
}
export -f tidy_one
export clang_tidy root
run_tidy() {  # database folder, then the sources to check; each one's findings in $units/PATH.tidy
  local db=$1
  shift
  (($# > 0)) || return 0
  printf '%s\0' "$@" | xargs -0 -P "$jobs" -I{} bash -c 'tidy_one "$0" "$1" > "$2/${1//\//_}.tidy"' "$db" {} "$units"
}
# The sources to check one by one: all of them, or (units) those in no unit and those of a unit
# that found something.
alone=("${files[@]}")
if ((unity > 1)); then
  # Units of sources with the same compile flags, each a generated file that includes them, with
  # its own compile database; the sources that are in no database entry are checked alone.
  mapfile -t unit_files < <(python3 "$root/scripts/tidy_units.py" "$build_dir/compile_commands.json" "$units" \
                            "$unity" "${files[@]}")
  mapfile -t alone < "$units/alone.txt"
  run_tidy "$units" "${unit_files[@]}"
  for unit in "${unit_files[@]}"; do
    result="$units/${unit//\//_}.tidy"
    # (The unit's own lines are includes of .cpp files, which bugprone-suspicious-include names.)
    if grep -E '^/[^:]+:[0-9]+:[0-9]+: (warning|error): ' "$result" | grep -qv "^$units/"; then
      # Found something: the unit's sources are checked one by one, and only what they find
      # counts (a unit never reports): a finding may be the unit's own (two sources defining one
      # internal name, or one shadowing another's), and a source alone is what the build compiles.
      echo "tidy.sh: $(basename "$unit") has findings; its sources checked one by one" >&2
      mapfile -t members < <(sed -n 's/^#include "\(.*\)"$/\1/p' "$unit")
      alone+=("${members[@]}")
    fi
  done
  rm -f "$units"/*.tidy
fi
run_tidy "$build_dir" "${alone[@]}"
cat "$units"/*.tidy > "$out" 2> /dev/null || true

python3 - "$out" "$root" "${#files[@]}" <<'EOF'
import collections, re, sys
path, root, nfiles = sys.argv[1], sys.argv[2] + '/', sys.argv[3]
head = re.compile(r'^(/[^:]+):(\d+):(\d+): (warning|error): (.*?)(?: \[([^\]]+)\])?$')
blocks, current = {}, None
for line in open(path, errors='replace'):
    line = line.rstrip('\n')
    m = head.match(line)
    if m:
        check = ','.join(c for c in (m.group(6) or 'clang-error').split(',') if c != '-warnings-as-errors')
        key = (m.group(1), int(m.group(2)), int(m.group(3)), check)
        current = None if key in blocks else key
        if current:
            blocks[current] = [line.replace(root, '')]
    elif current and not line.endswith('warnings generated.'):
        blocks[current].append(line.replace(root, ''))
per_check = collections.Counter(k[3] for k in blocks)
for key in sorted(blocks):
    print('\n'.join(blocks[key]))
if blocks:
    print('\nfindings per check:')
    for check, n in per_check.most_common():
        print(f'  {n:4d}  {check}')
    print(f'tidy.sh: {len(blocks)} findings in {len({k[0] for k in blocks})} files '
          f'({nfiles} sources checked)', file=sys.stderr)
    sys.exit(1)
print(f'tidy.sh: no findings ({nfiles} sources checked)')
EOF
