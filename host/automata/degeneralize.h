// Generalized Büchi (acceptance on transitions) to state-based Büchi: a level counter per state
// that advances through the acceptance sets, restricted per strongly connected component to the
// sets that matter there; a state entering a component reuses a level it already has.
#pragma once

#include <vector>

#include "host/automata/tgba.h"

namespace couplet::automata {

struct DegeneralizeOptions {
  // The acceptance sets in the order the levels visit them (a permutation of 0..num_sets-1);
  // empty: by index.
  std::vector<int> order;
  // The level a component is entered at (the initial state included) when the state has none
  // yet: the accepting top level, or level 0. Either is correct: only the cycles count.
  bool enter_at_top = false;
  std::size_t max_states = 200'000;  // UserError beyond
};

[[nodiscard]] Tgba degeneralize(const Tgba& a, const DegeneralizeOptions& options = {});

}  // namespace couplet::automata
