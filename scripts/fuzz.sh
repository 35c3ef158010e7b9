#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz/ (one per decoder: NAME_fuzz.cpp) with clang and
# runs them. Each run exits non-zero on a crash, a sanitizer report, an uncaught exception or a
# broken invariant, and prints the executions per second and the total; exits 0 with a message
# when clang or libFuzzer is not installed.
#   scripts/fuzz.sh [SECONDS] [NAME...]   build NAME (default: every harness), run each SECONDS
#                                         (default 30; 0: build only)
#   scripts/fuzz.sh --run SECONDS NAME    run one harness built before (what CTest does)
#   scripts/fuzz.sh --list                the harness names
# Environment: COUPLET_FUZZ_CXX (default clang++-14), COUPLET_FUZZ_DIR (default build-fuzz).
set -euo pipefail
cd "$(dirname "$0")/.."

CXX=${COUPLET_FUZZ_CXX:-clang++-14}
CXX=$(command -v "$CXX" || echo "$CXX")  # one spelling, so the build does not redo itself
OUT=${COUPLET_FUZZ_DIR:-build-fuzz}
usage() {
  echo "usage: scripts/fuzz.sh [SECONDS] [NAME...] | --run SECONDS NAME | --list" >&2
  exit 2
}
all_names() {
  local f
  for f in tests/fuzz/*_fuzz.cpp; do
    f=${f##*/}
    echo "${f%_fuzz.cpp}"
  done
}
check_seconds() {
  [[ "$1" =~ ^[0-9]+$ ]] || usage
}

run_only=0
if [ "${1:-}" = "--list" ]; then
  all_names
  exit 0
