// A helper's detour R+ (Sec. V-B, docs/design.md §3.9, step 3): the cheapest path in its own
// product from its current state through a state at a providing region where it can wait
// (an ordinary product self-loop, so waiting keeps its task) on to the next accepting state of
// its plan; and Eq. 1, the balanced cost it bids.
//
// One forward search from the current state and one reverse search from the target (on a
// ReverseGraph's view): O(E log V), in a PlannerWorkspace, no allocation.
#pragma once

#include <cstdint>
#include <span>

#include "shared/core/status.h"
#include "shared/planner/graph.h"
#include "shared/planner/path.h"
#include "shared/planner/storage.h"

namespace couplet::planner {

struct DetourQuery {
  StateId from = 0;                                  // the helper's current product state
  StateId to = 0;                                    // the next accepting state of its plan
  std::span<const std::uint32_t> state_region;       // region of every product state
  std::span<const std::uint32_t> providing_regions;  // regions labelled with the proposition
};

struct Detour {
  StateId via = 0;              // v: where the helper waits
  std::uint32_t via_index = 0;  // v's index in the path
  double cost = 0.0;            // cost(R+) = cost(from → v) + cost(v → to)
  double cost_to_via = 0.0;     // cost(from → v): arrival time at v = cost_to_via / speed
};

// Writes R+ (annotated) into out. Of equally cheap waiting states the lower id wins.
// kNotFound when no state at a providing region has a waiting loop, or none of those lies on a
// path from → v → to; kInvalidArgument when state_region is shorter than the graph or the
// reverse graph's size differs; kOutOfRange for from/to ≥ g.state_count; kCapacityExceeded when
// the workspace or out is too small.
[[nodiscard]] Result<Detour> find_detour(const GraphView& g, const GraphView& reverse,
                                         const DetourQuery& query, const PlannerWorkspace& ws,
                                         Path& out);

// Eq. 1: |T_arrive − T_e| + β·(cost(R+) − cost(R−)).
[[nodiscard]] constexpr double balanced_cost(double arrival_time, double t_e, double beta,
                                             double cost_plus, double cost_minus) {
  const double gap = arrival_time > t_e ? arrival_time - t_e : t_e - arrival_time;
  return gap + beta * (cost_plus - cost_minus);
}

}  // namespace couplet::planner
