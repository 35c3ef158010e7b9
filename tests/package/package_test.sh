#!/usr/bin/env bash
# The Debian package, as a user of a clean machine gets it: `cpack -G DEB` in the build folder,
# the package's fields, the package unpacked with `dpkg-deb -x`, and from the unpacked tree only
# (PATH naming nothing else): `couplet check` on a shipped scenario, a short `couplet run` that
# starts the shipped couplet-agent, the man pages, and a small CMake project that finds the
# package with find_package(couplet), links couplet::host and runs.
# Usage: tests/package/package_test.sh BUILD_DIR VERSION
set -euo pipefail
build=$(cd "$1" && pwd)
version=$2
for tool in cpack dpkg-deb cmake; do
  command -v "$tool" >/dev/null || { echo "package test: $tool not installed" >&2; exit 77; }
done
work=$(mktemp -d "${TMPDIR:-/tmp}/couplet-package.XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "package test: $*" >&2; exit 1; }

# The package.
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/pkg" >"$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log" >&2; fail "cpack failed"; }
deb=$(ls "$work"/pkg/couplet_*.deb)
field() { dpkg-deb -f "$deb" "$1"; }
[ "$(field Package)" = couplet ] || fail "Package is '$(field Package)', not couplet"
[ "$(field Version)" = "$version" ] || fail "Version is '$(field Version)', not $version"
[ -n "$(field Maintainer)" ] || fail "no Maintainer"
depends=$(field Depends)
names=" $(sed 's/ *([^)]*)//g; s/,/ /g' <<<"$depends") "
for lib in libc6 libstdc++6 libsodium23 libboost-program-options1.74.0; do
  [[ "$names" == *" $lib "* ]] || fail "Depends lacks $lib: $depends"
done
echo "package test: $(basename "$deb") in ${SECONDS} s, Depends: $depends"

root="$work/root"
dpkg-deb -x "$deb" "$root"
prefix="$root/usr"
for f in bin/couplet bin/couplet-agent share/couplet/configs/schema.json \
         share/couplet/configs/depot-small.json share/man/man1/couplet.1.gz \
         share/man/man1/couplet-agent.1.gz share/man/man1/couplet-run.1.gz \
         lib/cmake/couplet/coupletConfig.cmake include/couplet/host/automata/translate.h; do
  [ -e "$prefix/$f" ] || fail "the package has no /usr/$f"
done
for page in couplet couplet-agent couplet-run; do
  gzip -dc "$prefix/share/man/man1/$page.1.gz" | grep -q "^$page \\\\- " ||
    fail "man page $page(1) has no NAME line for $page"
done

# The programs, with nothing but the unpacked tree on PATH, run from outside the source tree.
cd "$work"
unpacked() { env -i HOME="$work" PATH="$prefix/bin" "$@"; }
unpacked couplet --version | grep -qx "couplet $version" || fail "couplet --version"
unpacked couplet check "$prefix/share/couplet/configs/depot-small.json" >"$work/check.txt" ||
  fail "couplet check on the shipped depot-small.json failed"
unpacked couplet run "$prefix/share/couplet/configs/depot-small.json" -o "$work/run" --ticks 200 \
  --no-report >"$work/run.txt" 2>&1 || { cat "$work/run.txt" >&2; fail "couplet run failed"; }
[ -s "$work/run/trace.jsonl" ] || fail "the run wrote no trace"
# The agents it deployed are copies of the shipped couplet-agent: without it the run refuses.
mv "$prefix/bin/couplet-agent" "$work/agent.moved"
if unpacked couplet run "$prefix/share/couplet/configs/depot-small.json" -o "$work/run2" \
     --ticks 10 --no-report >"$work/run2.txt" 2>&1; then
  fail "couplet run found an agent outside the unpacked tree"
fi
grep -q "cannot find couplet-agent next to couplet" "$work/run2.txt" ||
  { cat "$work/run2.txt" >&2; fail "no clear message without couplet-agent"; }
mv "$work/agent.moved" "$prefix/bin/couplet-agent"

# A consumer project against the unpacked prefix.
mkdir "$work/consumer"
cat >"$work/consumer/CMakeLists.txt" <<'EOF'
cmake_minimum_required(VERSION 3.25)
project(consumer LANGUAGES CXX)
find_package(couplet REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE couplet::host)
EOF
cat >"$work/consumer/main.cpp" <<'EOF'
#include <iostream>
#include "host/automata/translate.h"
int main(int argc, char** argv) {
  const auto b = couplet::automata::translate(argc > 1 ? argv[1] : "G F a");
  std::cout << "states=" << b.state_count() << " edges=" << b.edge_count() << "\n";
}
EOF
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
cmake -S "$work/consumer" -B "$work/consumer/build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$work/consumer.log" 2>&1 ||
  { cat "$work/consumer.log" >&2; fail "find_package(couplet) against the unpacked prefix failed"; }
grep -q "couplet_DIR:PATH=$prefix/lib/cmake/couplet" "$work/consumer/build/CMakeCache.txt" ||
  fail "find_package(couplet) found a package outside the unpacked prefix"
cmake --build "$work/consumer/build" >>"$work/consumer.log" 2>&1 ||
  { cat "$work/consumer.log" >&2; fail "the consumer did not build"; }
formula='G F a && G F b && G (a -> F c)'
got=$("$work/consumer/build/consumer" "$formula")
want=$(unpacked couplet translate --stats "$formula" | sed 's/^\(states=[0-9]* edges=[0-9]*\).*/\1/')
[ "$got" = "$want" ] || fail "the consumer printed '$got', couplet translate --stats '$want'"
echo "package test: check, run and find_package(couplet) from the unpacked package passed" \
  "(${SECONDS} s in all)"
