// The formula simplifier run before translation: constant folding, idempotence, X/F/G
// absorption and factoring, the pure-eventuality / purely-universal rules of Etessami and
// Holzmann, and the syntactic-implication rules of Somenzi and Bloem (as in ltl2ba and Spot's
// basic simplification). Every rule is an equivalence; each is listed (with its table row in the
// tests) in simplify.cpp. Results are in negation normal form.
#pragma once

#include "host/ltl/formula.h"

namespace couplet::ltl {

struct SimplifyOptions {
  bool implication_rules = true;  // Somenzi-Bloem rules driven by syntactic implication
};

[[nodiscard]] Formula simplify(Formula f, const SimplifyOptions& options = {});

// Sound, incomplete syntactic implication on NNF formulas (Somenzi-Bloem's f ≤ g, extended to
// F G W M): true only if every word satisfying f satisfies g.
[[nodiscard]] bool syntactically_implies(Formula f, Formula g);

}  // namespace couplet::ltl
