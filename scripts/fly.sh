#!/usr/bin/env bash
# Builds the host tree and flies the default mission in SITL, headless, printing its summary.
# Extra arguments go to dronecourse-sitl (see README).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset host >/dev/null
cmake --build --preset host -j"${DC_JOBS:-2}"
sitl=build/host/sim_host/dronecourse-sitl
if [[ ! -x $sitl ]]; then
  echo "fly.sh: $sitl is not built yet: the simulator and SITL executable (issue 5) have not landed." >&2
  exit 1
fi
exec "$sitl" "$@"
