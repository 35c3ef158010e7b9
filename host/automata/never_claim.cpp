#include "host/automata/never_claim.h"

#include <cctype>
#include <vector>

#include "host/util/error.h"

namespace couplet::automata {

namespace {

bool is_promela_name(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

// Spin syntax: (p && !q), (1) for the true cube.
std::string spin_cube(const Cube& c, const std::vector<std::string>& props) {
  if (c.is_true()) return "(1)";
  std::string out = "(";
  bool first = true;
  for (std::size_t i = 0; i < props.size() && i < 64; ++i) {
    const PropSet bit = PropSet{1} << i;
    if (!((c.pos | c.neg) & bit)) continue;
    if (!first) out += " && ";
    first = false;
    if (c.neg & bit) out += '!';
    out += props[i];
  }
  return out + ")";
}

// An accepting state that loops on true accepts every continuation.
bool accepts_all(const Buchi& b, std::size_t s) {
  if (!b.accepting[s]) return false;
  for (const BuchiEdge& e : b.edges[s])
    if (e.target == s)
      for (const Cube& c : e.guard)
        if (c.is_true()) return true;
  return false;
}

}  // namespace

std::string write_never_claim(const Buchi& b, std::string_view comment) {
  for (const std::string& p : b.props)
    if (!is_promela_name(p))
      throw UserError("proposition '" + p +
                      "' is not a Promela name ([A-Za-z_][A-Za-z0-9_]*); a never claim cannot "
                      "refer to it");
  const std::size_t n = b.state_count();
  std::vector<std::string> name(n);
  bool any_all = false;
  for (std::size_t s = 0; s < n; ++s) {
    const bool all = s != b.initial && accepts_all(b, s);
    any_all = any_all || all;
    if (all)
      name[s] = "accept_all";
    else if (s == b.initial)
      name[s] = b.accepting[s] ? "accept_init" : "T0_init";
    else
      name[s] = (b.accepting[s] ? "accept_S" : "T0_S") + std::to_string(s);
  }
  std::string text(comment);
  for (std::size_t at = text.find("*/"); at != std::string::npos; at = text.find("*/", at))
    text.replace(at, 2, "* /");
  std::string out = "never { /* " + text + " */\n";
  std::vector<std::size_t> order;
  if (n > 0) order.push_back(b.initial);
  for (std::size_t s = 0; s < n; ++s)
    if (s != b.initial && name[s] != "accept_all") order.push_back(s);
  for (std::size_t s : order) {
    out += name[s] + ":\n";
    std::string options;
    for (const BuchiEdge& e : b.edges[s])
      for (const Cube& c : e.guard)
        options += "\t:: " + spin_cube(c, b.props) + " -> goto " + name[e.target] + "\n";
    out += options.empty() ? "\tfalse;\n" : "\tif\n" + options + "\tfi;\n";
  }
  if (any_all) out += "accept_all:\n\tskip\n";
  out += "}\n";
  return out;
}

}  // namespace couplet::automata
