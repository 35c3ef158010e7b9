// Test support for the planner: random graphs and straightforward references (std::priority_queue
// Dijkstra, brute-force lasso enumeration) the fixed-storage planner is compared against.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <queue>
#include <random>
#include <utility>
#include <vector>

#include "shared/planner/dijkstra.h"
#include "shared/planner/graph.h"

namespace couplet::planner::testing {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

enum class WeightKind { kSmallIntegers, kHalves, kReal, kZero };

struct TestGraph {
  std::uint32_t n = 0;
  std::vector<EdgeInput> edges;
};

inline float random_weight(std::mt19937& rng, WeightKind kind) {
  switch (kind) {
    case WeightKind::kSmallIntegers:
      return static_cast<float>(std::uniform_int_distribution<int>(0, 4)(rng));
    case WeightKind::kHalves:
      return 0.5f * static_cast<float>(std::uniform_int_distribution<int>(0, 9)(rng));
    case WeightKind::kReal:
      return std::uniform_real_distribution<float>(0.0f, 10.0f)(rng);
    case WeightKind::kZero:
      return 0.0f;
  }
  return 0.0f;
}

// n states, m edges with random endpoints (self-loops and parallel edges happen); with
// `split`, states ≥ n/2 only have edges to states < n/2, so half of the graph is unreachable
// from the other half. About one edge in five is a couple-edge.
inline TestGraph random_graph(std::mt19937& rng, std::uint32_t n, std::uint32_t m, WeightKind kind,
                              bool split) {
  TestGraph g;
  g.n = n;
  std::uniform_int_distribution<std::uint32_t> pick(0, n - 1);
  std::uniform_int_distribution<int> req(0, 9);
  for (std::uint32_t i = 0; i < m; ++i) {
    EdgeInput e;
    e.from = pick(rng);
    e.to = pick(rng);
    if (split && n >= 2) {
      const std::uint32_t half = n / 2;
      if (e.from < half && e.to >= half) std::swap(e.from, e.to);
    }
    e.weight = random_weight(rng, kind);
    const int r = req(rng);
    e.requirement = r < 2 ? static_cast<std::uint8_t>(r) : kNoRequirement;
    g.edges.push_back(e);
  }
  return g;
}

inline std::vector<std::vector<std::pair<std::uint32_t, double>>> adjacency(const TestGraph& g,
                                                                            bool reversed = false) {
  std::vector<std::vector<std::pair<std::uint32_t, double>>> adj(g.n);
  for (const EdgeInput& e : g.edges) {
    if (reversed)
      adj[e.to].push_back({e.from, static_cast<double>(e.weight)});
    else
      adj[e.from].push_back({e.to, static_cast<double>(e.weight)});
  }
  return adj;
}

// Textbook Dijkstra with a lazy std::priority_queue.
inline std::vector<double> reference_dijkstra(const TestGraph& g,
                                              const std::vector<Source>& sources,
                                              bool reversed = false) {
  const auto adj = adjacency(g, reversed);
  std::vector<double> dist(g.n, kInf);
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (const Source& s : sources)
    if (s.cost < dist[s.state]) {
      dist[s.state] = s.cost;
      queue.push({s.cost, s.state});
    }
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > dist[u]) continue;
    for (const auto& [v, w] : adj[u])
      if (d + w < dist[v]) {
        dist[v] = d + w;
        queue.push({dist[v], v});
      }
  }
  return dist;
}

inline std::vector<double> reference_from(const TestGraph& g, std::uint32_t s) {
  return reference_dijkstra(g, {Source{s, 0.0}});
}

// Cheapest cycle through a (≥ 1 edge), by brute force over simple cycles.
struct BruteLasso {
  bool any_accepting_reachable = false;
  bool found = false;
  double total = kInf;
  double prefix = kInf;
  std::uint32_t accepting = 0;  // expected under the (total, prefix, id) tie rule
};

inline void enumerate_simple(const std::vector<std::vector<std::pair<std::uint32_t, double>>>& adj,
                             std::uint32_t u, std::uint32_t origin, double cost,
                             std::vector<char>& on_path, std::vector<double>& best_to,
                             double& best_cycle) {
  for (const auto& [v, w] : adj[u]) {
    if (v == origin) best_cycle = std::min(best_cycle, cost + w);
    if (on_path[v]) continue;
    best_to[v] = std::min(best_to[v], cost + w);
    on_path[v] = 1;
    enumerate_simple(adj, v, origin, cost + w, on_path, best_to, best_cycle);
    on_path[v] = 0;
  }
}

// Enumerates every simple path from the start (prefix costs) and every simple cycle through each
// accepting state (suffix costs), then takes the best cost(prefix) + α·cost(suffix).
inline BruteLasso brute_force_lasso(const TestGraph& g, std::uint32_t start,
                                    const std::vector<std::uint32_t>& accepting, double alpha) {
  const auto adj = adjacency(g);
  std::vector<double> prefix(g.n, kInf);
  prefix[start] = 0.0;
  std::vector<char> on_path(g.n, 0);
  on_path[start] = 1;
  double unused = kInf;
  enumerate_simple(adj, start, start, 0.0, on_path, prefix, unused);
  BruteLasso best;
  std::vector<std::uint32_t> acc = accepting;
  std::sort(acc.begin(), acc.end());
  acc.erase(std::unique(acc.begin(), acc.end()), acc.end());
  for (const std::uint32_t a : acc) {
    if (prefix[a] == kInf) continue;
    best.any_accepting_reachable = true;
    std::vector<char> on(g.n, 0);
    on[a] = 1;
    std::vector<double> scratch(g.n, kInf);
    double cycle = kInf;
    enumerate_simple(adj, a, a, 0.0, on, scratch, cycle);
    if (cycle == kInf) continue;
    const double total = prefix[a] + alpha * cycle;
    const bool better = !best.found || total < best.total ||
                        (total == best.total && prefix[a] < best.prefix) ||
                        (total == best.total && prefix[a] == best.prefix && a < best.accepting);
    if (better) {
      best.found = true;
      best.total = total;
      best.prefix = prefix[a];
      best.accepting = a;
    }
  }
  return best;
}

}  // namespace couplet::planner::testing
