// The semantics as an oracle: exact evaluation of a formula on an ultimately periodic word
// u·v^ω, each subformula a bit per position, U/F/M as least and R/G/W as greatest fixpoints
// over the loop. Used to test the translator, never by it.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "host/ltl/formula.h"
#include "shared/logic/guard.h"

namespace couplet::ltl {

// Letters are proposition sets; bit i refers to the i-th name of the proposition list the word
// is read with. The loop must not be empty.
struct LassoWord {
  std::vector<PropSet> prefix;
  std::vector<PropSet> loop;
};

// True when the word satisfies f. Propositions of f missing from `props` are false everywhere.
[[nodiscard]] bool evaluate(Formula f, const LassoWord& word, std::span<const std::string> props);

}  // namespace couplet::ltl
