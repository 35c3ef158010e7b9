#include "host/ltl/atoms.h"

#include <algorithm>

namespace couplet::ltl {

std::vector<AtomOccurrence> atom_occurrences(const ParseResult& parsed) {
  std::vector<AtomOccurrence> out;
  if (!parsed.ok() || parsed.syntax.empty()) return out;
  const auto& nodes = parsed.syntax;
  // Bit 0: reached positively, bit 1: negatively. Parents come after their children, so a
  // backward sweep sees every parent before its children (the parse tree is a tree).
  std::vector<std::uint8_t> polarity(nodes.size(), 0);
  polarity.back() = 1;
  for (std::size_t i = nodes.size(); i-- > 0;) {
    const SyntaxNode& n = nodes[i];
    const std::uint8_t p = polarity[i];
    const std::uint8_t flipped = static_cast<std::uint8_t>(((p & 1) << 1) | ((p >> 1) & 1));
    const std::uint8_t both = p != 0 ? 3 : 0;
    for (std::size_t c = 0; c < n.children.size(); ++c) {
      std::uint8_t q = p;
      if (n.op == Op::kNot) q = flipped;
      if (n.op == Op::kImplies && c == 0) q = flipped;
      if (n.op == Op::kEquiv || n.op == Op::kXor) q = both;
      polarity[n.children[c]] |= q;
    }
    if (n.op == Op::kAp)
      out.push_back({parsed.props[n.prop], n.column, (p & 1) != 0, (p & 2) != 0});
  }
  std::sort(out.begin(), out.end(),
            [](const AtomOccurrence& a, const AtomOccurrence& b) { return a.column < b.column; });
  return out;
}

}  // namespace couplet::ltl
