// Where each proposition occurs in the text and with which polarity once the formula is in
// negation normal form: what `couplet check` needs to reject remote propositions that occur
// negatively (docs/design.md §3.3) and to point at them.
#pragma once

#include <string>
#include <vector>

#include "host/ltl/parser.h"

namespace couplet::ltl {

struct AtomOccurrence {
  std::string name;
  int column = 0;         // 1-based, of the proposition in the parsed text
  bool positive = false;  // occurs under an even number of negations in NNF
  bool negative = false;  // under an odd number; an operand of <-> or ^ is both
};

// Every occurrence of a proposition in the text, in text order. Empty when the parse failed.
[[nodiscard]] std::vector<AtomOccurrence> atom_occurrences(const ParseResult& parsed);

}  // namespace couplet::ltl
