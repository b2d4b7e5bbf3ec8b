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
#     FILE...          only these sources (default: every .cpp under firmware/, drivers/)
# CLANG_TIDY names another binary.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

build_dir=build/host
jobs=2
files=()
while (($# > 0)); do
  case "$1" in
    --build-dir) build_dir=$2; shift 2 ;;
    -j) jobs=$2; shift 2 ;;
    -j*) jobs=${1#-j}; shift ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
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

if ((${#files[@]} == 0)); then
  if git -C "$root" rev-parse --is-inside-work-tree > /dev/null 2>&1; then
    mapfile -t files < <(git ls-files --cached --others --exclude-standard -- firmware drivers hal |
                         grep -E '\.(c|cc|cpp)$' | sort -u)
  else
    mapfile -t files < <(find firmware drivers hal -type f | grep -E '\.(c|cc|cpp)$' | sort)
  fi
fi

out=$(mktemp)
trap 'rm -f "$out"' EXIT
# Diagnostics from headers count only for the project's own firmware, driver and HAL headers
# (Eigen and the standard library are system headers and never reported).
printf '%s\0' "${files[@]}" |
  xargs -0 -P "$jobs" -n 4 "$clang_tidy" -p "$build_dir" --quiet \
        --header-filter="^$root/(firmware|drivers|hal)/" > "$out" 2> /dev/null || true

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
