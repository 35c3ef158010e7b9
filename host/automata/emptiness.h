// Language emptiness of the intersection of two state-based Büchi working automata (over the
// same BDD manager): the product's components, looking for a cycle through an accepting state of
// each. Used to verify a candidate automaton before it replaces the translation's own.
#pragma once

#include <cstddef>
#include <optional>

#include "host/automata/tgba.h"
#include "host/ltl/evaluate.h"

namespace couplet::automata {

// Nothing when the product would exceed `max_states`.
[[nodiscard]] std::optional<bool> intersection_is_empty(const Tgba& a, const Tgba& b,
                                                        std::size_t max_states = 200'000);

// Whether a state-based working automaton accepts the lasso word (letters over its variables).
[[nodiscard]] bool accepts(const Tgba& a, const ltl::LassoWord& word);

// Lasso words that a state-based automaton accepts: for each edge inside a component with an
// accepting state, the word that reaches it, takes it and closes the cycle through that accepting
// state (one letter per guard). A cheap way to find a word one automaton accepts and another
// does not.
[[nodiscard]] std::vector<ltl::LassoWord> sample_accepted(const Tgba& a,
                                                          std::size_t max_words = 64);

}  // namespace couplet::automata
