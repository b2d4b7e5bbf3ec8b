#!/usr/bin/env bash
# same_seed.sh SITL ARGS...: flies twice with one seed and once with another; the two logs of one
# seed must be byte-identical, the other seed's must differ.
set -u
sitl=$1
shift
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$sitl" "$@" --seed 5 --log "$dir/a.csv" > "$dir/a.txt" 2>&1
"$sitl" "$@" --seed 5 --log "$dir/b.csv" > "$dir/b.txt" 2>&1
"$sitl" "$@" --seed 6 --log "$dir/c.csv" > "$dir/c.txt" 2>&1
rows=$(($(wc -l < "$dir/a.csv") - 1))
if [[ $rows -lt 1000 ]]; then echo "log too short ($rows rows)"; cat "$dir/a.txt"; exit 1; fi
if ! cmp -s "$dir/a.csv" "$dir/b.csv"; then
  echo "same seed, different logs:"; diff "$dir/a.csv" "$dir/b.csv" | head -5; exit 1
fi
if cmp -s "$dir/a.csv" "$dir/c.csv"; then echo "seeds 5 and 6 gave the same log"; exit 1; fi
echo "ok: $rows rows byte-identical for seed 5 twice ($(sha256sum < "$dir/a.csv" | cut -c1-16)), seed 6 differs"
