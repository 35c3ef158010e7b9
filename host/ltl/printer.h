// Formulas back to text, in Spot's syntax (G F X & | U R W M ^, constants 1 and 0) or Spin's
// ([] <> X && || U V W, true and false). Spot text parses back to the same formula. Spin has no
// M and no xor, so Spin text writes a M b as b U (a && b) and a ^ b as !(a <-> b): it parses back
// to an equivalent formula, not the same one. Those rewrites repeat an operand, so nested M grows
// the Spin text exponentially (and so does any formula whose nodes are shared); text longer than
// kMaxPrintedBytes is refused with a UserError instead of being written.
#pragma once

#include <cstddef>
#include <string>

#include "host/ltl/formula.h"

namespace couplet::ltl {

enum class Syntax { kSpot, kSpin };

inline constexpr std::size_t kMaxPrintedBytes = std::size_t{16} << 20;

[[nodiscard]] std::string to_string(Formula f, Syntax syntax = Syntax::kSpot);

// A proposition name as written in a formula: bare when it matches [a-z_][a-z0-9_]* and is not a
// keyword, otherwise in double quotes.
[[nodiscard]] std::string quote_proposition(const std::string& name);

}  // namespace couplet::ltl
