#!/usr/bin/env bash
# Regenerates the generated configs, maps and docs/depot.md from their scripts. The generators
# check what they write with `couplet check` ($COUPLET, default build/bin/couplet).
# Usage: scripts/gen_configs.sh [--check]   (--check: change nothing, regenerate into a temporary
# directory and fail, showing the difference, if any committed file is stale)
set -euo pipefail
cd "$(dirname "$0")/.."
export COUPLET=${COUPLET:-$PWD/build/bin/couplet}
if [ ! -x "$COUPLET" ]; then
  echo "gen_configs: no couplet CLI at $COUPLET (build it with scripts/setup.sh, or set COUPLET)" >&2
  exit 2
fi
check=0
case "${1:-}" in
  "") ;;
  --check) check=1 ;;
  *) echo "usage: scripts/gen_configs.sh [--check]" >&2; exit 2 ;;
esac

outputs=(
  "configs/warehouse.json|scripts/gen_warehouse.py"
  "docs/depot.md|scripts/gen_warehouse.py --doc"
  "configs/maps/depot-grid.map|scripts/gen_depot_grid.py map"
  "configs/warehouse-grid.json|scripts/gen_depot_grid.py config"
  "configs/maps/open-100.map|scripts/gen_open_map.py map"
  "configs/grid-10k.json|scripts/gen_open_map.py config"
  "configs/maps/warehouse-large.map|scripts/gen_warehouse_large.py map"
  "configs/warehouse-large.json|scripts/gen_warehouse_large.py config"
)

stale=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for entry in "${outputs[@]}"; do
  file=${entry%%|*}
  cmd=${entry#*|}
  mkdir -p "$tmp/$(dirname "$file")"
  # shellcheck disable=SC2086
  python3 $cmd >"$tmp/$file"
  if [ $check -eq 1 ]; then
    if ! cmp -s "$tmp/$file" "$file"; then
      echo "stale: $file (regenerate with scripts/gen_configs.sh)" >&2
      diff -u "$file" "$tmp/$file" | head -n 40 >&2 || true
      stale=1
    fi
  else
    mkdir -p "$(dirname "$file")"
    cp "$tmp/$file" "$file"
  fi
done
exit $stale
