#include "host/build/centralized.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "host/build/fts.h"
#include "host/build/true_product.h"
#include "host/util/error.h"
#include "host/util/text.h"
#include "shared/core/csr.h"

namespace couplet::build {

namespace {

using automata::Buchi;
using scenario::Scenario;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
// Accepting visits are tracked per agent in a bitmask over the agents.
constexpr std::size_t kMaxJointAgents = 16;
// Bound on the (state in SCC, set of agents seen accepting) table of one cycle search.
constexpr std::uint64_t kMaxCycleTable = std::uint64_t{1} << 27;

// An FTS weight as the agents' planner holds it (single precision, planner::EdgeInput), so a
// joint cost is a sum of the very weights `couplet plan` sums and the two compare exactly.
double planner_weight(double metres) {
  return static_cast<double>(static_cast<float>(metres));
}

// ---- exact decimal arithmetic, base 10^9 limbs, least significant first ----

using Limbs = std::vector<std::uint32_t>;
constexpr std::uint64_t kBase = 1'000'000'000;

Limbs to_limbs(std::uint64_t v) {
  Limbs out;
  do {
    out.push_back(static_cast<std::uint32_t>(v % kBase));
    v /= kBase;
  } while (v != 0);
  return out;
}

Limbs multiply(const Limbs& a, const Limbs& b) {
  std::vector<std::uint64_t> acc(a.size() + b.size() + 1, 0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    std::uint64_t carry = 0;
    for (std::size_t j = 0; j < b.size(); ++j) {
      // < 10^18 + 10^9 + 10^9: no overflow of 64 bits.
      const std::uint64_t cur = acc[i + j] + std::uint64_t{a[i]} * b[j] + carry;
      acc[i + j] = cur % kBase;
      carry = cur / kBase;
    }
    std::size_t k = i + b.size();
    while (carry != 0) {
      const std::uint64_t cur = acc[k] + carry;
      acc[k] = cur % kBase;
      carry = cur / kBase;
      ++k;
    }
  }
  Limbs out(acc.begin(), acc.end());
  while (out.size() > 1 && out.back() == 0) out.pop_back();
  return out;
}

std::string to_decimal(const Limbs& v) {
  std::string s = std::to_string(v.back());
  for (std::size_t i = v.size() - 1; i-- > 0;) {
    std::string part = std::to_string(v[i]);
    s += std::string(9 - part.size(), '0') + part;
  }
  return s;
}

// ---- the joint model ----

struct Move {
  std::uint32_t target = 0;  // local state index region * |Q| + q
  double weight = 0.0;
  const std::vector<Cube>* guard = nullptr;
};

// What one group contributes: its FTS, NBA and the moves of each local state.
struct GroupModel {
  Fts fts;
  const Buchi* nba = nullptr;
  std::vector<std::vector<Move>> moves;  // per local state
  std::vector<PropSet> region_label;     // per workspace region, over the task's propositions
};

struct JointAgent {
  std::size_t group = 0;
  std::string id;
  std::uint32_t start = 0;  // local state
  std::uint64_t radix = 1;  // local state count
  std::uint64_t stride = 1;
};

struct JointGraph {
  std::vector<std::uint64_t> codes;  // per joint state id
  std::vector<std::uint64_t> offsets{0};
  std::vector<std::uint32_t> targets;
  std::vector<double> weights;
  std::vector<std::uint32_t> accepting;  // per state: bit i = agent i's NBA state is accepting

  [[nodiscard]] std::size_t size() const { return codes.size(); }
};

class JointModel {
 public:
  JointModel(const Scenario& scenario, const std::vector<Buchi>& per_group) {
    for (std::size_t g = 0; g < scenario.groups.size(); ++g) {
      GroupModel gm;
      gm.nba = &per_group[g];
      check_well_formed(*gm.nba);
      gm.fts = build_fts(scenario, g, gm.nba->props);
      const std::size_t q_count = gm.nba->state_count();
      gm.moves.resize(gm.fts.region_count() * q_count);
      for (std::uint32_t r = 0; r < gm.fts.region_count(); ++r)
        for (std::uint32_t q = 0; q < q_count; ++q)
          for (const FtsEdge& e : gm.fts.out[r])
            for (const automata::BuchiEdge& be : gm.nba->edges[q])
              gm.moves[r * q_count + q].push_back(
                  {static_cast<std::uint32_t>(e.to * q_count + be.target), planner_weight(e.weight),
                   &be.guard});
      gm.region_label = region_labels(scenario.workspace, gm.nba->props);
      groups_.push_back(std::move(gm));
    }
    std::uint64_t stride = 1;
    for (std::size_t g = 0; g < scenario.groups.size(); ++g) {
      const GroupModel& gm = groups_[g];
      const std::uint64_t q_count = gm.nba->state_count();
      for (std::size_t a = 0; a < scenario.groups[g].agents.size(); ++a) {
        JointAgent ja;
        ja.group = g;
        ja.id = scenario.groups[g].agents[a].id;
        ja.start = static_cast<std::uint32_t>(gm.fts.initial[a] * q_count + gm.nba->initial);
        ja.radix = gm.fts.region_count() * q_count;
        ja.stride = stride;
        // The caller has bounded the product of the radices, so this does not overflow.
        stride *= ja.radix;
        agents_.push_back(std::move(ja));
      }
    }
  }

