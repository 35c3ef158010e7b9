#!/usr/bin/env bash
# Checks that the constants of spec/protocol.pml are the code's: each #define is compared with
# the constexpr (or scenario default) it names. Exit 0 when all match, 1 with the differences.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
model="${1:-$root/spec/protocol.pml}"

# value of `#define NAME V` in the model
model_value() { sed -n "s/^#define $1 \([0-9][0-9]*\).*/\1/p" "$model"; }
# value of `NAME = V` (a constexpr or a field default) in a source file
code_value() { sed -n "s/.*[^A-Za-z_]$2 = \([0-9.][0-9.]*\).*/\1/p" "$root/$1" | head -n1; }
# seconds to milliseconds (the model counts time in ms)
ms() { awk -v s="$1" 'BEGIN { printf "%d", s * 1000 + 0.5 }'; }

fail=0
check() {  # NAME_IN_MODEL EXPECTED WHERE
  local got
  got="$(model_value "$1")"
  if [ -z "$2" ]; then
    echo "check_constants: $3: not found" >&2
    fail=1
  elif [ "$got" != "$2" ]; then
    echo "check_constants: $1 is '$got' in spec/protocol.pml but $2 in $3" >&2
    fail=1
  else
    echo "$1 = $2 ($3)"
  fi
}
int() { awk -v v="$1" 'BEGIN { if (v == "") exit; printf "%d", v }'; }

check ELECTION_TIMEOUT_TICKS "$(int "$(code_value firmware/core/elections.h kTimeoutTicks)")" \
  "firmware/core/elections.h ElectionTable::kTimeoutTicks"
check FAILOVER_TIMEOUT_TICKS "$(int "$(code_value firmware/core/failover.h kTimeoutTicks)")" \
  "firmware/core/failover.h FailoverTable::kTimeoutTicks"
hb="$(code_value firmware/core/team.h kHeartbeatSeconds)"
check HEARTBEAT_MS "${hb:+$(ms "$hb")}" "firmware/core/team.h kHeartbeatSeconds"
check HEARTBEAT_MISSES "$(code_value firmware/core/team.h kHeartbeatMisses)" \
  "firmware/core/team.h kHeartbeatMisses"
check MAX_SERVED "$(code_value firmware/core/team.h kMaxServed)" "firmware/core/team.h kMaxServed"
check MAX_CONFIRM_HELPERS "$(code_value shared/logic/guard.h kMaxPropositions)" \
  "shared/logic/guard.h kMaxPropositions (wire::kMaxConfirmHelpers)"
grep -q "kMaxConfirmHelpers = kMaxPropositions" "$root/shared/wire/messages.h" || {
  echo "check_constants: shared/wire/messages.h: kMaxConfirmHelpers is no longer kMaxPropositions" >&2
  fail=1
}
tick="$(code_value host/scenario/scenario.h tick)"
check TICK_MS "${tick:+$(ms "$tick")}" "host/scenario/scenario.h run.tick default"
tu="$(code_value host/scenario/scenario.h ultimate_time)"
check ULTIMATE_MS "${tu:+$(ms "$tu")}" "host/scenario/scenario.h run.ultimate_time default (T_u)"
# The inheritance relation and the virtual order O of the depot: the model's group 0 is the
# collectors (the requesters), groups 1 and 2 the belts (the switches).
depot="$root/configs/warehouse.json"
group_facts() {  # prints INHERITS_h and IMPORTANCE_h for the model's groups, from the depot
  python3 - "$depot" <<'PY'
import json, sys
groups = json.load(open(sys.argv[1]))["groups"]
order = ["collectors", "belt_t", "belt_m"]
by_name = {g["name"]: g for g in groups}
for h, name in enumerate(order):
    g = by_name.get(name)
    if g is None:
        continue
    mask = sum(1 << order.index(n) for n in g.get("inherits", []) if n in order)
    print(f"INHERITS_{h} {mask}")
    print(f"IMPORTANCE_{h} {g.get('importance', 0)}")
PY
}
facts="$(group_facts 2>/dev/null || true)"
for name in INHERITS_0 INHERITS_1 INHERITS_2 IMPORTANCE_0 IMPORTANCE_1 IMPORTANCE_2; do
  check "$name" "$(sed -n "s/^$name \([0-9]*\)$/\1/p" <<<"$facts")" \
    "configs/warehouse.json groups (collectors, belt_t, belt_m)"
done
exit "$fail"
