// Minimal weak deterministic Büchi automata for obligation properties (Dax, Eisinger and
// Klaedtke, "Mind the gap", ATVA 2007): the subset construction, a component accepting when it
// holds an accepting cycle of the original, then minimization as a finite automaton. The result
// is only a candidate: the caller proves it equivalent before using it.
#pragma once

#include <cstddef>
#include <optional>

#include "host/automata/tgba.h"

namespace couplet::automata {

struct WdbaCandidate {
  Tgba automaton;   // state-based, deterministic, without the rejecting sink
  Tgba complement;  // the same automaton completed and with acceptance flipped
};

// Nothing when the subset construction exceeds `max_states` states.
[[nodiscard]] std::optional<WdbaCandidate> wdba_candidate(const Tgba& sba,
                                                          std::size_t max_states = 256);

}  // namespace couplet::automata