  [[nodiscard]] const std::vector<JointAgent>& agents() const { return agents_; }

  // Distances in a relaxation of group g's own product: a move is allowed when its guard holds
  // for some value of the task's propositions other agents could make true (`free_props`), so
  // every agent's part of a joint walk is a walk here and its cost a lower bound on that part.
  // dist[p·n + t]: from local state p to t; via[p·n + t]: from p through an accepting state to t.
  // Left empty above kMaxRelaxedStates local states (the bounds then count as 0).
  struct Relaxed {
    std::uint32_t n = 0;
    std::vector<double> dist;
    std::vector<double> via;
  };
  [[nodiscard]] Relaxed relaxed(std::size_t g, PropSet free_props) const;
  [[nodiscard]] PropSet free_props(std::size_t g) const;
  [[nodiscard]] const GroupModel& group(std::size_t g) const { return groups_[g]; }

  [[nodiscard]] std::uint32_t local(std::uint64_t code, std::size_t agent) const {
    const JointAgent& a = agents_[agent];
    return static_cast<std::uint32_t>((code / a.stride) % a.radix);
  }
  [[nodiscard]] std::uint32_t region(std::size_t agent, std::uint32_t local_state) const {
    return local_state /
           static_cast<std::uint32_t>(groups_[agents_[agent].group].nba->state_count());
  }
  [[nodiscard]] std::uint32_t buchi(std::size_t agent, std::uint32_t local_state) const {
    return local_state %
           static_cast<std::uint32_t>(groups_[agents_[agent].group].nba->state_count());
  }
  [[nodiscard]] scenario::RegionId global_region(std::size_t agent,
                                                 std::uint32_t local_state) const {
    return groups_[agents_[agent].group].fts.regions[region(agent, local_state)];
  }

  // Breadth-first over the reachable joint states, storing the graph in CSR form.
  [[nodiscard]] JointGraph explore(std::uint64_t max_edges) const {
    const std::size_t n = agents_.size();
    JointGraph graph;
    std::unordered_map<std::uint64_t, std::uint32_t> id;
    auto intern = [&](std::uint64_t code) {
      auto [it, fresh] = id.emplace(code, static_cast<std::uint32_t>(graph.codes.size()));
      if (fresh) {
        if (graph.codes.size() >= kNone)
          throw UserError("centralized: more than 2^32 reachable joint states");
        graph.codes.push_back(code);
        std::uint32_t acc = 0;
        for (std::size_t i = 0; i < n; ++i) {
          const GroupModel& gm = groups_[agents_[i].group];
          if (gm.nba->accepting[buchi(i, local(code, i))]) acc |= std::uint32_t{1} << i;
        }
        graph.accepting.push_back(acc);
      }
      return it->second;
    };
    std::uint64_t init = 0;
    for (const JointAgent& a : agents_) init += a.start * a.stride;
    intern(init);

    std::vector<std::uint32_t> locals(n);
    std::vector<scenario::RegionId> occupied(n);
    std::vector<std::vector<const Move*>> enabled(n);
    std::vector<std::size_t> choice(n);
    for (std::uint32_t s = 0; s < graph.codes.size(); ++s) {
      const std::uint64_t code = graph.codes[s];
      for (std::size_t i = 0; i < n; ++i) {
        locals[i] = local(code, i);
        occupied[i] = global_region(i, locals[i]);
      }
      bool dead = false;
      for (std::size_t i = 0; i < n && !dead; ++i) {
        const GroupModel& gm = groups_[agents_[i].group];
        // docs/design.md §3.4: the global label of the state being left, restricted to i's task.
        PropSet label = 0;
        for (scenario::RegionId r : occupied) label |= gm.region_label[r];
        enabled[i].clear();
        for (const Move& m : gm.moves[locals[i]])
          if (guard_holds(*m.guard, label)) enabled[i].push_back(&m);
        dead = enabled[i].empty();
      }
      if (!dead) {
        // Every combination of the agents' enabled moves is one joint edge; since each agent's
        // (local state, next local state) pair is one move, no two combinations share a target.
        std::fill(choice.begin(), choice.end(), 0);
        while (true) {
          std::uint64_t next = 0;
          double weight = 0.0;
          for (std::size_t i = 0; i < n; ++i) {
            const Move& m = *enabled[i][choice[i]];
            next += m.target * agents_[i].stride;
            weight += m.weight;
          }
          if (graph.targets.size() >= max_edges)
            throw UserError("centralized: the reachable joint product has more than " +
                            std::to_string(max_edges) + " edges (after " +
                            std::to_string(graph.codes.size()) +
                            " states); it is too large to search here");
          const std::uint32_t t = intern(next);
          graph.targets.push_back(t);
          graph.weights.push_back(weight);
          std::size_t i = 0;
          while (i < n && ++choice[i] == enabled[i].size()) choice[i++] = 0;
          if (i == n) break;
        }
      }
      graph.offsets.push_back(graph.targets.size());
    }
    return graph;
  }