elif [ "${1:-}" = "--run" ]; then
  [ $# -eq 3 ] || usage
  run_only=1
  shift
fi
SECS=${1:-30}
check_seconds "$SECS"
[ $# -gt 0 ] && shift
names=("$@")
[ ${#names[@]} -gt 0 ] || mapfile -t names < <(all_names)
for n in "${names[@]}"; do
  [ -f "tests/fuzz/${n}_fuzz.cpp" ] || { echo "fuzz: no harness tests/fuzz/${n}_fuzz.cpp" >&2; exit 2; }
done

if ! command -v "$CXX" >/dev/null 2>&1; then
  echo "fuzz: $CXX not found; skipping the fuzz run"
  exit 0
fi
mkdir -p "$OUT"

# The .cpp files a source needs: its own, then for every project header it includes
# (transitively) all the .cpp files of that header's folder.
closure() {
  local -A seen=()
  local queue=("$@") f inc c
  while [ ${#queue[@]} -gt 0 ]; do
    f=${queue[0]}
    queue=("${queue[@]:1}")
    [ -n "${seen[$f]:-}" ] && continue
    seen[$f]=1
    [[ $f == *.cpp ]] && echo "$f"
    while read -r inc; do
      [ -f "$inc" ] || continue
      queue+=("$inc")
      for c in "$(dirname "$inc")"/*.cpp; do
        [[ -f $c && $c != *_test.cpp && $c != tests/fuzz/* ]] && queue+=("$c")
      done
    done < <(sed -n 's/^#include "\(.*\)"$/\1/p' "$f")
  done
}

build() {
  printf 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }\n' \
    >"$OUT/probe.cpp"
  rm -f "$OUT/no-libfuzzer"
  if ! "$CXX" -fsanitize=fuzzer "$OUT/probe.cpp" -o "$OUT/probe" >/dev/null 2>&1; then
    echo "fuzz: $CXX cannot link libFuzzer (package libclang-rt-*-dev?); skipping the fuzz run"
    touch "$OUT/no-libfuzzer"
    return 1
  fi
  local pkg cflags="" libs=""
  for pkg in libsodium eigen3 yaml-cpp libpng; do
    if ! pkg-config --exists "$pkg"; then
      echo "fuzz: $pkg not found by pkg-config" >&2
      exit 2
    fi
    cflags+=" $(pkg-config --cflags "$pkg")"
  done
  libs=$(pkg-config --libs libsodium yaml-cpp libpng)
  # The harnesses are compiled straight from the sources they need (a generated Ninja file),
  # not through CMake, so they get clang's instrumentation whatever compiler the main build uses.
  local nj="$OUT/build.ninja" n s o objs
  {
    echo "builddir = $OUT"
    echo "cxx = $CXX"
    echo "flags = -std=c++20 -g -O1 -I. -Wall -Wextra -Wshadow -Wconversion -Wno-sign-conversion$cflags"
    echo "fuzz = -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all"
    echo "libs = $libs"
    echo "rule cc"
    echo "  command = \$cxx -MMD -MF \$out.d \$flags \$san -c \$in -o \$out"
    echo "  depfile = \$out.d"
    echo "  deps = gcc"
    echo "rule link"
    echo "  command = \$cxx \$san \$in \$libs -o \$out"
  } >"$nj"
  local -A emitted=()
  emit() {  # emit VARIANT SAN SOURCES...: object rules; sets objs
    local variant=$1 san=$2
    shift 2
    objs=""
    for s in "$@"; do
      o="$OUT/obj-$variant/${s%.cpp}.o"
      objs+=" $o"
      [ -n "${emitted[$o]:-}" ] && continue
      emitted[$o]=1
      printf 'build %s: cc %s\n  san = %s\n' "$o" "$s" "$san" >>"$nj"
    done
  }
  local targets=()
  for n in "${names[@]}"; do
    mapfile -t srcs < <(closure "tests/fuzz/${n}_fuzz.cpp")
    emit fuzz '$fuzz' "${srcs[@]}"
    printf 'build %s: link%s\n  san = -fsanitize=fuzzer,address,undefined\n' \
      "$OUT/${n}_fuzz" "$objs" >>"$nj"
    targets+=("$OUT/${n}_fuzz")
    if [ -f "tests/fuzz/${n}_seeds.cpp" ]; then  # a seed writer, when the seeds need a key
      mapfile -t srcs < <(closure "tests/fuzz/${n}_seeds.cpp")
      emit plain '' "${srcs[@]}"
      printf 'build %s: link%s\n  san =\n' "$OUT/${n}_seeds" "$objs" >>"$nj"
      targets+=("$OUT/${n}_seeds")
    fi
  done
  if ! ninja -f "$nj" -j "$(nproc)" "${targets[@]}" >"$OUT/build.log" 2>&1; then
    grep -v '^\[' "$OUT/build.log" | tail -n 60 >&2
    echo "fuzz: building the harnesses failed (log: $OUT/build.log)" >&2
    exit 1
  fi
}

# run NAME: seeds (tests/fuzz/seeds/NAME/, then what the seed writer adds) into the working
# corpus, then SECS seconds of fuzzing.
run() {
  local n=$1 corpus="$OUT/corpus/$1" log="$OUT/$1.log" rc
  if [ -e "$OUT/no-libfuzzer" ]; then
    echo "fuzz $n: no libFuzzer (see fuzz_build); skipping"
    return 0
  fi
  [ -x "$OUT/${n}_fuzz" ] || { echo "fuzz: $OUT/${n}_fuzz not built" >&2; exit 1; }
  mkdir -p "$corpus" "$OUT/artifacts"
  [ -d "tests/fuzz/seeds/$n" ] && cp -f "tests/fuzz/seeds/$n"/* "$corpus"/
  if [ -x "$OUT/${n}_seeds" ]; then "$OUT/${n}_seeds" "$corpus" >/dev/null; fi
  echo "fuzz $n: running for ${SECS}s (corpus $corpus, crashes go to $OUT/artifacts/)"
  set +e
  "$OUT/${n}_fuzz" -max_total_time="$SECS" -timeout=10 -rss_limit_mb=1024 \
    -print_final_stats=1 -artifact_prefix="$OUT/artifacts/${n}-" "$corpus" 2>"$log"
  rc=$?
  set -e
  grep -E "ERROR|SUMMARY" "$log" || true
  awk -v n="$n" '/stat::number_of_executed_units/ { runs = $2 }
    /^Done [0-9]+ runs in/ { secs = $5 }
    /stat::peak_rss_mb/ { rss = $2 }
    END { if (secs > 0) printf "fuzz %s: %d executions in %d s (%d/s), peak RSS %d MB\n",
          n, runs, secs, runs / secs, rss }' "$log"
  if [ "$rc" -ne 0 ]; then
    tail -n 40 "$log" >&2
    echo "fuzz $n: FAILED (exit $rc); the input that failed is in $OUT/artifacts/" >&2
    exit 1
  fi
  echo "fuzz $n: no crash in ${SECS}s"
}

if [ "$run_only" -eq 0 ]; then
  build || exit 0
fi
[ "$SECS" -gt 0 ] || exit 0
for n in "${names[@]}"; do run "$n"; done
