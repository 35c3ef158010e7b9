#!/usr/bin/env bash
# Model-checks spec/protocol.pml with Spin: the constants against the code, then safety (the
# Monitor's assertions: no requester in the coupled region without both switches held by live
# helpers that replied to it) and the absence of invalid end states, without failures ("core")
# and with one crash or break of any agent ("failures"); "liveness" checks the LTL property
# answered_or_warned under weak fairness; "return" checks safety when R0 (alone at the door) fails
# and comes back after its task was inherited, once broken and repaired, once crashed and restarted. Searches are bitstate (-DBITSTATE, -k3) with partial-
# order reduction; the bit array size bounds the time. Usage: spec/check.sh [core|failures|liveness]...
# Exit 0 when every check passes, 1 on a counterexample (its trail is printed), 77 without spin.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
command -v spin >/dev/null || { echo "check: spin is not installed (apt-get install spin)"; exit 77; }
"$here/check_constants.sh" >/dev/null
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp "$here/protocol.pml" "$work/"
cd "$work"
BITS=${SPEC_BITS:-21}  # 2^BITS bits of state hash (-w)
status=0
run() {  # NAME SPIN_DEFINES CC_DEFINES PAN_ARGS
  local name=$1
  spin $2 -a protocol.pml >/dev/null
  cc -O1 -w -DVECTORSZ=2048 -DBITSTATE $3 -o "pan_$name" pan.c
  local start end out
  start=$(date +%s.%N)
  out="$(./"pan_$name" $4 -w"$BITS" -k3 -m100000 2>&1 || true)"
  end=$(date +%s.%N)
  local states mem depth errors
  states="$(sed -n 's/^ *\([0-9.e+]*\) states, stored.*/\1/p' <<<"$out")"
  mem="$(sed -n 's/^ *\([0-9.]*\).total actual memory usage.*/\1/p' <<<"$out")"
  depth="$(sed -n 's/.*depth reached \([0-9]*\),.*/\1/p' <<<"$out")"
  errors="$(sed -n 's/.*errors: \([0-9]*\).*/\1/p' <<<"$out")"
  printf '%-10s states %s  depth %s  memory %s MB  time %.1f s  errors %s\n' "$name" \
    "${states:-?}" "${depth:-?}" "${mem:-?}" "$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')" \
    "${errors:-?}"
  if [ "${errors:-1}" != "0" ]; then
    echo "$out" | grep -E "assertion violated|acceptance cycle|invalid end state" || true
    [ -f protocol.pml.trail ] && "$here/trail.sh" "$work" | head -n 200
    status=1
  fi
  rm -f protocol.pml.trail
}
modes=("$@")
[ ${#modes[@]} -gt 0 ] || modes=(core failures return)
for m in "${modes[@]}"; do
  case "$m" in
    core) run core "-DMAX_FAILURES=0" "-DSAFETY -DNOCLAIM" "" ;;
    failures) run failures "-DMAX_FAILURES=1" "-DSAFETY -DNOCLAIM" "" ;;
    liveness) run liveness "-DMAX_FAILURES=1" "-DNFAIR=4" "-a -f -N answered_or_warned" ;;
    return)  # R0 alone at the door, broken and repaired, or crashed and restarted
      run return-brk "-DMAX_FAILURES=1 -DREQUESTERS=1 -DONLY_FAILS=0 -DFAIL_KIND=M_BREAK" "-DSAFETY -DNOCLAIM" ""
      run return-crs "-DMAX_FAILURES=1 -DREQUESTERS=1 -DONLY_FAILS=0 -DFAIL_KIND=M_CRASH" "-DSAFETY -DNOCLAIM" "" ;;
    old-look-ahead)  # the return check on the code before look_ahead waited for a give-back:
      # Spin must find the new request for a task given back (the check fails, exit 1)
      run old-look-ahead "-DMAX_FAILURES=1 -DREQUESTERS=1 -DONLY_FAILS=0 -DFAIL_KIND=M_BREAK -DOLD_LOOK_AHEAD" "-DSAFETY -DNOCLAIM" "" ;;
    *) echo "check: unknown check '$m' (core, failures, liveness, return, old-look-ahead)" >&2; exit 2 ;;
  esac
done
exit "$status"
