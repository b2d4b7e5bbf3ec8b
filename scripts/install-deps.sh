#!/usr/bin/env bash
# Installs every Debian package the project needs. Idempotent: when all are present it only
# checks (dpkg-query) and returns at once; otherwise one apt-get update, then one install.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libode-dev libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev clang-format-14 clang-tidy-14
  gcc-arm-none-eabi binutils-arm-none-eabi libstdc++-arm-none-eabi-newlib libnewlib-arm-none-eabi
  qemu-system-arm
  can-utils tshark iproute2 kmod
  python3 python3-can python3-serial python3-matplotlib
  valgrind gcovr
  nodejs chromium parallel slurm-wlm munge openssh-server
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

# The npm clients the tests use as independent judges (package.json, pinned by its lock file).
install_node_clients() {
  cd "$(dirname "$0")/.."
  # The stamp is the lock file that was installed: a changed lock installs again.
  if ! cmp -s package-lock.json node_modules/.installed-lock.json; then
    echo "install-deps: npm ci (package-lock.json)"
    npm ci --no-audit --no-fund --loglevel=error
    cp package-lock.json node_modules/.installed-lock.json
  fi
}

if ((${#missing[@]} == 0)); then
  install_node_clients
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
# tshark asks whether non-root users may capture; answer for it.
echo "wireshark-common wireshark-common/install-setuid boolean false" | $SUDO debconf-set-selections
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
# Node.js may come from elsewhere with its own npm; Debian's npm only where none is.
command -v npm >/dev/null || $SUDO apt-get install -y -q --no-install-recommends npm
install_node_clients
