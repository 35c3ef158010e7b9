// The exhaustive lasso search the planner used before its pruning (docs/design.md §3.7), kept as
// the oracle the pruned one must agree with: over the reachable accepting states by ascending
// (prefix cost, id), one bounded cycle search each, stopping once the prefix alone reaches the
// best total. Ties: lower total, then lower prefix cost, then lower accepting state id.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "shared/planner/dijkstra.h"
#include "shared/planner/graph.h"
#include "shared/planner/storage.h"

namespace couplet::planner::testing {

struct ReferenceLasso {
  bool found = false;
  StateId accepting = kNoState;
  double prefix = 0.0;
  double cycle = 0.0;
  double total = 0.0;
  std::uint32_t reachable = 0;
  std::uint32_t cycle_searches = 0;
};

// ws.first must hold a forward search from the start (as complete_lasso expects); uses
// ws.second only.
inline ReferenceLasso reference_choice(const GraphView& cycles, std::span<const StateId> accepting,
                                       double alpha, const PlannerWorkspace& ws) {
  ReferenceLasso out;
  const std::span<const double> prefix = ws.first.dist;
  std::vector<StateId> order;
  for (const StateId a : accepting)
    if (ws.first.settled(a)) order.push_back(a);
  std::sort(order.begin(), order.end(), [&](StateId x, StateId y) {
    return prefix[x] < prefix[y] || (prefix[x] == prefix[y] && x < y);
  });
  order.erase(std::unique(order.begin(), order.end()), order.end());
  out.reachable = static_cast<std::uint32_t>(order.size());
  for (const StateId a : order) {
    const double p = prefix[a];
    if (out.found && p >= out.total) break;
    double limit = kInfinity;
    if (out.found && alpha > 0.0) {
      limit = (out.total - p) / alpha;
      limit += limit * 1e-9 + 1e-12;
    }
    ++out.cycle_searches;
    const Result<double> cycle = shortest_cycle(cycles, a, limit, ws.second);
    if (!cycle.ok()) continue;
    const double total = p + alpha * *cycle;
    if (!out.found || total < out.total) {
      out.found = true;
      out.accepting = a;
      out.prefix = p;
      out.cycle = *cycle;
      out.total = total;
    }
  }
  return out;
}

// The whole query: forward search from `start` into ws.first, then reference_choice on g.
inline ReferenceLasso reference_lasso(const GraphView& g, StateId start,
                                      std::span<const StateId> accepting, double alpha,
                                      const PlannerWorkspace& ws) {
  const Source s{start, 0.0};
  const Result<SearchOutcome> r =
      dijkstra(g, SearchRequest{{&s, 1}, accepting, StopWhen::kAllTargets, kInfinity}, ws.first);
  if (!r.ok()) return {};
  return reference_choice(g, accepting, alpha, ws);
}

}  // namespace couplet::planner::testing
