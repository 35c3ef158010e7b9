// Static Dijkstra over a GraphView into a caller's SearchSpace: single or multi-source (each
// source with an initial cost), to all states or until the nearest / every target is settled,
// forward or (on a ReverseGraph's view) towards a target; plus the shortest cycle through a
// state (the lasso's suffix) and the best (source, target) pair of two sets (Algorithm 4, line 18).
//
// Determinism: the frontier pops in (cost, state id) order, and of two equally cheap
// predecessors the lower state id is kept (a source keeps being a root on a tie). Nothing here
// allocates; the work is O(E log V) per search plus O(V) to reset the space.
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "shared/core/status.h"
#include "shared/planner/graph.h"
#include "shared/planner/path.h"
#include "shared/planner/storage.h"

namespace couplet::planner {

struct Source {
  StateId state = 0;
  double cost = 0.0;  // initial cost, finite and ≥ 0
};

enum class StopWhen : std::uint8_t {
  kExhausted,    // settle everything reachable (within cost_limit)
  kFirstTarget,  // stop at the nearest target (of equally near ones, the lowest id)
  kAllTargets,   // stop once every target is settled
};

struct SearchRequest {
  std::span<const Source> sources;
  std::span<const StateId> targets;  // may repeat states
  StopWhen stop = StopWhen::kExhausted;
  double cost_limit = kInfinity;  // states costlier than this stay unsettled
};

struct SearchOutcome {
  std::optional<StateId> target;  // kFirstTarget: the nearest; otherwise the last settled
  std::uint32_t settled = 0;      // states settled
  bool stopped_at_limit = false;  // the frontier still held states costlier than cost_limit
};

// kCapacityExceeded when the space holds fewer states than g; kOutOfRange for a source or target
// ≥ g.state_count; kInvalidArgument for a negative or non-finite source cost or a NaN limit.
[[nodiscard]] Result<SearchOutcome> dijkstra(const GraphView& g, const SearchRequest& request,
                                             const SearchSpace& space);
// Single source to everything.
[[nodiscard]] Result<SearchOutcome> dijkstra(const GraphView& g, StateId source,
                                             const SearchSpace& space);
// Costs of coming back into a set after leaving it: every edge u → v from a member of the set
// (member[u] & bit) to a non-member seeds v at that edge's weight, and the search runs from all
// those seeds at once; afterwards dist[v] of a member v is the cheapest such return into v.
[[nodiscard]] Result<SearchOutcome> dijkstra_from_exits(const GraphView& g,
                                                        std::span<const std::uint8_t> member,
                                                        std::uint8_t bit, const SearchSpace& space);
// Costs *to* `target` from every state: a search from it on the reverse graph. Afterwards
// prev[v] is v's successor on its cheapest path to target (read it with extract_path_forward).
[[nodiscard]] Result<SearchOutcome> dijkstra_to(const GraphView& reverse, StateId target,
                                                const SearchSpace& space);

// Cost of the cheapest cycle a → … → a of at least one edge (a self-loop counts). Afterwards
// extract_cycle() reads it. kNotFound when a lies on no cycle, or when every cycle costs more than
// cost_limit; otherwise as dijkstra().
[[nodiscard]] Result<double> shortest_cycle(const GraphView& g, StateId a, double cost_limit,
                                            const SearchSpace& space);

// Appends the path root … target recorded in `space` by a forward search (states only; call
// Path::annotate). kNotFound when target was not reached, kCapacityExceeded when out is full,
// kInternal when the predecessors do not form a path.
[[nodiscard]] Status extract_path(const SearchSpace& space, StateId target, Path& out);
// Appends from … target recorded by dijkstra_to().
[[nodiscard]] Status extract_path_forward(const SearchSpace& reverse_space, StateId from,
                                          Path& out);
// Appends the cycle found by shortest_cycle(a): a, x1, …, xk (the edge xk → a closes it).
[[nodiscard]] Status extract_cycle(const SearchSpace& space, StateId a, Path& out);

// The cheapest path from any source (counting its initial cost) to any target; ties go to the
// lower target id. Union-model inheritance (Algorithm 4, line 18): sources are the helper's
// states at its current region, targets the broken agent's accepting states.
struct SetPath {
  StateId source = 0;
  StateId target = 0;
  double cost = 0.0;       // initial cost of source + path cost
  double path_cost = 0.0;  // along the path only
};
// Writes the annotated path into out (replacing its contents). kNotFound when no target is
// reachable; otherwise as dijkstra() and extract_path().
[[nodiscard]] Result<SetPath> shortest_between(const GraphView& g, std::span<const Source> sources,
                                               std::span<const StateId> targets,
                                               const SearchSpace& space, Path& out);

}  // namespace couplet::planner
