#include "host/automata/reduce.h"

#include <algorithm>
#include <deque>
#include <map>

#include "host/automata/scc.h"

namespace couplet::automata {

namespace {

using logic::Bdd;
using logic::kBddFalse;

std::vector<std::vector<std::uint32_t>> successors(const Tgba& a) {
  std::vector<std::vector<std::uint32_t>> succ(a.state_count());
  for (std::size_t s = 0; s < a.state_count(); ++s)
    for (const TEdge& e : a.out[s]) succ[s].push_back(e.dst);
  return succ;
}

Tgba empty_like(const Tgba& a) {
  Tgba r;
  r.bdd = a.bdd;
  r.num_sets = a.num_sets;
  r.state_based = a.state_based;
  r.out.resize(1);
  if (a.state_based) r.accepting.assign(1, false);
  return r;
}

// The states marked in `keep`, renumbered in order; edges into dropped states go.
Tgba keep_states(const Tgba& a, const std::vector<bool>& keep) {
  std::vector<std::uint32_t> id(a.state_count(), 0);
  std::uint32_t n = 0;
  for (std::size_t s = 0; s < a.state_count(); ++s)
    if (keep[s]) id[s] = n++;
  Tgba r;
  r.bdd = a.bdd;
  r.num_sets = a.num_sets;
  r.state_based = a.state_based;
  r.initial = id[a.initial];
  r.out.resize(n);
  if (a.state_based) r.accepting.resize(n);
  for (std::size_t s = 0; s < a.state_count(); ++s) {
    if (!keep[s]) continue;
    if (a.state_based) r.accepting[id[s]] = a.accepting[s];
    for (const TEdge& e : a.out[s])
      if (keep[e.dst]) r.out[id[s]].push_back({id[e.dst], e.guard, e.marks});
  }
  return r;
}

struct Components {
  SccResult scc;
  std::vector<std::vector<std::uint32_t>> members;
  std::vector<bool> has_cycle;  // a non-trivial component (or a self-loop)
};

Components components(const Tgba& a) {
  Components c;
  c.scc = strongly_connected(successors(a), {a.initial});
  c.members.resize(c.scc.count);
  c.has_cycle.assign(c.scc.count, false);
  for (std::uint32_t s = 0; s < a.state_count(); ++s) {
    const std::uint32_t k = c.scc.component[s];
    if (k == SccResult::kUnreached) continue;
    c.members[k].push_back(s);
    for (const TEdge& e : a.out[s])
      if (c.scc.component[e.dst] == k) c.has_cycle[k] = true;
  }
  return c;
}

// Reachable states that can reach a component flagged in `good`. Components are numbered so that
// edges never go to a larger number, so one pass in increasing order settles each.
std::vector<bool> useful_states(const Tgba& a, const Components& c, const std::vector<bool>& good) {
  std::vector<bool> useful_comp(c.scc.count, false);
  for (std::uint32_t k = 0; k < c.scc.count; ++k) {
    bool u = good[k];
    for (std::uint32_t s : c.members[k]) {
      if (u) break;
      for (const TEdge& e : a.out[s]) {
        const std::uint32_t d = c.scc.component[e.dst];
        if (d != k && useful_comp[d]) {
          u = true;
          break;
        }
      }
    }
    useful_comp[k] = u;
  }
  std::vector<bool> keep(a.state_count(), false);
  for (std::uint32_t s = 0; s < a.state_count(); ++s) {
    const std::uint32_t k = c.scc.component[s];
    keep[s] = k != SccResult::kUnreached && useful_comp[k];
  }
  return keep;
}

// True when the component has no cycle avoiding its accepting states.
bool all_cycles_accepting(const Tgba& a, const Components& c, std::uint32_t k) {
  const auto& mem = c.members[k];
  std::vector<std::vector<std::uint32_t>> succ(a.state_count());
  std::vector<std::uint32_t> roots;
  for (std::uint32_t s : mem) {
    if (a.accepting[s]) continue;
    roots.push_back(s);
    for (const TEdge& e : a.out[s])
      if (c.scc.component[e.dst] == k && !a.accepting[e.dst]) succ[s].push_back(e.dst);
  }
  const SccResult inner = strongly_connected(succ, roots);
  std::vector<std::uint32_t> size(inner.count, 0);
  for (std::uint32_t s : roots) {
    ++size[inner.component[s]];
    for (std::uint32_t d : succ[s])
      if (d == s) return false;
  }
  for (std::uint32_t n : size)
    if (n > 1) return false;
  return true;
}

}  // namespace

Tgba scc_filter(const Tgba& a) {
  const Components c = components(a);
  const Marks all = a.all_sets();
  std::vector<Marks> inner(c.scc.count, 0);
  for (std::uint32_t s = 0; s < a.state_count(); ++s) {
    const std::uint32_t k = c.scc.component[s];
    if (k == SccResult::kUnreached) continue;
    for (const TEdge& e : a.out[s])
      if (c.scc.component[e.dst] == k) inner[k] |= e.marks;
  }
  std::vector<bool> accepting(c.scc.count, false);
  for (std::uint32_t k = 0; k < c.scc.count; ++k)
    accepting[k] = c.has_cycle[k] && (inner[k] & all) == all;
  const std::vector<bool> keep = useful_states(a, c, accepting);
  if (!keep[a.initial]) return empty_like(a);

  Tgba r = keep_states(a, keep);
  // Marks only matter on edges inside accepting components.
  std::vector<std::uint32_t> comp_of(r.state_count());
  for (std::uint32_t s = 0, n = 0; s < a.state_count(); ++s)
    if (keep[s]) comp_of[n++] = c.scc.component[s];
  for (std::uint32_t s = 0; s < r.state_count(); ++s)
    for (TEdge& e : r.out[s]) {
      const std::uint32_t k = comp_of[s];
      if (comp_of[e.dst] != k || !accepting[k]) e.marks = 0;
    }
  if (r.num_sets == 0) return r;

  // Drop set j when some other kept set i is a subset of it (Inf(i) gives Inf(j)), or when it
  // is on every edge that lies on a cycle.
  const int k = r.num_sets;
  std::vector<std::vector<bool>> subset(static_cast<std::size_t>(k),
                                        std::vector<bool>(static_cast<std::size_t>(k), true));
  std::vector<bool> everywhere(static_cast<std::size_t>(k), true);
  for (std::uint32_t s = 0; s < r.state_count(); ++s)
    for (const TEdge& e : r.out[s]) {
      const bool on_cycle = comp_of[e.dst] == comp_of[s];
      for (int i = 0; i < k; ++i) {
        const bool has_i = (e.marks >> i) & 1u;
        if (on_cycle && !has_i) everywhere[static_cast<std::size_t>(i)] = false;
        if (!has_i) continue;
        for (int j = 0; j < k; ++j)
          if (!((e.marks >> j) & 1u))
            subset[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = false;
      }
    }
  std::vector<bool> kept(static_cast<std::size_t>(k), true);
  for (int j = 0; j < k; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    if (everywhere[uj]) {
      kept[uj] = false;
      continue;
    }
    for (int i = 0; i < k; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      if (i == j || !kept[ui] || !subset[ui][uj]) continue;
      // Equal sets: keep the first.
      if (subset[uj][ui] && i > j) continue;
      kept[uj] = false;
      break;
    }
  }
  std::vector<int> new_index(static_cast<std::size_t>(k), -1);
  int n = 0;
  for (int i = 0; i < k; ++i)
    if (kept[static_cast<std::size_t>(i)]) new_index[static_cast<std::size_t>(i)] = n++;
  if (n == k) return r;
  for (auto& out : r.out)
    for (TEdge& e : out) {
      Marks m = 0;
      for (int i = 0; i < k; ++i)
        if (((e.marks >> i) & 1u) && new_index[static_cast<std::size_t>(i)] >= 0)
          m |= Marks{1} << new_index[static_cast<std::size_t>(i)];
      e.marks = m;
    }
  r.num_sets = n;
  return r;
}

Tgba sba_filter(const Tgba& a, bool transient_accepting) {
  const Components c = components(a);
  std::vector<bool> good(c.scc.count, false);
  for (std::uint32_t k = 0; k < c.scc.count; ++k) {
    if (!c.has_cycle[k]) continue;
    for (std::uint32_t s : c.members[k])
      if (a.accepting[s]) good[k] = true;
  }
  const std::vector<bool> keep = useful_states(a, c, good);
  if (!keep[a.initial]) return empty_like(a);
  std::vector<bool> acc = a.accepting;
  for (std::uint32_t k = 0; k < c.scc.count; ++k) {
    bool value;
    if (!c.has_cycle[k]) {
      value = transient_accepting;
    } else if (!good[k]) {
      value = false;
    } else if (all_cycles_accepting(a, c, k)) {
      value = true;
    } else {
      continue;
    }
    for (std::uint32_t s : c.members[k]) acc[s] = value;
  }
  Tgba b = a;
  b.accepting = acc;
  Tgba r = keep_states(b, keep);
  for (std::uint32_t s = 0; s < r.state_count(); ++s)
    for (TEdge& e : r.out[s]) e.marks = r.accepting[s] ? 1 : 0;
  return r;
}

namespace {

// sim[s][t]: t simulates s along `step` (every run from s is matched from t, with at least
// its marks), starting from `sim` (pairs already known not to hold are false). With a's own
// edges this is direct simulation; with the reversed edges, backward simulation.
std::vector<std::vector<bool>> greatest_simulation(const std::vector<std::vector<TEdge>>& step,
                                                   logic::BddManager& bdd,
                                                   std::vector<std::vector<bool>> sim) {
  const std::size_t n = step.size();
  std::vector<std::vector<std::uint32_t>> pred(n);
  for (std::uint32_t s = 0; s < n; ++s)
    for (const TEdge& e : step[s])
      if (pred[e.dst].empty() || pred[e.dst].back() != s) pred[e.dst].push_back(s);
  auto holds = [&](std::size_t s, std::size_t t) {
    for (const TEdge& e : step[s]) {
      Bdd cover = kBddFalse;
      for (const TEdge& f : step[t])
        if ((e.marks & ~f.marks) == 0 && sim[e.dst][f.dst]) cover = bdd.bdd_or(cover, f.guard);
      if (!bdd.implies(e.guard, cover)) return false;
    }
    return true;
  };
  // A few rounds over every pair settle dense automata cheaply; what still changes after them
  // goes through a first-in first-out worklist (a pair already waiting is not queued twice).
  bool changed = true;
  for (int round = 0; changed && round < 4; ++round) {
    changed = false;
    for (std::size_t s = 0; s < n; ++s)
      for (std::size_t t = 0; t < n; ++t)
        if (s != t && sim[s][t] && !holds(s, t)) {
          sim[s][t] = false;
          changed = true;
        }
  }
  if (!changed) return sim;
  std::deque<std::pair<std::uint32_t, std::uint32_t>> work;
  std::vector<std::vector<bool>> queued(n, std::vector<bool>(n, false));
  for (std::uint32_t s = 0; s < n; ++s)
    for (std::uint32_t t = 0; t < n; ++t)
      if (s != t && sim[s][t]) {
        work.emplace_back(s, t);
        queued[s][t] = true;
      }
  while (!work.empty()) {
    const auto [s, t] = work.front();
    work.pop_front();
    queued[s][t] = false;
    if (!sim[s][t] || holds(s, t)) continue;
    sim[s][t] = false;
    for (std::uint32_t p : pred[s])
      for (std::uint32_t q : pred[t])
        if (p != q && sim[p][q] && !queued[p][q]) {
          queued[p][q] = true;
          work.emplace_back(p, q);
        }
  }
  return sim;
}

// The relation every simulation starts from: a state-based accepting state is simulated only
// by accepting ones.
std::vector<std::vector<bool>> acceptance_respecting(const Tgba& a) {
  const std::size_t n = a.state_count();
  std::vector<std::vector<bool>> sim(n, std::vector<bool>(n, true));
  if (a.state_based)
    for (std::size_t s = 0; s < n; ++s)
      for (std::size_t t = 0; t < n; ++t)
        if (a.accepting[s] && !a.accepting[t]) sim[s][t] = false;
  return sim;
}

std::vector<std::vector<bool>> direct_simulation(const Tgba& a) {
  return greatest_simulation(a.out, *a.bdd, acceptance_respecting(a));
}

// bsim[s][t]: t simulates s backwards: every finite run into s is matched by one into t, from
// the initial state, with at least the same acceptance at every position. The initial state is
// simulated by itself only (the automaton has one).
std::vector<std::vector<bool>> backward_simulation(const Tgba& a) {
  const std::size_t n = a.state_count();
  std::vector<std::vector<TEdge>> in(n);
  for (std::uint32_t s = 0; s < n; ++s)
    for (const TEdge& e : a.out[s]) in[e.dst].push_back({s, e.guard, e.marks});
  std::vector<std::vector<bool>> sim = acceptance_respecting(a);
  for (std::size_t t = 0; t < n; ++t)
    if (t != a.initial) sim[a.initial][t] = false;
  return greatest_simulation(in, *a.bdd, std::move(sim));
}

// Classes of mutual simulation, numbered in order of their first member.
std::vector<std::uint32_t> mutual_classes(const std::vector<std::vector<bool>>& sim,
                                          std::vector<std::uint32_t>& rep) {
  const std::size_t n = sim.size();
  std::vector<std::uint32_t> cls(n);
  rep.clear();
  for (std::uint32_t s = 0; s < n; ++s) {
    bool found = false;
    for (std::uint32_t c = 0; c < rep.size(); ++c)
      if (sim[s][rep[c]] && sim[rep[c]][s]) {
        cls[s] = c;
        found = true;
        break;
      }
    if (!found) {
      cls[s] = static_cast<std::uint32_t>(rep.size());
      rep.push_back(s);
    }
  }
  return cls;
}

// The quotient of `a` by the classes `cls` (rep[c]: a member of class c): a class's edges are its
// members' edges to the classes of their targets, one per (target class, marks), guards joined.
Tgba quotient(const Tgba& a, const std::vector<std::uint32_t>& cls,
              const std::vector<std::uint32_t>& rep) {
  const std::size_t m = rep.size();
  Tgba q;
  q.bdd = a.bdd;
  q.num_sets = a.num_sets;
  q.state_based = a.state_based;
  q.initial = cls[a.initial];
  q.out.resize(m);
  if (a.state_based) {
    q.accepting.resize(m);
    for (std::size_t c = 0; c < m; ++c) q.accepting[c] = a.accepting[rep[c]];
  }
  std::vector<std::map<std::pair<std::uint32_t, Marks>, Bdd>> merged(m);
  for (std::uint32_t s = 0; s < a.state_count(); ++s)
    for (const TEdge& e : a.out[s]) {
      auto [it, fresh] = merged[cls[s]].emplace(std::make_pair(cls[e.dst], e.marks), kBddFalse);
      it->second = a.bdd->bdd_or(it->second, e.guard);
    }
  for (std::size_t c = 0; c < m; ++c)
    for (const auto& [key, g] : merged[c]) q.out[c].push_back({key.first, g, key.second});
  return q;
}

}  // namespace

Tgba simulation_reduce(const Tgba& a, PropSet monotone, std::size_t max_states) {
  const std::size_t n = a.state_count();
  if (n <= 1 || n > max_states) return a;
  logic::BddManager& bdd = *a.bdd;
  const std::vector<std::vector<bool>> sim = direct_simulation(a);

  // Classes of mutual simulation; rep[c] is the first member.
  std::vector<std::uint32_t> rep;
  const std::vector<std::uint32_t> cls = mutual_classes(sim, rep);
  const std::size_t m = rep.size();
  auto le = [&](std::uint32_t c, std::uint32_t d) { return sim[rep[c]][rep[d]]; };

  Tgba q = quotient(a, cls, rep);
  for (std::uint32_t c = 0; c < m; ++c) {
    const std::vector<TEdge> edges = std::move(q.out[c]);
    // Little brothers: on the letters where an edge to a simulating target with at least the
    // same marks exists, the edge to the simulated one is not needed.
    std::vector<TEdge> pruned;
    for (std::size_t i = 0; i < edges.size(); ++i) {
      Bdd better = kBddFalse;
      for (std::size_t j = 0; j < edges.size(); ++j) {
        if (i == j) continue;
        const TEdge &x = edges[i], &y = edges[j];
        if ((x.marks & ~y.marks) != 0 || !le(x.dst, y.dst)) continue;
        if (x.dst == y.dst && x.marks == y.marks) continue;
        better = bdd.bdd_or(better, y.guard);
      }
      Bdd g = edges[i].guard;
      if (better != kBddFalse) {
        g = bdd.bdd_and_not(g, better);
        // Keep letters back rather than make the guard need a positive-only proposition false.
        if (monotone != 0) g = bdd.bdd_and(bdd.monotone_closure(g, monotone), edges[i].guard);
      }
      if (g != kBddFalse) pruned.push_back({edges[i].dst, g, edges[i].marks});
    }
    q.out[c] = std::move(pruned);
  }
  // Pruning may leave classes unreachable.
  std::vector<bool> reach(m, false);
  std::vector<std::uint32_t> todo{q.initial};
  reach[q.initial] = true;
  while (!todo.empty()) {
    const std::uint32_t s = todo.back();
    todo.pop_back();
    for (const TEdge& e : q.out[s])
      if (!reach[e.dst]) {
        reach[e.dst] = true;
        todo.push_back(e.dst);
      }
  }
  return keep_states(q, reach);
}

Tgba backward_simulation_reduce(const Tgba& a, std::size_t max_states) {
  const std::size_t n = a.state_count();
  if (n <= 1 || n > max_states) return a;
  std::vector<std::uint32_t> rep;
  const std::vector<std::uint32_t> cls = mutual_classes(backward_simulation(a), rep);
  if (rep.size() == n) return a;
  return quotient(a, cls, rep);
}

Tgba reduce_tgba(const Tgba& a, PropSet monotone) {
  Tgba r = scc_filter(a);
  for (int round = 0; round < 8; ++round) {
    const std::size_t states = r.state_count(), edges = r.edge_count();
    const int sets = r.num_sets;
    r = scc_filter(backward_simulation_reduce(simulation_reduce(r, monotone)));
    if (r.state_count() == states && r.edge_count() == edges && r.num_sets == sets) break;
  }
  return r;
}

Tgba reduce_sba(const Tgba& a, PropSet monotone, bool transient_accepting) {
  Tgba r = sba_filter(a, transient_accepting);
  for (int round = 0; round < 8; ++round) {
    const std::size_t states = r.state_count(), edges = r.edge_count();
    r = sba_filter(backward_simulation_reduce(simulation_reduce(r, monotone)), transient_accepting);
    if (r.state_count() == states && r.edge_count() == edges) break;
  }
  return r;
}

}  // namespace couplet::automata
