// Negation normal form: negations only on propositions; ->, <-> and xor expanded; X F G U R W M
// kept (each has its dual, so no operator needs rewriting into another).
#pragma once

#include "host/ltl/formula.h"

namespace couplet::ltl {

[[nodiscard]] Formula nnf(Formula f);
// The NNF of !f.
[[nodiscard]] Formula negated_nnf(Formula f);
// True when f is already in negation normal form.
[[nodiscard]] bool is_nnf(Formula f);

}  // namespace couplet::ltl
