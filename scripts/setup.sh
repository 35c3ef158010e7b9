#!/usr/bin/env bash
# Installs the Debian packages couplet needs (only those missing) and builds it into build/:
# everything (the test suite too), or with --target only the targets named (and what they need).
# Usage: scripts/setup.sh [--target NAME]... [extra cmake args]
set -euo pipefail
cd "$(dirname "$0")/.."

targets=()
while [ $# -ge 2 ] && [ "$1" = --target ]; do
  targets+=("$2")
  shift 2
done

packages=(build-essential cmake ninja-build pkg-config libboost-dev libboost-program-options-dev
          libeigen3-dev nlohmann-json3-dev doctest-dev libsodium-dev libyaml-cpp-dev libpng-dev
          python3-dev pybind11-dev help2man)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

BUILD_DIR=${COUPLET_BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
# Ninja prints [done/total] per step.
echo "setup: building ${targets[*]:-everything} in $BUILD_DIR"
cmake --build "$BUILD_DIR" --parallel "$(nproc)" ${targets[@]+--target "${targets[@]}"}
