#!/usr/bin/env bash
# Mutation testing: applies each mutant of scripts/mutants.txt alone to a scratch copy of the
# tree (its own build folder, rebuilt incrementally), runs the `unit` then the `sim` tests, each
# stopping at the first failure, and prints a table (killed by which test, or survived) and the
# kill ratio. Not part of the default suite: it takes a rebuild and a test run per mutant.
#   scripts/mutate.sh                 every mutant
#   scripts/mutate.sh --only ID[,ID]  those (repeatable)
#   scripts/mutate.sh --list          the mutants and why each is a plausible bug
#   scripts/mutate.sh --check         only check that every mutant's text is in the tree
# Environment: DC_MUTATE_DIR (scratch copy, default build/mutate/tree), DC_JOBS (default 2).
# The table is also written to build/mutate/last-table.md. Exit status: 0 when every mutant
# applied and built, 1 when one's text is missing from the tree (before anything is built) or a
# mutant failed to build (the list needs fixing), 2 bad usage.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
list=$root/scripts/mutants.txt
tool=$root/scripts/mutants.py
scratch=${DC_MUTATE_DIR:-$root/build/mutate/tree}
jobs=${DC_JOBS:-2}
only=()
while (($#)); do
  case "$1" in
    --list) python3 "$tool" list "$list"; exit 0 ;;
    --check) python3 "$tool" check "$list" "$root"; echo "mutate: every mutant's text is in the tree"; exit 0 ;;
    --only) [[ $# -ge 2 ]] || { echo "mutate: --only takes ID[,ID...]" >&2; exit 2; }
            IFS=, read -r -a ids <<<"$2"; only+=("${ids[@]}"); shift 2 ;;
    *) echo "usage: scripts/mutate.sh [--list | --check | --only ID[,ID...]]" >&2; exit 2 ;;
  esac
done

# Fail loudly, before any build, when the list no longer matches the tree.
python3 "$tool" check "$list" "$root"
if ((${#only[@]} == 0)); then
  mapfile -t only < <(python3 "$tool" list "$list" | awk '{print $1}')
else
  for id in "${only[@]}"; do python3 "$tool" field "$list" "$id" id >/dev/null; done
fi

mkdir -p "$scratch"
python3 "$tool" sync "$root" "$scratch"
build=$scratch/build/host
echo "=== scratch copy $scratch: build (incremental)"
(cd "$scratch" && cmake --preset host >/dev/null && cmake --build --preset host -j"$jobs" >/dev/null) || {
  echo "mutate: the unmutated copy does not build" >&2; exit 1; }

# The first failing test (of a label, optionally only those matching a regex), or nothing when
# all passed.
first_failure() {  # label [regex]
  local out rc=0 select=()
  [[ -n ${2:-} ]] && select=(-R "$2")
  out=$(cd "$build" && ctest -L "$1" "${select[@]}" -j"$jobs" --stop-on-failure 2>&1) || rc=$?
  if ((rc != 0)); then
    # ctest lists the failed tests after "The following tests FAILED:" as "  NN - name (Failed)".
    local name
    name=$(awk '/The following tests FAILED:/{f=1; next} f && /-/{sub(/^[ \t]*[0-9]+ - /, ""); sub(/ \(.*$/, ""); print; exit}' <<<"$out")
    echo "${name:-ctest exit $rc}"
  fi
}

table=$root/build/mutate/last-table.md
mkdir -p "$(dirname "$table")"
rows=()
killed=0 survived=0 broken=0
trap 'for id in "${only[@]}"; do python3 "$tool" restore "$list" "$id" "$root" "$scratch"; done' EXIT
for id in "${only[@]}"; do
  file=$(python3 "$tool" field "$list" "$id" file)
  python3 "$tool" apply "$list" "$id" "$scratch"
  start=$SECONDS
  verdict=""
  if ! (cd "$scratch" && cmake --build --preset host -j"$jobs" >"$scratch/build/mutant-build.log" 2>&1); then
    verdict="BUILD FAILED"
    broken=$((broken + 1))
  else
    # The tests named in the list first (a quick kill), then every unit test, then every sim one.
    hint=$(python3 "$tool" field "$list" "$id" tests)
    failed=""
    [[ -n $hint ]] && failed=$(first_failure '^(unit|sim)$' "$hint")
    for label in unit sim; do
      [[ -n $failed ]] && break
      failed=$(first_failure "^$label\$")
    done
    [[ -n $failed ]] && verdict="killed by $failed"
    if [[ -n $verdict ]]; then killed=$((killed + 1)); else verdict="SURVIVED"; survived=$((survived + 1)); fi
  fi
  python3 "$tool" restore "$list" "$id" "$root" "$scratch"
  row="| $id | \`$file\` | $verdict | $((SECONDS - start)) s |"
  rows+=("$row")
  echo "$row"
done
# Leave the copy built as the tree is, so the next run starts incremental from it.
(cd "$scratch" && cmake --build --preset host -j"$jobs" >/dev/null 2>&1) || true

total=$((killed + survived))
ratio=$(python3 -c "print('%.1f' % (100.0 * $killed / $total) if $total else 'n/a')")
{
  echo "| mutant | file | verdict | time |"
  echo "|---|---|---|---|"
  printf '%s\n' "${rows[@]}"
  echo
  echo "Killed $killed of $total ($ratio %)$( ((broken)) && echo "; $broken did not build")."
} | tee "$table"
((broken == 0))
