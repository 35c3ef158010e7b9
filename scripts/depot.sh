#!/usr/bin/env bash
# Sets up, builds and runs the main job on the paper's depot (configs/warehouse.json).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
BUILD_DIR=${COUPLET_BUILD_DIR:-build}
"$BUILD_DIR/bin/couplet" check configs/warehouse.json