 private:
  std::vector<GroupModel> groups_;
  std::vector<JointAgent> agents_;
};

constexpr std::uint32_t kMaxRelaxedStates = 1024;

PropSet JointModel::free_props(std::size_t g) const {
  const GroupModel& gm = groups_[g];
  std::size_t agents_here = 0;
  for (const JointAgent& a : agents_) agents_here += a.group == g ? 1 : 0;
  PropSet free = 0;
  for (std::size_t h = 0; h < groups_.size(); ++h) {
    if (h == g && agents_here < 2) continue;
    for (scenario::RegionId r : groups_[h].fts.regions) free |= gm.region_label[r];
  }
  return free;
}

JointModel::Relaxed JointModel::relaxed(std::size_t g, PropSet free) const {
  const GroupModel& gm = groups_[g];
  const std::uint32_t q_count = static_cast<std::uint32_t>(gm.nba->state_count());
  Relaxed out;
  const std::size_t n = gm.moves.size();
  if (n > kMaxRelaxedStates) return out;
  out.n = static_cast<std::uint32_t>(n);
  // Adjacency of the relaxed product, forward and backward.
  std::vector<std::vector<std::pair<std::uint32_t, double>>> fwd(n), bwd(n);
  for (std::uint32_t p = 0; p < n; ++p) {
    const PropSet own = gm.fts.labels[p / q_count];
    for (const Move& m : gm.moves[p]) {
      bool possible = false;
      for (const Cube& c : *m.guard)
        possible =
            possible || (!c.is_false() && (c.pos & ~(own | free)) == 0 && (c.neg & own) == 0);
      if (!possible) continue;
      fwd[p].push_back({m.target, m.weight});
      bwd[m.target].push_back({p, m.weight});
    }
  }
  using Item = std::pair<double, std::uint32_t>;
  auto run = [&](const std::vector<std::vector<std::pair<std::uint32_t, double>>>& adj,
                 std::vector<double>& dist) {
    std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
    for (std::uint32_t p = 0; p < n; ++p)
      if (dist[p] < kInf) heap.push({dist[p], p});
    while (!heap.empty()) {
      const auto [d, u] = heap.top();
      heap.pop();
      if (d > dist[u]) continue;
      for (const auto& [v, w] : adj[u])
        if (d + w < dist[v]) {
          dist[v] = d + w;
          heap.push({d + w, v});
        }
    }
  };
  out.dist.assign(n * n, kInf);
  out.via.assign(n * n, kInf);
  std::vector<double> d(n);
  for (std::uint32_t p = 0; p < n; ++p) {
    std::fill(d.begin(), d.end(), kInf);
    d[p] = 0.0;
    run(fwd, d);
    std::copy(d.begin(), d.end(), out.dist.begin() + static_cast<std::ptrdiff_t>(p * n));
  }
  // via(·, t): backwards from every accepting a, starting at dist(a, t).
  for (std::uint32_t t = 0; t < n; ++t) {
    for (std::uint32_t a = 0; a < n; ++a)
      d[a] = gm.nba->accepting[a % q_count] ? out.dist[a * n + t] : kInf;
    run(bwd, d);
    for (std::uint32_t p = 0; p < n; ++p) out.via[p * n + t] = d[p];
  }
  return out;
}

struct ShortestPaths {
  std::vector<double> dist;
  std::vector<std::uint32_t> pred;
};

ShortestPaths dijkstra(const JointGraph& g, std::uint32_t source) {
  ShortestPaths sp{std::vector<double>(g.size(), kInf),
                   std::vector<std::uint32_t>(g.size(), kNone)};
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  sp.dist[source] = 0.0;
  heap.push({0.0, source});
  while (!heap.empty()) {
    const auto [d, u] = heap.top();
    heap.pop();
    if (d > sp.dist[u]) continue;
    for (std::uint64_t e = g.offsets[u]; e < g.offsets[u + 1]; ++e) {
      const std::uint32_t v = g.targets[e];
      const double nd = d + g.weights[e];
      if (nd < sp.dist[v]) {
        sp.dist[v] = nd;
        sp.pred[v] = u;
        heap.push({nd, v});
      }
    }
  }
  return sp;
}

// The same graph with every edge turned around.
JointGraph reversed(const JointGraph& g) {
  JointGraph r;
  const std::size_t n = g.size();
  r.offsets.assign(n + 1, 0);
  r.targets.resize(g.targets.size());
  r.weights.resize(g.weights.size());
  scatter_csr(
      n, r.offsets.data(),
      [&](const auto& f) {
        for (std::uint32_t u = 0; u < n; ++u)
          for (std::uint64_t e = g.offsets[u]; e < g.offsets[u + 1]; ++e)
            f(g.targets[e], u, g.weights[e]);
      },
      [&](std::uint64_t slot, std::uint32_t u, double w) {
        r.targets[slot] = u;
        r.weights[slot] = w;
      });
  r.codes.resize(n);
  return r;
}

// Distances from the nearest state where agent `agent` is accepting, along edges inside one
// component (a lasso's cycle never leaves its component).
std::vector<double> distance_from_accepting(const JointGraph& g, const JointGraph& sources_of,
                                            const std::vector<std::uint32_t>& comp,
                                            std::size_t agent) {
  std::vector<double> dist(g.size(), kInf);
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  for (std::uint32_t s = 0; s < sources_of.accepting.size(); ++s)
    if ((sources_of.accepting[s] >> agent) & 1) {
      dist[s] = 0.0;
      heap.push({0.0, s});
    }
  while (!heap.empty()) {
    const auto [d, u] = heap.top();
    heap.pop();
    if (d > dist[u]) continue;
    for (std::uint64_t e = g.offsets[u]; e < g.offsets[u + 1]; ++e) {
      const std::uint32_t v = g.targets[e];
      if (comp[v] != comp[u]) continue;
      const double nd = d + g.weights[e];
      if (nd < dist[v]) {
        dist[v] = nd;
        heap.push({nd, v});
      }
    }
  }
  return dist;
}

// Tarjan's strongly connected components, iteratively (the joint graph can be deep).
std::vector<std::uint32_t> components(const JointGraph& g, std::uint32_t& count) {
  const std::size_t n = g.size();
  std::vector<std::uint32_t> index(n, kNone), low(n, 0), comp(n, kNone);
  std::vector<std::uint32_t> stack;
  std::vector<bool> on_stack(n, false);
  std::vector<std::pair<std::uint32_t, std::uint64_t>> call;  // (state, next edge)
  std::uint32_t next_index = 0;
  count = 0;
  for (std::uint32_t root = 0; root < n; ++root) {
    if (index[root] != kNone) continue;
    call.push_back({root, g.offsets[root]});
    index[root] = low[root] = next_index++;
    stack.push_back(root);
    on_stack[root] = true;
    while (!call.empty()) {
      auto& [u, e] = call.back();
      if (e < g.offsets[u + 1]) {
        const std::uint32_t v = g.targets[e++];
        if (index[v] == kNone) {
          index[v] = low[v] = next_index++;
          stack.push_back(v);
          on_stack[v] = true;
          call.push_back({v, g.offsets[v]});
        } else if (on_stack[v]) {
          low[u] = std::min(low[u], index[v]);
        }
        continue;
      }
      const std::uint32_t done = u;
      call.pop_back();
      if (!call.empty()) low[call.back().first] = std::min(low[call.back().first], low[done]);
      if (low[done] == index[done]) {
        std::uint32_t w = kNone;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = false;
          comp[w] = count;
        } while (w != done);
        ++count;
      }
    }
  }
  return comp;
}

struct Cycle {
  double cost = kInf;
  std::vector<std::uint32_t> states;  // after the loop state, ending with it
};

// For every agent, how far each state is from the nearest state where the agent is accepting
// (to_accepting) and how far the nearest such state is from it (from_accepting), along edges
// inside one component.
struct AcceptingDistances {
  std::vector<std::vector<double>> to_accepting;
  std::vector<std::vector<double>> from_accepting;
  // Per agent: its group's relaxed product (JointModel::Relaxed) and, per joint state, the
  // agent's local state in it (locals[state · agents + agent]).
  std::vector<const JointModel::Relaxed*> relaxed;
  std::vector<std::uint32_t> locals;

