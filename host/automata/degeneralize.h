// Generalized Büchi (acceptance on transitions) to state-based Büchi: a level counter per state
// that advances through the acceptance sets, restricted per strongly connected component to the
// sets that matter there; a state entering a component reuses a level it already has.
#pragma once

#include <vector>

#include "host/automata/tgba.h"

namespace couplet::automata {

// `order`, when not empty, lists the acceptance sets in the order levels visit them (a
// permutation of 0..num_sets-1); otherwise they are visited by index.
[[nodiscard]] Tgba degeneralize(const Tgba& a, const std::vector<int>& order = {});

}  // namespace couplet::automata
