#include "host/automata/degeneralize.h"

#include <map>
#include <numeric>
#include <unordered_map>

#include "host/automata/scc.h"

namespace couplet::automata {

Tgba degeneralize(const Tgba& a, const std::vector<int>& order_in) {
  const std::size_t n = a.state_count();
  std::vector<std::vector<std::uint32_t>> succ(n);
  for (std::size_t s = 0; s < n; ++s)
    for (const TEdge& e : a.out[s]) succ[s].push_back(e.dst);
  const SccResult scc = strongly_connected(succ, {a.initial});
  const Marks all = a.all_sets();

  // Per component: the sets that are on some but not all of its inner edges, in visiting order.
  std::vector<Marks> on_some(scc.count, 0), on_all(scc.count, ~Marks{0});
  std::vector<bool> has_cycle(scc.count, false);
  for (std::size_t s = 0; s < n; ++s) {
    const std::uint32_t k = scc.component[s];
    if (k == SccResult::kUnreached) continue;
    for (const TEdge& e : a.out[s]) {
      if (scc.component[e.dst] != k) continue;
      has_cycle[k] = true;
      on_some[k] |= e.marks;
      on_all[k] &= e.marks;
    }
  }
  std::vector<int> order = order_in;
  if (order.empty()) {
    order.resize(static_cast<std::size_t>(a.num_sets));
    std::iota(order.begin(), order.end(), 0);
  }
  std::vector<std::vector<int>> levels(scc.count);  // sets visited by the counter
  std::vector<bool> accepting_comp(scc.count, false);
  for (std::uint32_t k = 0; k < scc.count; ++k) {
    if (!has_cycle[k] || (on_some[k] & all) != all) continue;
    accepting_comp[k] = true;
    for (int i : order)
      if (!((on_all[k] >> i) & 1u)) levels[k].push_back(i);
  }

  Tgba r;
  r.bdd = a.bdd;
  r.num_sets = 1;
  r.state_based = true;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> ids;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> todo;
  std::unordered_map<std::uint32_t, std::uint32_t> entry_level;
  auto id_of = [&](std::uint32_t s, std::uint32_t level) {
    auto [it, fresh] =
        ids.emplace(std::make_pair(s, level), static_cast<std::uint32_t>(todo.size()));
    if (fresh) {
      todo.emplace_back(s, level);
      const std::uint32_t k = scc.component[s];
      const std::size_t top = levels[k].size();
      r.accepting.push_back(accepting_comp[k] && level == top);
      r.out.emplace_back();
      entry_level.emplace(s, level);
    }
    return it->second;
  };
  r.initial = id_of(a.initial, 0);
  for (std::size_t i = 0; i < todo.size(); ++i) {
    const auto [s, level] = todo[i];
    const std::uint32_t k = scc.component[s];
    const std::vector<int>& lv = levels[k];
    std::map<std::uint32_t, logic::Bdd> edges;
    for (const TEdge& e : a.out[s]) {
      std::uint32_t next;
      if (scc.component[e.dst] == k) {
        if (lv.empty()) {
          next = 0;
        } else {
          std::uint32_t j = level == lv.size() ? 0 : level;
          while (j < lv.size() && ((e.marks >> lv[j]) & 1u)) ++j;
          next = j;
        }
      } else {
        // Any level is right on entering a component; reusing one avoids a copy.
        auto it = entry_level.find(e.dst);
        next = it != entry_level.end() ? it->second : 0;
      }
      const std::uint32_t d = id_of(e.dst, next);
      auto [it, fresh] = edges.emplace(d, logic::kBddFalse);
      it->second = a.bdd->bdd_or(it->second, e.guard);
    }
    for (const auto& [d, g] : edges) r.out[i].push_back({d, g, 0});
  }
  for (std::size_t s = 0; s < r.state_count(); ++s)
    for (TEdge& e : r.out[s]) e.marks = r.accepting[s] ? 1 : 0;
  return r;
}

}  // namespace couplet::automata