  // Lower bound on the rest of a cycle from joint state v back to s, the agents in `seen`
  // having been accepting already.
  [[nodiscard]] double remaining(std::uint32_t v, std::uint32_t s, std::uint32_t seen) const {
    const std::size_t agents = to_accepting.size();
    double h = 0.0;
    for (std::size_t i = 0; i < agents; ++i)
      if (!((seen >> i) & 1)) h = std::max(h, to_accepting[i][v] + from_accepting[i][s]);
    double sum = 0.0;
    for (std::size_t i = 0; i < agents; ++i) {
      const JointModel::Relaxed& r = *relaxed[i];
      if (r.n == 0) continue;
      const std::uint64_t p = locals[v * agents + i];
      const std::uint64_t t = locals[s * agents + i];
      sum += ((seen >> i) & 1) ? r.dist[p * r.n + t] : r.via[p * r.n + t];
    }
    return std::max(h, sum);
  }
};

// The cheapest nonempty closed walk from a loop state within its component along which every
// agent is accepting somewhere: A* over (state, set of agents seen accepting). The heuristic is
// a lower bound on what is left: for each agent not yet seen, the way to its nearest accepting
// state plus the way from the nearest one back to the loop state; being a maximum of consistent
// bounds, it is consistent, so the first closing found below every open node's bound is optimal.
// The tables are kept between searches and only the touched entries reset, since a search
// usually stops early (it gives up once the walk cannot beat the best lasso so far).
class CycleSearch {
 public:
  CycleSearch(const JointGraph& g, const std::vector<std::uint32_t>& comp,
              const std::vector<std::uint32_t>& pos, std::uint32_t full,
              const AcceptingDistances& bounds)
      : g_(g),
        comp_(comp),
        pos_(pos),
        full_(full),
        sets_(std::uint64_t{full} + 1),
        bounds_(bounds) {}

