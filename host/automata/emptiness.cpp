#include "host/automata/emptiness.h"

#include <unordered_map>

#include "host/automata/scc.h"

namespace couplet::automata {

std::optional<bool> intersection_is_empty(const Tgba& a, const Tgba& b, std::size_t max_states) {
  logic::BddManager& bdd = *a.bdd;
  std::unordered_map<std::uint64_t, std::uint32_t> id;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> states;
  std::vector<std::vector<std::uint32_t>> succ;
  auto get = [&](std::uint32_t p, std::uint32_t q) {
    const std::uint64_t key = (static_cast<std::uint64_t>(p) << 32) | q;
    auto [it, fresh] = id.emplace(key, static_cast<std::uint32_t>(states.size()));
    if (fresh) {
      states.emplace_back(p, q);
      succ.emplace_back();
    }
    return it->second;
  };
  get(a.initial, b.initial);
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (states.size() > max_states) return std::nullopt;
    const auto [p, q] = states[i];
    for (const TEdge& e : a.out[p])
      for (const TEdge& f : b.out[q])
        if (bdd.bdd_and(e.guard, f.guard) != logic::kBddFalse) {
          const std::uint32_t t = get(e.dst, f.dst);
          succ[i].push_back(t);
        }
  }
  const SccResult scc = strongly_connected(succ, {0});
  std::vector<bool> cyclic(scc.count, false), acc_a(scc.count, false), acc_b(scc.count, false);
  for (std::uint32_t v = 0; v < states.size(); ++v) {
    const std::uint32_t c = scc.component[v];
    for (std::uint32_t w : succ[v])
      if (scc.component[w] == c) cyclic[c] = true;
    if (a.accepting[states[v].first]) acc_a[c] = true;
    if (b.accepting[states[v].second]) acc_b[c] = true;
  }
  for (std::uint32_t c = 0; c < scc.count; ++c)
    if (cyclic[c] && acc_a[c] && acc_b[c]) return false;
  return true;
}

bool accepts(const Tgba& a, const ltl::LassoWord& word) {
  const std::size_t m = word.prefix.size();
  const std::size_t len = m + word.loop.size();
  auto letter = [&](std::size_t i) { return i < m ? word.prefix[i] : word.loop[i - m]; };
  const std::size_t n = a.state_count();
  auto node = [&](std::size_t q, std::size_t i) { return static_cast<std::uint32_t>(q * len + i); };
  std::vector<std::vector<std::uint32_t>> succ(n * len);
  for (std::size_t q = 0; q < n; ++q)
    for (std::size_t i = 0; i < len; ++i) {
      const std::size_t next = i + 1 < len ? i + 1 : m;
      for (const TEdge& e : a.out[q])
        if (a.bdd->eval(e.guard, letter(i))) succ[node(q, i)].push_back(node(e.dst, next));
    }
  const SccResult scc = strongly_connected(succ, {node(a.initial, 0)});
  std::vector<bool> cyclic(scc.count, false);
  for (std::uint32_t v = 0; v < succ.size(); ++v) {
    if (scc.component[v] == SccResult::kUnreached) continue;
    for (std::uint32_t w : succ[v])
      if (scc.component[w] == scc.component[v]) cyclic[scc.component[v]] = true;
  }
  for (std::uint32_t v = 0; v < succ.size(); ++v) {
    const std::uint32_t c = scc.component[v];
    if (c != SccResult::kUnreached && cyclic[c] && a.accepting[v / len]) return true;
  }
  return false;
}

std::vector<ltl::LassoWord> sample_accepted(const Tgba& a, std::size_t max_words) {
  const std::size_t n = a.state_count();
  std::vector<std::vector<std::uint32_t>> succ(n);
  for (std::size_t s = 0; s < n; ++s)
    for (const TEdge& e : a.out[s]) succ[s].push_back(e.dst);
  const SccResult scc = strongly_connected(succ, {a.initial});
  std::vector<bool> good(scc.count, false);
  std::vector<std::uint32_t> accepting_in(scc.count, 0);  // an accepting state of the component
  for (std::uint32_t s = 0; s < n; ++s)
    if (scc.component[s] != SccResult::kUnreached && a.accepting[s]) {
      good[scc.component[s]] = true;
      accepting_in[scc.component[s]] = s;
    }
  // Shortest paths (as letters) from the initial state, and within a component back to a state.
  // `through_accepting` is set when a state after `from` on the path is accepting.
  bool through_accepting = false;
  auto path = [&](std::uint32_t from, std::uint32_t to, bool same_component,
                  std::vector<PropSet>& letters) {
    std::vector<std::int64_t> pred(n, -1);
    std::vector<PropSet> via(n, 0);
    std::vector<std::uint32_t> queue{from};
    std::vector<bool> seen(n, false);
    seen[from] = true;
    for (std::size_t i = 0; i < queue.size() && !seen[to]; ++i) {
      const std::uint32_t s = queue[i];
      for (const TEdge& e : a.out[s]) {
        if (seen[e.dst]) continue;
        if (same_component && scc.component[e.dst] != scc.component[from]) continue;
        seen[e.dst] = true;
        pred[e.dst] = s;
        via[e.dst] = a.bdd->pick_letter(e.guard);
        queue.push_back(e.dst);
      }
    }
    if (!seen[to]) return false;
    std::vector<PropSet> rev;
    for (std::uint32_t s = to; s != from; s = static_cast<std::uint32_t>(pred[s])) {
      rev.push_back(via[s]);
      if (a.accepting[s]) through_accepting = true;
    }
    letters.insert(letters.end(), rev.rbegin(), rev.rend());
    return true;
  };
  std::vector<ltl::LassoWord> words;
  for (std::uint32_t s = 0; s < n && words.size() < max_words; ++s) {
    const std::uint32_t c = scc.component[s];
    if (c == SccResult::kUnreached || !good[c]) continue;
    for (const TEdge& e : a.out[s]) {
      if (scc.component[e.dst] != c || words.size() >= max_words) continue;
      ltl::LassoWord w;
      if (!path(a.initial, s, false, w.prefix)) continue;
      w.loop.push_back(a.bdd->pick_letter(e.guard));
      // The shortest way back; through an accepting state of the component if it misses them.
      through_accepting = a.accepting[e.dst];
      ltl::LassoWord direct = w;
      if (e.dst == s || path(e.dst, s, true, direct.loop)) {
        if (through_accepting) {
          words.push_back(std::move(direct));
          continue;
        }
      }
      const std::uint32_t q = accepting_in[c];
      if (e.dst != q && !path(e.dst, q, true, w.loop)) continue;
      if (q != s && !path(q, s, true, w.loop)) continue;
      words.push_back(std::move(w));
    }
  }
  return words;
}

}  // namespace couplet::automata
