// The LTL parser for the syntax users write for ltl2ba, Spot and Spin, with Spot's precedence and
// associativity. Errors come back as values (message, column, caret line); nothing is printed.
//
// Syntax: true false 1 0; propositions [a-z_][a-z0-9_]* or "quoted"; ! ~; && & /\; || | \/;
// ^ (xor); -> =>; <-> <=>; X; F <>; G []; U; R V; W; M; parentheses.
// Precedence, loosest first: -> <-> (same level, right-associative); |; ^; &;
// U R W M (right-associative); unary operators.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "host/ltl/formula.h"

namespace couplet::ltl {

inline constexpr int kMaxPropositions = 64;       // a cube is a pair of 64-bit masks
inline constexpr std::uint32_t kMaxDepth = 1000;  // operator nesting the rest of the host accepts

struct ParseError {
  std::string message;
  int column = 0;     // 1-based byte column in the parsed text
  std::string caret;  // spaces (tabs where the text has tabs) then '^' under the column
};

// One node of the parse tree, kept so that occurrences can be traced back to their columns
// (hash-consing merges equal subformulas, so the formula itself cannot).
struct SyntaxNode {
  Op op = Op::kTrue;
  int column = 0;                       // of the operator token, or of the proposition
  std::uint32_t prop = 0;               // kAp: index into ParseResult::props
  std::vector<std::uint32_t> children;  // indices into ParseResult::syntax
};

struct ParseResult {
  Formula formula;                 // null when there are errors
  std::vector<ParseError> errors;  // empty on success
  std::vector<std::string> props;  // distinct propositions, in order of first appearance
  std::vector<SyntaxNode> syntax;  // children before parents; the root is last
  std::string text;                // the parsed text, for messages

  [[nodiscard]] bool ok() const { return errors.empty(); }
};

[[nodiscard]] ParseResult parse(std::string_view text, Arena& arena);

// "column 7: expected ...\n  <text>\n  <caret>": the message with the formula and the caret under
// the column, indented by `indent` spaces. The formula line is cut around the column when long.
[[nodiscard]] std::string format_error(const ParseError& error, std::string_view text,
                                       int indent = 2);

}  // namespace couplet::ltl