  Cycle run(const std::vector<std::uint32_t>& members, std::uint32_t s, double bound) {
    const std::uint64_t table = members.size() * sets_;
    if (dist_.size() < table) {
      dist_.resize(table, kInf);
      pred_.resize(table, kNoNode);
    }
    for (std::uint64_t x : touched_) {
      dist_[x] = kInf;
      pred_[x] = kNoNode;
    }
    touched_.clear();
    auto heuristic = [&](std::uint32_t v, std::uint32_t seen) {
      return bounds_.remaining(v, s, seen);
    };
    using Item = std::pair<double, std::uint64_t>;  // (cost so far + heuristic, node)
    std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
    const std::uint64_t start = node(s, g_.accepting[s]);
    set(start, 0.0, kNoNode);
    heap.push({heuristic(s, g_.accepting[s]), start});
    double closing = bound;
    std::uint64_t closing_pred = kNoNode;
    while (!heap.empty()) {
      const auto [f, x] = heap.top();
      heap.pop();
      if (f >= closing) break;
      const std::uint32_t u = members[x / sets_];
      const std::uint32_t seen = static_cast<std::uint32_t>(x % sets_);
      const double d = dist_[x];
      if (f > d + heuristic(u, seen)) continue;  // a stale entry
      for (std::uint64_t e = g_.offsets[u]; e < g_.offsets[u + 1]; ++e) {
        const std::uint32_t v = g_.targets[e];
        if (comp_[v] != comp_[s]) continue;
        const std::uint32_t next_seen = seen | g_.accepting[v];
        const double nd = d + g_.weights[e];
        if (v == s && next_seen == full_) {
          if (nd < closing) {
            closing = nd;
            closing_pred = x;
          }
          continue;
        }
        const std::uint64_t y = node(v, next_seen);
        if (nd < dist_[y]) {
          set(y, nd, x);
          heap.push({nd + heuristic(v, next_seen), y});
        }
      }
    }
    Cycle c;
    if (closing_pred == kNoNode) return c;
    c.cost = closing;
    c.states.push_back(s);
    for (std::uint64_t x = closing_pred; x != start; x = pred_[x])
      c.states.push_back(members[x / sets_]);
    std::reverse(c.states.begin(), c.states.end());
    return c;
  }

 private:
  static constexpr std::uint64_t kNoNode = std::numeric_limits<std::uint64_t>::max();

  [[nodiscard]] std::uint64_t node(std::uint32_t state, std::uint32_t seen) const {
    return std::uint64_t{pos_[state]} * sets_ + seen;
  }
  void set(std::uint64_t x, double d, std::uint64_t pred) {
    if (dist_[x] == kInf) touched_.push_back(x);
    dist_[x] = d;
    pred_[x] = pred;
  }

  const JointGraph& g_;
  const std::vector<std::uint32_t>& comp_;
  const std::vector<std::uint32_t>& pos_;
  std::uint32_t full_;
  std::uint64_t sets_;
  const AcceptingDistances& bounds_;
  std::vector<double> dist_;
  std::vector<std::uint64_t> pred_;
  std::vector<std::uint64_t> touched_;
};

// The best lasso so far, ranked by total cost, then prefix cost (as in shared/planner/lasso.h;
// the prefix decides which of two equally cheap lassos is reported).
struct BestLasso {
  double total = kInf;
  double prefix = kInf;
  std::uint32_t loop = kNone;
  Cycle cycle;

