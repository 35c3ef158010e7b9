// Whether a Büchi automaton accepts an ultimately periodic word u·v^ω: an accepting state on a
// cycle of the product with the word's positions, reachable from (initial, 0). The counterpart of
// ltl::evaluate for testing translations.
#pragma once

#include "host/automata/buchi.h"
#include "host/ltl/evaluate.h"

namespace couplet::automata {

// Letters use the automaton's own proposition order (bit i = b.props[i]).
[[nodiscard]] bool accepts(const Buchi& b, const ltl::LassoWord& word);

}  // namespace couplet::automata
