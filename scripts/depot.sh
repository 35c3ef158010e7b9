#!/usr/bin/env bash
# Sets up, builds and runs the main job: the paper's depot (configs/warehouse.json) end to end.
# couplet run deploys one executable per agent into runs/depot/agents, starts the 14 agents as
# processes on loopback, keeps lockstep time for 600 simulated seconds, records the trace,
# verifies it against every agent's true product, prints the verification summary and writes
# the HTML report (its path is the last line).
set -euo pipefail
cd "$(dirname "$0")/.."
# Only what the run needs; scripts/test.sh builds the rest.
scripts/setup.sh --target couplet --target couplet-agent
BUILD_DIR=${COUPLET_BUILD_DIR:-build}
"$BUILD_DIR/bin/couplet" run configs/warehouse.json -o runs/depot --ticks 2400 "$@"
