#include "host/automata/lasso.h"

#include <stdexcept>

#include "host/automata/scc.h"

namespace couplet::automata {

bool accepts(const Buchi& b, const ltl::LassoWord& word) {
  if (word.loop.empty()) throw std::invalid_argument("lasso word with an empty loop");
  const std::size_t m = word.prefix.size();
  const std::size_t len = m + word.loop.size();
  const std::size_t n = b.state_count();
  auto letter = [&](std::size_t i) { return i < m ? word.prefix[i] : word.loop[i - m]; };
  auto node = [&](std::size_t q, std::size_t i) { return static_cast<std::uint32_t>(q * len + i); };
  std::vector<std::vector<std::uint32_t>> succ(n * len);
  for (std::size_t q = 0; q < n; ++q)
    for (std::size_t i = 0; i < len; ++i) {
      const std::size_t next = i + 1 < len ? i + 1 : m;
      for (const BuchiEdge& e : b.edges[q])
        if (guard_holds(e.guard, letter(i))) succ[node(q, i)].push_back(node(e.target, next));
    }
  const SccResult scc = strongly_connected(succ, {node(b.initial, 0)});
  // An accepting product node whose component has a cycle.
  std::vector<bool> cyclic(scc.count, false);
  for (std::uint32_t v = 0; v < succ.size(); ++v) {
    if (scc.component[v] == SccResult::kUnreached) continue;
    for (std::uint32_t w : succ[v])
      if (scc.component[w] == scc.component[v]) cyclic[scc.component[v]] = true;
  }
  for (std::size_t q = 0; q < n; ++q) {
    if (!b.accepting[q]) continue;
    for (std::size_t i = 0; i < len; ++i) {
      const std::uint32_t c = scc.component[node(q, i)];
      if (c != SccResult::kUnreached && cyclic[c]) return true;
    }
  }
  return false;
}

}  // namespace couplet::automata
