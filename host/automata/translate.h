// LTL to state-based Büchi automaton: simplify, Gastin-Oddoux (VWAA -> generalized Büchi),
// reduce the generalized automaton, degeneralize, reduce again. Never changes the language.
//
// Buchi::props is the formula's propositions in order of first appearance in the text (every
// proposition written, even one the simplifier removed), so bit i of every guard is the i-th
// proposition one reads from the left.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "host/automata/buchi.h"
#include "host/automata/gastin_oddoux.h"
#include "host/ltl/formula.h"
#include "host/ltl/parser.h"

namespace couplet::automata {

struct TranslateOptions {
  bool simplify = true;      // rewrite the formula first (host/ltl/simplify.h)
  bool reduce = true;        // simulation and component reductions before and after degeneralizing
  bool delay_choice = true;  // disjunctions under X choose when read (gastin_oddoux.h)
  TranslationLimits limits;
};

// A successfully parsed formula (UserError otherwise).
[[nodiscard]] Buchi translate(const ltl::ParseResult& parsed, const TranslateOptions& options = {});
// Any formula, with the proposition list to use (it must name every proposition of f).
[[nodiscard]] Buchi translate(ltl::Formula f, const std::vector<std::string>& props,
                              const TranslateOptions& options = {});
// Parses and translates; a syntax error is a UserError showing the formula and a caret.
[[nodiscard]] Buchi translate(std::string_view text, const TranslateOptions& options = {});

// Propositions (as a bit set over `props`) that occur only positively in the NNF of f.
[[nodiscard]] PropSet positive_only(ltl::Formula f, const std::vector<std::string>& props);

}  // namespace couplet::automata
