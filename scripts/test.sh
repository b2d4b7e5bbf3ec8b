#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds the host (tests, SITL, tools), the
# sanitizer build and every board, then runs CTest. Exit status is CTest's.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh

jobs=${DC_JOBS:-2}
boards=()
for preset in mps2-an386 fmuv3; do
  # A board preset builds once its folder exists (boards/<name>/CMakeLists.txt).
  [[ -f boards/$preset/CMakeLists.txt ]] && boards+=("$preset")
done

for preset in host host-asan "${boards[@]}"; do
  echo "=== build $preset"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j"$jobs"
done

echo "=== test host-asan (unit tests under AddressSanitizer and UBSan)"
ctest --preset host-asan -L unit -j"$jobs"
echo "=== test host (everything)"
ctest --preset host -j"$jobs"
