#include "host/automata/guard_text.h"

#include "host/ltl/printer.h"

namespace couplet::automata {

std::string guard_text(std::span<const Cube> guard, const std::vector<std::string>& props) {
  if (guard.empty()) return "0";
  std::string out;
  for (std::size_t c = 0; c < guard.size(); ++c) {
    if (c > 0) out += " | ";
    if (guard[c].is_true()) {
      out += "1";
      continue;
    }
    bool first = true;
    for (std::size_t i = 0; i < props.size() && i < 64; ++i) {
      const PropSet bit = PropSet{1} << i;
      if (!((guard[c].pos | guard[c].neg) & bit)) continue;
      if (!first) out += " & ";
      first = false;
      if (guard[c].neg & bit) out += '!';
      out += ltl::quote_proposition(props[i]);
    }
  }
  return out;
}

}  // namespace couplet::automata
