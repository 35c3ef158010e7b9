#!/usr/bin/env bash
# Regenerates the seed corpora in tests/fuzz/seeds/ from real data: the scenarios and maps in
# configs/, records and images that `couplet deploy` and `couplet build` write for them, the
# automata `couplet translate` prints for their tasks, the first lines of a real trace, and
# encoded control frames. Run it after a format change, then commit the seeds.
#   tests/fuzz/make_seeds.sh [BUILD_DIR]     (default build; needs couplet, couplet-agent and
#                                             scripts/fuzz.sh's build-fuzz/wire_seeds)
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=${1:-build}
COUPLET=$BUILD/bin/couplet
SEEDS=tests/fuzz/seeds
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
for d in deployment image hoa ltl scenario movingai trace control; do
  rm -rf "${SEEDS:?}/$d"
  mkdir -p "$SEEDS/$d"
done

small=(configs/depot-small.json configs/door-small.json configs/relay-small.json)

# Scenarios and maps as written, and a few the loader refuses.
cp "${small[@]}" configs/warehouse-grid.json "$SEEDS/scenario/"
cp tests/data/scenario/{small,syntax_error,unknown_inherit,duplicate_edge}.json "$SEEDS/scenario/"
cp configs/maps/depot-small.map configs/maps/depot-grid.map tests/data/scenario/maps/small.map \
  tests/data/scenario/maps/row_length.map "$SEEDS/movingai/"

# Tasks (LTL) of every scenario, and their automata in HOA.
i=0
for cfg in configs/*.json; do
  [ "$cfg" = configs/schema.json ] && continue
  python3 -c 'import json,sys; [print(g["task"]) for g in json.load(open(sys.argv[1]))["groups"]]' \
    "$cfg" >"$TMP/tasks"
  while IFS= read -r task; do
    printf '%s' "$task" >"$SEEDS/ltl/task_$i"
    "$COUPLET" translate "$task" --hoa >"$SEEDS/hoa/task_$i.hoa"
    i=$((i + 1))
  done <"$TMP/tasks"
done
printf '%s' '[] (a -> <> (b && X !c)) || (d U e) W f R g M h ^ i <-> j => "k l"' >"$SEEDS/ltl/syntax"
printf '%s' 'G F (a & !b) -> (c V d) /\ (e \/ true) & ~false' >"$SEEDS/ltl/syntax2"

# A deployment record (what follows the marker in an agent binary) and the model images.
"$COUPLET" deploy configs/door-small.json -o "$TMP/agents" >/dev/null
agent=$(find "$TMP/agents" -maxdepth 1 -type f -perm -u+x | sort | head -n 1)
python3 - "$agent" "$SEEDS/deployment/door-small.record" <<'PY'
import struct, sys
data = open(sys.argv[1], "rb").read()
marker = b"COUPLET-DEPLOY\x01\x7e"
at = data.index(marker) + len(marker)
total = struct.unpack_from("<I", data, at + 4)[0]
open(sys.argv[2], "wb").write(data[at:at + total])
PY
for cfg in "${small[@]}"; do
  "$COUPLET" build "$cfg" -o "$TMP/img" >/dev/null
done
for img in "$TMP"/img/*.img; do cp "$img" "$SEEDS/image/"; done

# The first lines of a real trace, and one line of every event kind of a run with a failure.
# COUPLET_SEED_TRACE / COUPLET_SEED_FAIL_TRACE: traces of earlier runs to use instead.
trace=${COUPLET_SEED_TRACE:-$TMP/run/trace.jsonl}
fail_trace=${COUPLET_SEED_FAIL_TRACE:-$TMP/fail/trace.jsonl}
[ -n "${COUPLET_SEED_TRACE:-}" ] ||
  "$COUPLET" run configs/warehouse.json -o "$TMP/run" --ticks 400 >/dev/null
[ -n "${COUPLET_SEED_FAIL_TRACE:-}" ] ||
  "$COUPLET" run configs/warehouse.json -o "$TMP/fail" --ticks 2400 --fail c2@120:crash \
    --repair c2@300 >/dev/null
head -n 40 "$trace" >"$SEEDS/trace/head.jsonl"
python3 - "$fail_trace" "$SEEDS/trace" <<'PY'
import json, sys
seen = {}
for line in open(sys.argv[1]):
    seen.setdefault(json.loads(line)["event"], line)
with open(sys.argv[2] + "/kinds.jsonl", "w") as out:
    out.writelines(seen.values())
PY

# Control payloads (type 32..37 of the wire samples), the first byte renumbered as the
# control harness reads it (0 = Start ... 5 = Stop).
mkdir -p "$TMP/wire"
build-fuzz/wire_seeds "$TMP/wire" >/dev/null
python3 - "$TMP/wire" "$SEEDS/control" <<'PY'
import os, sys
n = 0
for name in sorted(os.listdir(sys.argv[1])):
    if not name.startswith("payload_"):
        continue
    data = open(os.path.join(sys.argv[1], name), "rb").read()
    if 32 <= data[0] <= 37:
        open(os.path.join(sys.argv[2], "control_%d" % n), "wb").write(bytes([data[0] - 32]) + data[1:])
        n += 1
PY
du -sh "$SEEDS"/*
