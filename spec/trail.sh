#!/usr/bin/env bash
# Prints a Spin counterexample of spec/protocol.pml readably: the messages sent and received,
# the moves, elections and failures (the model's "@" lines), then the nonzero variables of the
# last state. Usage: spec/trail.sh DIR (DIR holds protocol.pml and its .trail, as check.sh leaves
# them).
set -euo pipefail
cd "${1:-.}"
spin -t -g -k protocol.pml.trail protocol.pml 2>&1 |
  awk '/^ *@ / { sub(/^ */, ""); print; next }
       /trail ends/ { tail = 1 }
       tail && $0 !~ /= 0$/ && $0 !~ /queue [0-9]+ \(link\[[0-9]+\]\): $/ { print }'
