#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite through CTest, in passes, each timed:
#   1. the Release build: unit, integration, script, spec and fuzz tests (every decoder's
#      libFuzzer harness for a bounded time, tests/fuzz/);
#   2. every test suite again under AddressSanitizer and UndefinedBehaviorSanitizer (a build at
#      -O1 -g1; the process suites start its sanitized `couplet` and `couplet-agent`);
#   3. the suites that start processes or threads under ThreadSanitizer (a third build of just
#      those suites and the two binaries they start). COUPLET_TSAN=0 leaves it out.
# Every pass runs even when an earlier one has failing tests; the script then fails at the end.
# Arguments go to the first pass's ctest. COUPLET_BUILD_DIR, COUPLET_ASAN_DIR, COUPLET_TSAN_DIR
# name the build folders (default build, build-asan, build-tsan).
set -euo pipefail
cd "$(dirname "$0")/.."

# Test-only tools: clang's libFuzzer runtime for the decoder fuzz run; Python 3 for the script
# checks (citations, configs); the JSON Schema validator that checks configs/ against
# configs/schema.json; Spin for the protocol model (spec/).
test_packages=(clang-14 libclang-rt-14-dev python3 python3-jsonschema spin python3-pytest)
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

started=$SECONDS
failed=()  # the passes whose tests failed: every pass still runs, the script fails at the end
stamp() {  # stamp PASS START BUILT: how long the pass took, split into build and run
  echo "test: $1 took $((SECONDS - $2)) s (build $(($3 - $2)) s, run $((SECONDS - $3)) s)"
}

t0=$SECONDS
scripts/setup.sh
t1=$SECONDS
BUILD_DIR=${COUPLET_BUILD_DIR:-build}
ctest --test-dir "$BUILD_DIR" --output-on-failure --parallel "$(nproc)" "$@" || failed+=(release)
stamp "release pass" "$t0" "$t1"

# Every suite under ASan+UBSan but the fuzz runs (their harnesses are sanitized already), the
# Spin model check (no C++ of ours), the browser check (it drives Chromium), the Python module's
# tests (an ASan-built extension cannot load into Debian's uninstrumented python3) and the .deb
# check (it packages the build's binaries: a sanitized package is not the one shipped). The
# sanitized builds shorten the chaos soak to 720 simulated seconds (tests/extra.cmake); every
# other case runs as in Release.
t0=$SECONDS
ASAN_DIR=${COUPLET_ASAN_DIR:-build-asan}
cmake -S . -B "$ASAN_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCOUPLET_SANITIZE=ON \
  -DCOUPLET_FUZZ=OFF -DCOUPLET_PYTHON=OFF >/dev/null
cmake --build "$ASAN_DIR" --parallel "$(nproc)"
t1=$SECONDS
ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir "$ASAN_DIR" --output-on-failure --parallel "$(nproc)" \
  --label-exclude '^(fuzz|spec|browser|python|package)$' || failed+=(ASan+UBSan)
stamp "ASan+UBSan pass" "$t0" "$t1"

# The suites that start processes or threads under TSan: every suite labelled `integration`
# (whole runs, agents and meshes as processes; their test threads) and firmware_net (the agent's
# network loop), with the TSan `couplet` and `couplet-agent` they start. Reports in our code are
# fixed, not suppressed; tests/tsan.supp holds only third-party false positives, each with why.
if [ "${COUPLET_TSAN:-1}" != 0 ]; then
  t0=$SECONDS
  TSAN_DIR=${COUPLET_TSAN_DIR:-build-tsan}
  tsan_suites=(firmware_net)
  while IFS= read -r label; do
    dir=${label#tests/}
    dir=${dir%/LABEL}
    if [ "$(tr -d '[:space:]' <"$label")" = integration ]; then tsan_suites+=("${dir//\//_}"); fi
  done < <(find tests -name LABEL | sort)
  cmake -S . -B "$TSAN_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCOUPLET_SANITIZE_THREAD=ON \
    -DCOUPLET_FUZZ=OFF -DCOUPLET_PYTHON=OFF >/dev/null
  targets=(couplet couplet-agent)
  for s in "${tsan_suites[@]}"; do targets+=("test_$s"); done
  cmake --build "$TSAN_DIR" --parallel "$(nproc)" --target "${targets[@]}"
  t1=$SECONDS
  regex="^($(IFS='|'; echo "${tsan_suites[*]}"))\$"
  TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/tests/tsan.supp" \
    ctest --test-dir "$TSAN_DIR" --output-on-failure --parallel "$(nproc)" -R "$regex" ||
    failed+=(TSan)
  stamp "TSan pass" "$t0" "$t1"
else
  echo "test: TSan pass left out (COUPLET_TSAN=0)"
fi
echo "test: all passes took $((SECONDS - started)) s"
if [ ${#failed[@]} -gt 0 ]; then
  echo "test: FAILED in the ${failed[*]} pass(es)"
  exit 1
fi