  [[nodiscard]] bool found() const { return loop != kNone; }
  // Whether a lasso of this total and prefix cost would replace the best one.
  [[nodiscard]] bool beaten_by(double t, double p) const {
    return !found() || t < total || (t == total && p < prefix);
  }
  void offer(double p, double alpha, std::uint32_t s, const Cycle& c) {
    const double t = p + alpha * c.cost;
    if (!beaten_by(t, p)) return;
    total = t;
    prefix = p;
    loop = s;
    cycle = c;
  }
};

// The optimal joint lasso (centralized.h) over the candidate loop states, given the prefixes,
// the components and the cycle bounds. Throws UserError when a cycle search would be too large.
BestLasso search_lassos(const JointGraph& graph, const ShortestPaths& prefix,
                        const std::vector<std::uint32_t>& comp, std::uint32_t comp_count,
                        const AcceptingDistances& bounds, std::size_t n, double alpha,
                        const std::string& ctx) {
  const std::uint32_t full = static_cast<std::uint32_t>((std::uint64_t{1} << n) - 1);
  // A component can hold a lasso's cycle when it has an internal edge and every agent is
  // accepting in one of its states.
  std::vector<std::uint32_t> comp_accepting(comp_count, 0);
  std::vector<bool> comp_cyclic(comp_count, false);
  std::vector<std::vector<std::uint32_t>> members(comp_count);
  std::vector<std::uint32_t> pos(graph.size(), 0);
  for (std::uint32_t s = 0; s < graph.size(); ++s) {
    comp_accepting[comp[s]] |= graph.accepting[s];
    pos[s] = static_cast<std::uint32_t>(members[comp[s]].size());
    members[comp[s]].push_back(s);
    for (std::uint64_t e = graph.offsets[s]; e < graph.offsets[s + 1]; ++e)
      if (comp[graph.targets[e]] == comp[s]) comp_cyclic[comp[s]] = true;
  }
  // Loop states: a joint state where some agent is accepting, in a component that can close a
  // cycle meeting every agent's accepting states.
  std::vector<std::uint32_t> candidates;
  std::vector<double> lower(graph.size(), kInf);
  for (std::uint32_t s = 0; s < graph.size(); ++s) {
    if (graph.accepting[s] == 0 || !comp_cyclic[comp[s]] || comp_accepting[comp[s]] != full)
      continue;
    const double bound = bounds.remaining(s, s, graph.accepting[s]);
    if (bound == kInf) continue;
    candidates.push_back(s);
    lower[s] = prefix.dist[s] + alpha * bound;
  }
  std::sort(candidates.begin(), candidates.end(), [&](std::uint32_t a, std::uint32_t b) {
    if (lower[a] != lower[b]) return lower[a] < lower[b];
    return prefix.dist[a] != prefix.dist[b] ? prefix.dist[a] < prefix.dist[b] : a < b;
  });

  // The lowest (total, prefix cost), as shared/planner/lasso.h ranks lassos.
  BestLasso best;
  CycleSearch cycles(graph, comp, pos, full, bounds);
  for (std::uint32_t s : candidates) {
    const double p = prefix.dist[s];
    if (!best.beaten_by(lower[s], p)) break;  // nor is it by any later candidate
    if (members[comp[s]].size() * (std::uint64_t{full} + 1) > kMaxCycleTable)
      throw UserError(
          ctx + ": the joint product's component of " + std::to_string(members[comp[s]].size()) +
          " states is too large to search for a cycle with " + std::to_string(n) + " agents");
    double limit = kInf;
    if (best.found() && alpha > 0.0) {
      // Cycles dearer than this cannot win; the slack keeps rounding from discarding a tie with
      // a lower prefix (the exact comparison decides).
      limit = (best.total - p) / alpha;
      limit += limit * 1e-9 + 1e-12;
    }
    const Cycle c = cycles.run(members[comp[s]], s, limit);
    if (c.states.empty()) continue;
    best.offer(p, alpha, s, c);
    // Every loop state on the cycle can close it too (rotated): one with a cheaper prefix may
    // win at no search cost, and lowers the bar for the remaining candidates.
    for (std::size_t k = 0; k + 1 < c.states.size(); ++k) {
      const std::uint32_t t = c.states[k];
      if (graph.accepting[t] == 0 ||
          !best.beaten_by(prefix.dist[t] + alpha * c.cost, prefix.dist[t]))
        continue;
      Cycle rotated;
      rotated.cost = c.cost;
      rotated.states.assign(c.states.begin() + static_cast<std::ptrdiff_t>(k) + 1, c.states.end());
      rotated.states.insert(rotated.states.end(), c.states.begin(),
                            c.states.begin() + static_cast<std::ptrdiff_t>(k) + 1);
      best.offer(prefix.dist[t], alpha, t, rotated);
    }
  }
  return best;
}

// Fills result's costs and every agent's share of the lasso `best`.
void write_lasso(const Scenario& scenario, const JointModel& model, const JointGraph& graph,
                 const ShortestPaths& prefix, const BestLasso& best, double alpha,
                 CentralizedResult& result) {
  const std::size_t n = model.agents().size();
  const std::uint32_t best_loop = best.loop;
  const Cycle& best_cycle_found = best.cycle;
  if (best_loop != kNone) {
    result.found = true;
    std::vector<std::uint32_t> path;
    for (std::uint32_t s = best_loop; s != kNone; s = prefix.pred[s]) path.push_back(s);
    std::reverse(path.begin(), path.end());
    result.prefix_cost = prefix.dist[best_loop];
    result.suffix_cost = best_cycle_found.cost;
    result.cost = result.prefix_cost + alpha * result.suffix_cost;
    result.prefix_length = path.size() - 1;
    result.suffix_length = best_cycle_found.states.size();
    for (std::size_t i = 0; i < n; ++i) {
      const JointAgent& ja = model.agents()[i];
      AgentLasso lasso;
      lasso.agent = ja.id;
      lasso.group = scenario.groups[ja.group].name;
      const GroupModel& gm = model.group(ja.group);
      auto visit = [&](const std::vector<std::uint32_t>& states, std::uint32_t before,
                       std::vector<std::string>& names, std::vector<std::uint32_t>& qs,
                       double& cost) {
        std::uint32_t prev = before;
        for (std::uint32_t s : states) {
          const std::uint32_t l = model.local(graph.codes[s], i);
          names.push_back(scenario.workspace.regions[model.global_region(i, l)].id);
          qs.push_back(model.buchi(i, l));
          if (prev != kNone) {
            const std::uint32_t pl = model.local(graph.codes[prev], i);
            const std::uint32_t from = model.region(i, pl);
            const std::uint32_t to = model.region(i, l);
            for (const FtsEdge& e : gm.fts.out[from])
              if (e.to == to) cost += planner_weight(e.weight);
          }
          prev = s;
        }
      };
      visit(path, kNone, lasso.prefix, lasso.prefix_buchi, lasso.prefix_cost);
      visit(best_cycle_found.states, best_loop, lasso.suffix, lasso.suffix_buchi,
            lasso.suffix_cost);
      result.agents.push_back(std::move(lasso));
    }
  }
}

std::string joint_count_context(const Scenario& scenario) {
  return scenario.path.empty() ? std::string("centralized") : scenario.path;
}

}  // namespace

