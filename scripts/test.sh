#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite through CTest: the Release build's unit,
# integration and fuzz tests, then the memory-safety suites again under AddressSanitizer and
# UndefinedBehaviorSanitizer (the model image, deployment record and wire decoders, the scenario
# loader and the planner).
set -euo pipefail
cd "$(dirname "$0")/.."

# Test-only tools: clang's libFuzzer runtime for the decoder fuzz run; Python 3 for the script
# checks (citations, configs); the JSON Schema validator that checks configs/ against
# configs/schema.json; Spin for the protocol model (spec/).
test_packages=(clang-14 libclang-rt-14-dev python3 python3-jsonschema spin)
missing=()
for p in "${test_packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "test: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

scripts/setup.sh
BUILD_DIR=${COUPLET_BUILD_DIR:-build}
ctest --test-dir "$BUILD_DIR" --output-on-failure --parallel "$(nproc)" "$@"

# The decoders and planners again, under the sanitizers.
ASAN_DIR=${COUPLET_ASAN_DIR:-build-asan}
asan_suites=(shared_image shared_wire shared_planner shared_core host_deploy host_scenario)
cmake -S . -B "$ASAN_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCOUPLET_SANITIZE=ON \
  -DCOUPLET_FUZZ=OFF >/dev/null
targets=()
for s in "${asan_suites[@]}"; do targets+=("test_$s"); done
cmake --build "$ASAN_DIR" --parallel "$(nproc)" --target "${targets[@]}"
regex="^($(IFS='|'; echo "${asan_suites[*]}"))\$"
ASAN_OPTIONS=detect_leaks=1 ctest --test-dir "$ASAN_DIR" --output-on-failure --parallel "$(nproc)" \
  -R "$regex"
