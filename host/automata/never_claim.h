// A Büchi automaton as a Spin never claim, in the layout ltl2ba prints: one label per state
// (T0_init or accept_init first, then T0_Sn and accept_Sn), one `:: (guard) -> goto` per cube,
// `accept_all: skip` for accepting states with a true self-loop. The claim accepts the
// automaton's language; give Spin the claim of the negated property, as with ltl2ba -f '!(...)'.
#pragma once

#include <string>
#include <string_view>

#include "host/automata/buchi.h"

namespace couplet::automata {

// `comment` (typically the formula) goes into the opening comment. Throws UserError when a
// proposition is not a Promela name ([A-Za-z_][A-Za-z0-9_]*).
[[nodiscard]] std::string write_never_claim(const Buchi& b, std::string_view comment = {});

}  // namespace couplet::automata
