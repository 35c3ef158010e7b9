#!/usr/bin/env bash
# The run report in a real browser: makes a short depot run (configs/warehouse.json) with the
# test suite's simulator, writes its report with `couplet report`, opens it in headless Chromium
# through chromedriver and checks it (tests/browser/report_check.js): the screenshot is not blank,
# no JavaScript error is logged, the time slider moves the agents, Play advances the replay.
# Then a long chaos run (3000 s, 50 failures, with `couplet run --chaos`): at t = 0 the map shows
# no failure mark from the future, later the marks of the last minute, the filters hide marks.
# Installs the Debian packages chromium and chromium-driver (and nodejs) when missing.
# Usage: scripts/browser-test.sh COUPLET MAKE_RUNDIR OUTDIR   (CTest passes the built binaries)
set -euo pipefail
cd "$(dirname "$0")/.."
couplet=${1:?usage: scripts/browser-test.sh COUPLET MAKE_RUNDIR OUTDIR}
make_rundir=${2:?usage: scripts/browser-test.sh COUPLET MAKE_RUNDIR OUTDIR}
out=${3:?usage: scripts/browser-test.sh COUPLET MAKE_RUNDIR OUTDIR}
ticks=${COUPLET_BROWSER_TICKS:-480}  # 120 s of the depot at 0.25 s per tick
chaos_ticks=${COUPLET_BROWSER_CHAOS_TICKS:-12000}  # 3000 s

packages=(chromium chromium-driver)
command -v node >/dev/null || packages+=(nodejs)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "browser-test: ${missing[*]} missing; run as root to install them" >&2
    exit 1
  fi
  echo "browser-test: installing ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
chromium=/usr/lib/chromium/chromium
[ -x "$chromium" ] || chromium=$(command -v chromium)

mkdir -p "$out"
rm -rf "$out/depot-run"
"$make_rundir" configs/warehouse.json "$ticks" "$out/depot-run"
"$couplet" report "$out/depot-run" -o "$out/depot-run/report.html"
node tests/browser/report_check.js --chromedriver "$(command -v chromedriver)" \
  --chromium "$chromium" --report "$out/depot-run/report.html" --screenshot "$out/report.png"
rm -rf "$out/chaos-run"
"$couplet" run configs/warehouse.json -o "$out/chaos-run" --ticks "$chaos_ticks" --chaos 7 \
  --chaos-events 50 >"$out/chaos-run.log"
node tests/browser/report_check.js --chromedriver "$(command -v chromedriver)" \
  --chromium "$chromium" --report "$out/chaos-run/report.html" --screenshot "$out/chaos.png" \
  --history yes
