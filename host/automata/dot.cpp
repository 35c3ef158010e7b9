#include "host/automata/dot.h"

#include "host/automata/guard_text.h"

namespace couplet::automata {

namespace {
std::string escaped(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out;
}
}  // namespace

std::string write_dot(const Buchi& b, std::string_view title) {
  std::string out = "digraph \"" + escaped(title.empty() ? "buchi" : title) + "\" {\n";
  out += "  rankdir=LR;\n";
  if (!title.empty()) out += "  label=\"" + escaped(title) + "\";\n  labelloc=\"t\";\n";
  out += "  node [shape=circle];\n";
  out += "  init [shape=point, style=invis, label=\"\"];\n";
  for (std::size_t s = 0; s < b.state_count(); ++s) {
    out += "  " + std::to_string(s) + " [label=\"" + std::to_string(s) + "\"";
    if (b.accepting[s]) out += ", shape=doublecircle";
    out += "];\n";
  }
  out += "  init -> " + std::to_string(b.initial) + ";\n";
  for (std::size_t s = 0; s < b.state_count(); ++s)
    for (const BuchiEdge& e : b.edges[s])
      out += "  " + std::to_string(s) + " -> " + std::to_string(e.target) + " [label=\"" +
             escaped(guard_text(e.guard, b.props)) + "\"];\n";
  out += "}\n";
  return out;
}

}  // namespace couplet::automata
