// Formulas back to text, in Spot's syntax (G F X & | U R W M, constants 1 and 0) or Spin's
// ([] <> X && || U V W, true and false). The output parses back to the same formula.
#pragma once

#include <string>

#include "host/ltl/formula.h"

namespace couplet::ltl {

enum class Syntax { kSpot, kSpin };

[[nodiscard]] std::string to_string(Formula f, Syntax syntax = Syntax::kSpot);

// A proposition name as written in a formula: bare when it matches [a-z_][a-z0-9_]* and is not a
// keyword, otherwise in double quotes.
[[nodiscard]] std::string quote_proposition(const std::string& name);

}  // namespace couplet::ltl
