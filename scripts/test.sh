#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds the host (tests, SITL, tools), the
# sanitizer build and every board, then runs CTest. Exit status is CTest's.
#   scripts/test.sh          everything but the tests labelled "long"
#   scripts/test.sh --long   those too (HIL flights of single mission parts the full one contains)
set -euo pipefail
cd "$(dirname "$0")/.."
exclude=(-LE long)
case "${1:-}" in
  "") ;;
  --long) exclude=() ;;
  *) echo "usage: scripts/test.sh [--long]" >&2; exit 2 ;;
esac
scripts/install-deps.sh
# Everything the suite needs is installed above: a test whose tool or board image is missing
# fails here instead of skipping (tests/skip_or_fail.sh); CI=true has the same effect.
export DC_REQUIRE_ALL=1

jobs=${DC_JOBS:-2}
boards=()
for preset in mps2-an386 fmuv3; do
  # A board preset builds once its folder exists (boards/<name>/CMakeLists.txt).
  [[ -f boards/$preset/CMakeLists.txt ]] && boards+=("$preset")
done

for preset in host host-asan "${boards[@]}"; do
  echo "=== build $preset"
  cmake --preset "$preset" >/dev/null
  # The sanitizer build runs only the unit tests: it builds what they run and nothing else.
  target=()
  [[ $preset == host-asan ]] && target=(--target unit-tests)
  cmake --build --preset "$preset" -j"$jobs" "${target[@]}"
done

echo "=== test host-asan (unit tests under AddressSanitizer and UBSan)"
ctest --preset host-asan -L unit -j"$jobs"
echo "=== test host (everything${exclude:+ but the long tests})"
ctest --preset host -j"$jobs" "${exclude[@]}"
