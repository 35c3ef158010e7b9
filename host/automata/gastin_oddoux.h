// LTL to transition-based generalized Büchi automaton by Gastin and Oddoux ("Fast LTL to Büchi
// automata translation", CAV 2001): the formula's very weak alternating automaton, whose states
// are its temporal subformulas, then the GBA on sets of them, built on the fly with dominated
// transitions dropped. One acceptance set per eventuality (F, U, M subformula).
//
// With `delay_choice`, a disjunction under X is one VWAA state that chooses its disjunct when
// it reads the next letter (as LTL3BA does) instead of guessing it a step early: a chain
// G(a | X(a | X(a | …))) then needs one configuration per depth instead of one per subset.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "host/automata/tgba.h"
#include "host/ltl/formula.h"

namespace couplet::automata {

struct TranslationLimits {
  std::size_t max_states = 50'000;          // GBA states (sets of VWAA states)
  std::size_t max_transitions = 2'000'000;  // transition combinations generated, in total
  std::size_t max_list =
      16'384;  // transitions of one state or one subformula (pruning is quadratic)
};

// `phi` must be in negation normal form; bit i of the guards is `props[i]` (every proposition of
// phi must be listed). Throws UserError when a limit is exceeded.
[[nodiscard]] Tgba gastin_oddoux(ltl::Formula phi, const std::vector<std::string>& props,
                                 logic::BddManager& bdd, const TranslationLimits& limits = {},
                                 bool delay_choice = false);

}  // namespace couplet::automata
