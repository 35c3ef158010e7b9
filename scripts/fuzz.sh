#!/usr/bin/env bash
# Builds the wire decoder's libFuzzer harness (tests/fuzz/) with clang and runs it for SECONDS
# (default 30). Exits non-zero on a crash, a sanitizer report or a broken invariant; exits 0
# with a message when clang or libFuzzer is not installed.
#   scripts/fuzz.sh [SECONDS]      environment: COUPLET_FUZZ_CXX (default clang++-14)
set -euo pipefail
cd "$(dirname "$0")/.."

SECS=${1:-30}
if ! [[ "$SECS" =~ ^[0-9]+$ ]] || [ "$SECS" -eq 0 ]; then
  echo "usage: scripts/fuzz.sh [SECONDS]  (a positive whole number, default 30)" >&2
  exit 2
fi
CXX=${COUPLET_FUZZ_CXX:-clang++-14}
OUT=build-fuzz

if ! command -v "$CXX" >/dev/null 2>&1; then
  echo "fuzz: $CXX not found; skipping the fuzz run"
  exit 0
fi
mkdir -p "$OUT/corpus" "$OUT/artifacts"
printf 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }\n' \
  >"$OUT/probe.cpp"
if ! "$CXX" -fsanitize=fuzzer "$OUT/probe.cpp" -o "$OUT/probe" >/dev/null 2>&1; then
  echo "fuzz: $CXX cannot link libFuzzer (package libclang-rt-*-dev?); skipping the fuzz run"
  exit 0
fi
if ! pkg-config --exists libsodium; then
  echo "fuzz: libsodium not found by pkg-config" >&2
  exit 2
fi

# The harness is compiled straight from the shared sources it needs, not through CMake, so it
# can use clang's instrumentation whatever compiler the main build uses.
read -r -a SODIUM_CFLAGS <<<"$(pkg-config --cflags libsodium)"
read -r -a SODIUM_LIBS <<<"$(pkg-config --libs libsodium)"
CXXFLAGS=(-std=c++20 -g -O1 -I. -Wall -Wextra -Wshadow -Wconversion -Wno-sign-conversion
  "${SODIUM_CFLAGS[@]}")
SOURCES=(shared/wire/*.cpp)
HARNESS="$OUT/wire_decode_fuzz"
SEEDER="$OUT/wire_fuzz_seeds"

stale() {  # true when $1 is missing or older than any wire or fuzz source
  [ ! -e "$1" ] || [ -n "$(find shared/wire shared/core tests/fuzz tests/shared/wire/samples.h \
    -newer "$1" -print -quit)" ]
}
if stale "$HARNESS"; then
  echo "fuzz: building $HARNESS"
  "$CXX" "${CXXFLAGS[@]}" -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
    "${SOURCES[@]}" tests/fuzz/wire_decode_fuzz.cpp "${SODIUM_LIBS[@]}" -o "$HARNESS"
fi
if stale "$SEEDER"; then
  echo "fuzz: building $SEEDER"
  "$CXX" "${CXXFLAGS[@]}" "${SOURCES[@]}" tests/fuzz/wire_fuzz_seeds.cpp "${SODIUM_LIBS[@]}" \
    -o "$SEEDER"
fi
"$SEEDER" "$OUT/corpus"

echo "fuzz: running for ${SECS}s (corpus $OUT/corpus, crashes go to $OUT/artifacts/)"
set +e
"$HARNESS" -max_total_time="$SECS" -timeout=10 -rss_limit_mb=1024 -print_final_stats=1 \
  -artifact_prefix="$OUT/artifacts/" "$OUT/corpus" 2>"$OUT/last_run.log"
rc=$?
set -e
grep -E "DONE|stat::number_of_executed_units|stat::peak_rss_mb|ERROR|SUMMARY" \
  "$OUT/last_run.log" || true
if [ "$rc" -ne 0 ]; then
  tail -n 40 "$OUT/last_run.log" >&2
  echo "fuzz: FAILED (exit $rc); the input that failed is in $OUT/artifacts/" >&2
  exit 1
fi
echo "fuzz: no crash in ${SECS}s"