std::string BigCount::approx() const {
  if (decimal.size() <= 6) return decimal;
  int mag = magnitude();
  int lead = (decimal[0] - '0') * 10 + (decimal[1] - '0') + (decimal[2] >= '5' ? 1 : 0);
  if (lead == 100) {
    lead = 10;
    ++mag;
  }
  return std::to_string(lead / 10) + "." + std::to_string(lead % 10) + " × 10^" +
         std::to_string(mag);
}

bool BigCount::exceeds(std::uint64_t limit) const {
  const std::string l = std::to_string(limit);
  if (decimal.size() != l.size()) return decimal.size() > l.size();
  return decimal > l;
}

std::uint64_t BigCount::to_u64() const {
  if (exceeds(std::numeric_limits<std::uint64_t>::max()))
    throw std::overflow_error("BigCount does not fit 64 bits");
  return std::stoull(decimal);
}

BigCount product_of(std::span<const std::uint64_t> factors) {
  Limbs v = to_limbs(1);
  for (std::uint64_t f : factors) v = multiply(v, to_limbs(f));
  return {to_decimal(v)};
}

BigCount joint_state_count(const Scenario& scenario, std::span<const Buchi> per_group) {
  if (per_group.size() != scenario.groups.size())
    throw std::invalid_argument("joint_state_count: one automaton per group expected");
  std::vector<std::uint64_t> factors;
  for (std::size_t g = 0; g < scenario.groups.size(); ++g) {
    std::vector<scenario::RegionId> regions = scenario.groups[g].regions;
    std::sort(regions.begin(), regions.end());
    regions.erase(std::unique(regions.begin(), regions.end()), regions.end());
    const std::uint64_t per_agent = regions.size() * per_group[g].state_count();
    for (std::size_t a = 0; a < scenario.groups[g].agents.size(); ++a) factors.push_back(per_agent);
  }
  return product_of(factors);
}

std::string too_many_states_message(const BigCount& count, std::uint64_t limit) {
  const std::string approx = count.magnitude() >= 6 ? " (≈ " + count.approx() + ")" : "";
  return "the joint product has " + count.decimal + " states" + approx + ", above the limit of " +
         std::to_string(limit) + " (--max-states)";
}

