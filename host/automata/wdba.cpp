#include "host/automata/wdba.h"

#include <algorithm>
#include <map>

#include "host/automata/scc.h"

namespace couplet::automata {

namespace {

using logic::Bdd;
using logic::kBddFalse;
using logic::kBddTrue;

struct Dfa {
  std::vector<std::vector<TEdge>> out;  // complete: the last state is the rejecting sink
  std::vector<bool> accepting;
  std::vector<bool> transient;  // on no cycle: its label is free
  std::uint32_t initial = 0;
};

std::optional<Dfa> subsets(const Tgba& a, std::size_t max_states) {
  logic::BddManager& bdd = *a.bdd;
  std::map<std::vector<std::uint32_t>, std::uint32_t> ids;
  std::vector<std::vector<std::uint32_t>> sets;
  Dfa d;
  auto id_of = [&](std::vector<std::uint32_t> s) {
    auto [it, fresh] = ids.emplace(s, static_cast<std::uint32_t>(sets.size()));
    if (fresh) {
      sets.push_back(std::move(s));
      d.out.emplace_back();
    }
    return it->second;
  };
  id_of({a.initial});
  for (std::size_t i = 0; i < sets.size(); ++i) {
    if (sets.size() > max_states) return std::nullopt;
    std::vector<const TEdge*> edges;
    for (std::uint32_t q : sets[i])
      for (const TEdge& e : a.out[q]) edges.push_back(&e);
    // Letters split into blocks on which every edge is either enabled or not. Edges with
    // pairwise disjoint guards (a deterministic state) are their own blocks.
    std::vector<Bdd> guards;
    for (const TEdge* e : edges)
      if (std::find(guards.begin(), guards.end(), e->guard) == guards.end())
        guards.push_back(e->guard);
    bool disjoint = true;
    for (std::size_t x = 0; x < guards.size() && disjoint; ++x)
      for (std::size_t y = x + 1; y < guards.size() && disjoint; ++y)
        if (bdd.bdd_and(guards[x], guards[y]) != kBddFalse) disjoint = false;
    // Each block remembers which guards it lies inside.
    std::vector<std::pair<Bdd, std::vector<bool>>> blocks;
    if (disjoint) {
      for (std::size_t k = 0; k < guards.size(); ++k) {
        std::vector<bool> in(guards.size(), false);
        in[k] = true;
        blocks.emplace_back(guards[k], std::move(in));
      }
    } else {
      blocks.emplace_back(kBddTrue, std::vector<bool>(guards.size(), false));
      for (std::size_t k = 0; k < guards.size(); ++k) {
        std::vector<std::pair<Bdd, std::vector<bool>>> next;
        for (auto& [b, in] : blocks) {
          const Bdd inside = bdd.bdd_and(b, guards[k]);
          const Bdd outside = bdd.bdd_and_not(b, guards[k]);
          if (outside != kBddFalse) next.emplace_back(outside, in);
          if (inside != kBddFalse) {
            in[k] = true;
            next.emplace_back(inside, std::move(in));
          }
        }
        blocks = std::move(next);
        if (blocks.size() > 1024) return std::nullopt;
      }
    }
    std::map<std::uint32_t, Bdd> merged;
    for (const auto& [b, in] : blocks) {
      std::vector<std::uint32_t> t;
      for (const TEdge* e : edges) {
        const auto k = static_cast<std::size_t>(std::find(guards.begin(), guards.end(), e->guard) -
                                                guards.begin());
        if (in[k]) t.push_back(e->dst);
      }
      if (t.empty()) continue;
      std::sort(t.begin(), t.end());
      t.erase(std::unique(t.begin(), t.end()), t.end());
      const std::uint32_t dst = id_of(std::move(t));
      auto [it, fresh] = merged.emplace(dst, kBddFalse);
      it->second = bdd.bdd_or(it->second, b);
    }
    for (const auto& [dst, g] : merged) d.out[i].push_back({dst, g, 0});
  }
  // Complete with an explicit rejecting sink.
  const auto sink = static_cast<std::uint32_t>(sets.size());
  d.out.emplace_back();
  d.out[sink].push_back({sink, kBddTrue, 0});
  for (std::uint32_t s = 0; s < sink; ++s) {
    Bdd covered = kBddFalse;
    for (const TEdge& e : d.out[s]) covered = bdd.bdd_or(covered, e.guard);
    if (covered != kBddTrue) d.out[s].push_back({sink, bdd.bdd_not(covered), 0});
  }

  // A component is accepting when the original has an accepting cycle inside it.
  const std::size_t n = d.out.size();
  std::vector<std::vector<std::uint32_t>> succ(n);
  for (std::size_t s = 0; s < n; ++s)
    for (const TEdge& e : d.out[s]) succ[s].push_back(e.dst);
  const SccResult scc = strongly_connected(succ, {0});
  d.accepting.assign(n, false);
  d.transient.assign(n, true);
  for (std::size_t s = 0; s < n; ++s)
    for (std::uint32_t t : succ[s])
      if (scc.component[t] == scc.component[s]) d.transient[s] = false;
  std::vector<std::vector<std::uint32_t>> members(scc.count);
  for (std::uint32_t s = 0; s < n; ++s)
    if (scc.component[s] != SccResult::kUnreached) members[scc.component[s]].push_back(s);
  for (std::uint32_t c = 0; c < scc.count; ++c) {
    if (d.transient[members[c][0]] || members[c][0] == sink) continue;
    // Product of the component with the original automaton.
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> pid;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pstates;
    auto get = [&](std::uint32_t s, std::uint32_t q) {
      auto [it, fresh] =
          pid.emplace(std::make_pair(s, q), static_cast<std::uint32_t>(pstates.size()));
      if (fresh) pstates.emplace_back(s, q);
      return it->second;
    };
    for (std::uint32_t s : members[c])
      for (std::uint32_t q : sets[s]) get(s, q);
    std::vector<std::vector<std::uint32_t>> psucc(pstates.size());
    for (std::size_t i = 0; i < pstates.size(); ++i) {
      const auto [s, q] = pstates[i];
      for (const TEdge& e : d.out[s]) {
        if (scc.component[e.dst] != c) continue;
        for (const TEdge& f : a.out[q]) {
          if (!std::binary_search(sets[e.dst].begin(), sets[e.dst].end(), f.dst)) continue;
          if (bdd.bdd_and(e.guard, f.guard) == kBddFalse) continue;
          psucc[i].push_back(pid.at({e.dst, f.dst}));
        }
      }
    }
    std::vector<std::uint32_t> roots(pstates.size());
    for (std::uint32_t i = 0; i < roots.size(); ++i) roots[i] = i;
    const SccResult ps = strongly_connected(psucc, roots);
    std::vector<bool> cyclic(ps.count, false);
    for (std::uint32_t i = 0; i < pstates.size(); ++i)
      for (std::uint32_t j : psucc[i])
        if (ps.component[j] == ps.component[i]) cyclic[ps.component[i]] = true;
    bool acc = false;
    for (std::uint32_t i = 0; i < pstates.size() && !acc; ++i)
      if (cyclic[ps.component[i]] && a.accepting[pstates[i].second]) acc = true;
    for (std::uint32_t s : members[c]) d.accepting[s] = acc;
  }
  d.transient[sink] = false;
  return d;
}

}  // namespace

std::optional<WdbaCandidate> wdba_candidate(const Tgba& a, std::size_t max_states) {
  logic::BddManager& bdd = *a.bdd;
  const std::optional<Dfa> dfa = subsets(a, max_states);
  if (!dfa) return std::nullopt;
  const Dfa& d = *dfa;
  const std::size_t n = d.out.size();
  const auto sink = static_cast<std::uint32_t>(n - 1);

  std::optional<WdbaCandidate> best;
  for (bool transient_label : {false, true}) {
    std::vector<bool> label(n);
    for (std::size_t s = 0; s < n; ++s)
      label[s] = d.transient[s] ? transient_label : d.accepting[s];
    // Moore's partition refinement.
    std::vector<std::uint32_t> cls(n);
    for (std::size_t s = 0; s < n; ++s) cls[s] = label[s] ? 1 : 0;
    std::size_t count = 0;
    for (;;) {
      std::map<std::pair<bool, std::vector<std::pair<std::uint32_t, Bdd>>>, std::uint32_t> sig;
      std::vector<std::uint32_t> next(n);
      for (std::size_t s = 0; s < n; ++s) {
        std::map<std::uint32_t, Bdd> by_class;
        for (const TEdge& e : d.out[s]) {
          auto [it, fresh] = by_class.emplace(cls[e.dst], kBddFalse);
          it->second = bdd.bdd_or(it->second, e.guard);
        }
        std::vector<std::pair<std::uint32_t, Bdd>> key(by_class.begin(), by_class.end());
        auto [it, fresh] = sig.emplace(std::make_pair(static_cast<bool>(label[s]), std::move(key)),
                                       static_cast<std::uint32_t>(sig.size()));
        next[s] = it->second;
      }
      const std::size_t now = sig.size();
      cls = std::move(next);
      if (now == count) break;
      count = now;
    }
    // The sink's class is dropped from the automaton (it accepts nothing).
    const std::uint32_t sink_class = cls[sink];
    const auto classes = static_cast<std::uint32_t>(count);
    WdbaCandidate c;
    for (Tgba* t : {&c.automaton, &c.complement}) {
      t->bdd = a.bdd;
      t->num_sets = 1;
      t->state_based = true;
    }
    // Renumber: the automaton keeps every class but the sink's.
    std::vector<std::uint32_t> id(classes, 0);
    std::uint32_t m = 0;
    for (std::uint32_t k = 0; k < classes; ++k)
      if (k != sink_class || label[sink]) id[k] = m++;
    const bool drop_sink = !label[sink];
    c.automaton.out.resize(m);
    c.automaton.accepting.assign(m, false);
    c.complement.out.resize(classes);
    c.complement.accepting.assign(classes, false);
    std::vector<bool> done(classes, false);
    for (std::uint32_t s = 0; s < n; ++s) {
      const std::uint32_t k = cls[s];
      if (done[k]) continue;
      done[k] = true;
      std::map<std::uint32_t, Bdd> by_class;
      for (const TEdge& e : d.out[s]) {
        auto [it, fresh] = by_class.emplace(cls[e.dst], kBddFalse);
        it->second = bdd.bdd_or(it->second, e.guard);
      }
      c.complement.accepting[k] = !label[s];
      for (const auto& [t, g] : by_class) c.complement.out[k].push_back({t, g, 0});
      if (drop_sink && k == sink_class) continue;
      c.automaton.accepting[id[k]] = label[s];
      for (const auto& [t, g] : by_class)
        if (!(drop_sink && t == sink_class)) c.automaton.out[id[k]].push_back({id[t], g, 0});
    }
    if (drop_sink && cls[0] == sink_class) {  // the empty language
      c.automaton.out.assign(1, {});
      c.automaton.accepting.assign(1, false);
      c.automaton.initial = 0;
    } else {
      c.automaton.initial = id[cls[0]];
    }
    c.complement.initial = cls[0];
    for (Tgba* t : {&c.automaton, &c.complement})
      for (std::size_t s = 0; s < t->state_count(); ++s)
        for (TEdge& e : t->out[s]) e.marks = t->accepting[s] ? 1 : 0;
    if (!best || c.automaton.state_count() < best->automaton.state_count()) best = std::move(c);
  }
  return best;
}

}  // namespace couplet::automata
