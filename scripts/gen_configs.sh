#!/usr/bin/env bash
# Regenerates the generated configs, maps and docs/depot.md from their scripts.
# Usage: scripts/gen_configs.sh [--check]   (--check: change nothing, fail if any file is stale)
set -euo pipefail
cd "$(dirname "$0")/.."

outputs=(
  "configs/warehouse.json|scripts/gen_warehouse.py"
  "docs/depot.md|scripts/gen_warehouse.py --doc"
  "configs/maps/depot-grid.map|scripts/gen_depot_grid.py map"
  "configs/warehouse-grid.json|scripts/gen_depot_grid.py config"
  "configs/maps/open-100.map|scripts/gen_open_map.py map"
  "configs/grid-10k.json|scripts/gen_open_map.py config"
)

stale=0
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
for entry in "${outputs[@]}"; do
  file=${entry%%|*}
  cmd=${entry#*|}
  # shellcheck disable=SC2086
  python3 $cmd >"$tmp"
  if [ "${1:-}" = "--check" ]; then
    if ! cmp -s "$tmp" "$file"; then
      echo "stale: $file (regenerate with scripts/gen_configs.sh)" >&2
      stale=1
    fi
  else
    mkdir -p "$(dirname "$file")"
    cp "$tmp" "$file"
  fi
done
exit $stale
