// Language-preserving reductions of working automata: dropping states that cannot reach an
// accepting cycle, dropping acceptance marks that cannot matter, and merging states by direct
// simulation (quotient, then removal of transitions to simulated "little brothers").
//
// `monotone` lists propositions every guard must stay monotone in (those that occur only
// positively in the formula): a reduction never makes a guard need such a proposition false.
#pragma once

#include "host/automata/tgba.h"

namespace couplet::automata {

// Transition-based: keeps the states reachable from the initial state that can reach an
// accepting cycle; clears marks outside accepting components; drops acceptance sets implied by
// others. An automaton with an empty language becomes one state without edges.
[[nodiscard]] Tgba scc_filter(const Tgba& a);

// State-based: keeps useful states; marks every state of a component whose cycles are all
// accepting as accepting; states on no cycle get `transient_accepting`.
[[nodiscard]] Tgba sba_filter(const Tgba& a, bool transient_accepting = false);

// Direct-simulation quotient with little-brother pruning; works for both kinds (a state-based
// automaton's edges carry their source's acceptance as marks). Automata larger than
// `max_states` are returned unchanged (the relation is quadratic).
[[nodiscard]] Tgba simulation_reduce(const Tgba& a, PropSet monotone,
                                     std::size_t max_states = 1000);

// Merges states that simulate each other backwards (every finite run into one is matched by a
// run into the other with the same acceptance at every position; Somenzi and Bloem's reverse
// simulation): the quotient keeps the language. Above `max_states` the automaton is returned
// unchanged.
[[nodiscard]] Tgba backward_simulation_reduce(const Tgba& a, std::size_t max_states = 1000);

// Repeats filtering and the two simulations until the size stops shrinking.
[[nodiscard]] Tgba reduce_tgba(const Tgba& a, PropSet monotone);
[[nodiscard]] Tgba reduce_sba(const Tgba& a, PropSet monotone, bool transient_accepting = false);

}  // namespace couplet::automata