CentralizedResult solve_centralized(const Scenario& scenario, const std::vector<Buchi>& per_group,
                                    const CentralizedLimits& limits) {
  const auto t0 = std::chrono::steady_clock::now();
  CentralizedResult result;
  result.joint_states = joint_state_count(scenario, per_group);
  result.agent_count = scenario.agent_count();
  result.suffix_weight = scenario.run.suffix_weight;
  const std::string ctx = joint_count_context(scenario);
  if (result.joint_states.exceeds(limits.max_states))
    throw UserError(ctx + ": " + too_many_states_message(result.joint_states, limits.max_states));
  if (result.agent_count == 0) throw UserError(ctx + ": the scenario has no agents");
  if (result.agent_count > kMaxJointAgents)
    throw UserError(ctx + ": the centralized search handles at most " +
                    std::to_string(kMaxJointAgents) + " agents, the scenario has " +
                    std::to_string(result.agent_count));
  const double alpha = scenario.run.suffix_weight;
  if (!(std::isfinite(alpha) && alpha >= 0.0))
    throw UserError(ctx + ": /run/suffix_weight: expected a finite number >= 0");

  const JointModel model(scenario, per_group);
  const JointGraph graph = model.explore(limits.max_edges);
  result.reachable_states = graph.size();
  result.reachable_edges = graph.targets.size();
  const std::size_t n = model.agents().size();
  const ShortestPaths prefix = dijkstra(graph, 0);
  std::uint32_t comp_count = 0;
  const std::vector<std::uint32_t> comp = components(graph, comp_count);
  // Lower bounds on the cycle through s: in the joint graph, for every agent, the way from s to
  // one of its accepting states and back; in the relaxed products, the sum over agents of their
  // own such ways. Candidates are tried by increasing prefix + α·bound, so the search stops at
  // the first whose bound cannot beat the best lasso found.
  AcceptingDistances bounds;
  std::vector<JointModel::Relaxed> relaxed;
  for (std::size_t g = 0; g < scenario.groups.size(); ++g)
    relaxed.push_back(model.relaxed(g, model.free_props(g)));
  for (std::size_t i = 0; i < n; ++i) bounds.relaxed.push_back(&relaxed[model.agents()[i].group]);
  bounds.locals.resize(graph.size() * n);
  for (std::uint32_t s = 0; s < graph.size(); ++s)
    for (std::size_t i = 0; i < n; ++i) bounds.locals[s * n + i] = model.local(graph.codes[s], i);
  {
    const JointGraph back = reversed(graph);
    for (std::size_t i = 0; i < n; ++i) {
      bounds.from_accepting.push_back(distance_from_accepting(graph, graph, comp, i));
      bounds.to_accepting.push_back(distance_from_accepting(back, graph, comp, i));
    }
  }
  const BestLasso best = search_lassos(graph, prefix, comp, comp_count, bounds, n, alpha, ctx);
  write_lasso(scenario, model, graph, prefix, best, alpha, result);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

nlohmann::json to_json(const CentralizedResult& r) {
  nlohmann::json j;
  j["joint_states"] = {{"exact", r.joint_states.decimal},
                       {"approx", r.joint_states.approx()},
                       {"magnitude", r.joint_states.magnitude()}};
  j["reachable_states"] = r.reachable_states;
  j["reachable_edges"] = r.reachable_edges;
  j["agents_count"] = r.agent_count;
  j["found"] = r.found;
  j["seconds"] = r.seconds;
  if (!r.found) return j;
  j["suffix_weight"] = r.suffix_weight;
  j["cost"] = r.cost;
  j["prefix_cost"] = r.prefix_cost;
  j["suffix_cost"] = r.suffix_cost;
  j["prefix_length"] = r.prefix_length;
  j["suffix_length"] = r.suffix_length;
  nlohmann::json agents = nlohmann::json::array();
  for (const AgentLasso& a : r.agents)
    agents.push_back({{"agent", a.agent},
                      {"group", a.group},
                      {"prefix", a.prefix},
                      {"suffix", a.suffix},
                      {"prefix_buchi", a.prefix_buchi},
                      {"suffix_buchi", a.suffix_buchi},
                      {"prefix_cost", a.prefix_cost},
                      {"suffix_cost", a.suffix_cost}});
  j["agents"] = agents;
  return j;
}

std::string format_text(const CentralizedResult& r) {
  std::ostringstream out;
  out << "reachable joint states: " << r.reachable_states << " (" << r.reachable_edges
      << " edges)\n";
  if (!r.found) {
    out << "no joint lasso: no reachable cycle lets every agent visit an accepting state\n";
    return out.str();
  }
  out << "optimal joint lasso: cost " << format_number(r.cost) << " = prefix "
      << format_number(r.prefix_cost) << " + " << format_number(r.suffix_weight) << " x suffix "
      << format_number(r.suffix_cost) << "; prefix " << r.prefix_length << " steps, suffix "
      << r.suffix_length << " steps\n";
  std::size_t width = 0;
  for (const AgentLasso& a : r.agents) width = std::max(width, a.agent.size());
  for (const AgentLasso& a : r.agents) {
    std::string name = a.agent;
    name.resize(width, ' ');
    out << "  " << name << "  " << join(a.prefix, " ") << " | " << join(a.suffix, " ") << "\n";
  }
  out << "time: " << format_number(r.seconds * 1000.0, 1) << " ms\n";
  return out.str();
}

}  // namespace couplet::build
