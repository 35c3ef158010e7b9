#include "host/automata/tgba.h"

#include <map>
#include <stdexcept>

namespace couplet::automata {

Buchi to_buchi(const Tgba& a, std::vector<std::string> props) {
  if (!a.state_based) throw std::logic_error("to_buchi needs a state-based automaton");
  Buchi b;
  b.props = std::move(props);
  const std::size_t n = a.state_count();
  std::vector<std::uint32_t> id(n, 0xffffffffu);
  std::vector<std::uint32_t> order{a.initial};
  id[a.initial] = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    std::map<std::uint32_t, bool> seen;  // visit targets in a stable order
    for (const TEdge& e : a.out[order[i]]) seen.emplace(e.dst, true);
    for (const auto& [d, unused] : seen)
      if (id[d] == 0xffffffffu) {
        id[d] = static_cast<std::uint32_t>(order.size());
        order.push_back(d);
      }
  }
  b.initial = 0;
  b.accepting.resize(order.size());
  b.edges.resize(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const std::uint32_t s = order[i];
    b.accepting[i] = a.accepting[s];
    std::map<std::uint32_t, logic::Bdd> merged;
    for (const TEdge& e : a.out[s]) {
      auto [it, fresh] = merged.emplace(id[e.dst], logic::kBddFalse);
      it->second = a.bdd->bdd_or(it->second, e.guard);
    }
    for (const auto& [d, g] : merged) {
      if (g == logic::kBddFalse) continue;
      b.edges[i].push_back({d, a.bdd->cover(g)});
    }
  }
  return b;
}

Tgba from_buchi(const Buchi& b, logic::BddManager& bdd) {
  Tgba a;
  a.bdd = &bdd;
  a.num_sets = 1;
  a.state_based = true;
  a.initial = b.initial;
  a.accepting = b.accepting;
  a.out.resize(b.state_count());
  for (std::size_t s = 0; s < b.state_count(); ++s)
    for (const BuchiEdge& e : b.edges[s])
      a.out[s].push_back({e.target, bdd.guard(e.guard), b.accepting[s] ? Marks{1} : Marks{0}});
  return a;
}

}  // namespace couplet::automata
