#!/usr/bin/env bash
# Formats the project's own C/C++ files (firmware/, drivers/, hal/, boards/, sim_host/, tests/)
# in place with clang-format 14 and the repository's .clang-format.
#   scripts/format.sh            format every file in place
#   scripts/format.sh --check    change nothing; list the files that are not formatted and exit 1
#                                when there is any (0 when all are formatted)
#   scripts/format.sh [--check] FILE...   only these files
# CLANG_FORMAT names another binary (another version formats some constructs differently).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

check=0
files=()
for arg in "$@"; do
  case "$arg" in
    --check) check=1 ;;
    -h|--help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "format.sh: unknown option $arg" >&2; exit 2 ;;
    *) files+=("$arg") ;;
  esac
done

clang_format=${CLANG_FORMAT:-}
if [[ -z "$clang_format" ]]; then
  for candidate in clang-format-14 clang-format; do
    if command -v "$candidate" > /dev/null; then clang_format=$candidate; break; fi
  done
fi
if [[ -z "$clang_format" ]] || ! command -v "$clang_format" > /dev/null; then
  echo "format.sh: clang-format not found (Debian package clang-format-14)" >&2
  exit 2
fi

if ((${#files[@]} == 0)); then
  folders=(firmware drivers hal boards sim_host tests)
  pattern='\.(c|cc|cpp|h|hh|hpp)$'
  if git -C "$root" rev-parse --is-inside-work-tree > /dev/null 2>&1; then
    # Tracked and new (not ignored) files: the build folders never count.
    mapfile -t files < <(git ls-files --cached --others --exclude-standard -- "${folders[@]}" |
                         grep -E "$pattern" | sort -u)
  else
    mapfile -t files < <(find "${folders[@]}" -type f | grep -E "$pattern" | sort)
  fi
fi
((${#files[@]} > 0)) || { echo "format.sh: no files" >&2; exit 2; }

if ((check == 0)); then
  # One process for every file: starting clang-format costs more than formatting a file.
  printf '%s\0' "${files[@]}" | xargs -0 "$clang_format" -i --style=file
  exit 0
fi

# --dry-run --Werror reports "FILE:LINE:COL: error: code should be clang-formatted" per change.
report=$(printf '%s\0' "${files[@]}" |
         xargs -0 "$clang_format" --dry-run --Werror --style=file 2>&1 > /dev/null || true)
unformatted=$(printf '%s\n' "$report" | sed -n 's/^\(.*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' |
              sort -u)
# Anything else clang-format calls an error (a file it cannot read, a bad .clang-format) is not a
# formatting finding: say so and fail differently.
other=$(printf '%s\n' "$report" | grep -E '^(error: |[^ ]+:[0-9]+:[0-9]+: error: )' |
        grep -v 'code should be clang-formatted' || true)
if [[ -n "$other" ]]; then
  printf '%s\n' "$other" >&2
  exit 2
fi
if [[ -n "$unformatted" ]]; then
  printf '%s\n' "$unformatted"
  echo "format.sh: $(printf '%s\n' "$unformatted" | wc -l) of ${#files[@]} files not formatted" \
       "(scripts/format.sh formats them)" >&2
  exit 1
fi
echo "format.sh: all ${#files[@]} files formatted"
