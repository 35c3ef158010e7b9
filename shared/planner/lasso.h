// The optimal lasso plan of one agent (docs/design.md §3.7, Sec. IV-B): a prefix from the start
// state to an accepting state a and the cheapest cycle a → … → a, minimising
// cost(prefix) + α·cost(suffix), reconstituted as one sequence with split index γ and `req` marks.
//
// One forward search from the start, then one bounded cycle search per reachable accepting state
// in order of prefix cost, stopping once the prefix alone reaches the best total:
// O(|accepting| · E log V) at worst. Ties: lower total, then lower prefix cost, then lower
// accepting state id. Works in a PlannerWorkspace (first: prefix search, second: cycle search,
// scratch: accepting order) and allocates nothing.
#pragma once

#include <cstdint>
#include <span>

#include "shared/core/status.h"
#include "shared/planner/graph.h"
#include "shared/planner/path.h"
#include "shared/planner/storage.h"

namespace couplet::planner {

struct LassoQuery {
  StateId start = 0;
  std::span<const StateId> accepting;  // accepting product states (any order, repeats allowed)
  double alpha = 1.0;                  // suffix weight α ≥ 0
};

enum class LassoVerdict : std::uint8_t {
  kFound,
  kNoAcceptingReachable,  // no accepting state is reachable from the start
  kNoAcceptingCycle,      // some are reachable, but none lies on a cycle
};

[[nodiscard]] const char* to_string(LassoVerdict v);

struct LassoReport {
  LassoVerdict verdict = LassoVerdict::kFound;
  std::uint32_t accepting_reachable = 0;  // distinct accepting states the prefix search reached
  std::uint32_t cycle_searches = 0;       // accepting states whose cycle was searched
};

// Writes the plan into out. kNotFound when there is no lasso (report.verdict says why);
// kInvalidArgument for α < 0 or non-finite; kOutOfRange for a start or accepting state
// ≥ g.state_count; kCapacityExceeded when the workspace holds fewer states than g or the plan
// does not fit in out (out is then cleared).
[[nodiscard]] Status plan_lasso(const GraphView& g, const LassoQuery& query,
                                const PlannerWorkspace& ws, Plan& out, LassoReport& report);
[[nodiscard]] Status plan_lasso(const GraphView& g, const LassoQuery& query,
                                const PlannerWorkspace& ws, Plan& out);
// The same plan without the cycle bounds: one cycle search per candidate that the prefix alone
// does not rule out (what plan_lasso did before the bounds; benchmarks compare the two).
[[nodiscard]] Status plan_lasso_exhaustive(const GraphView& g, const LassoQuery& query,
                                           const PlannerWorkspace& ws, Plan& out,
                                           LassoReport& report);

// What complete_lasso chose.
struct LassoChoice {
  std::uint32_t reachable = 0;       // distinct accepting states the prefix search reached
  std::uint32_t cycle_searches = 0;  // accepting states whose cycle was searched
  StateId accepting = kNoState;      // the accepting state of the plan
};

// The lasso objective (prefix + α · cycle) once ws.first holds a forward search from the start:
// over the settled states of `accepting`, by ascending prefix cost, searches each one's cycle in
// `cycles` (g itself, or a part of it the cycle must stay in) with a bound that skips cycles that
// cannot win, and writes the prefix in g and the winner's cycle into out. kNotFound when no
// accepting state is reachable (choice.reachable == 0) or none lies on a cycle; kInternal when
// the winner's plan cannot be written back; kCapacityExceeded when it does not fit in out (out is
// then cleared). Uses ws.second and ws.scratch.
[[nodiscard]] Status complete_lasso(const GraphView& g, const GraphView& cycles,
                                    std::span<const StateId> accepting, double alpha,
                                    const PlannerWorkspace& ws, Plan& out, LassoChoice& choice,
                                    bool bound_cycles = true);

// Why a lasso exists or not, without costs: strongly connected components of the part reachable
// from the start (iterative Tarjan), O(V + E). An accepting state is on a cycle when its
// component has two or more states or it has a self-loop. Agrees with plan_lasso's verdict.
[[nodiscard]] Result<LassoVerdict> diagnose_lasso(const GraphView& g, const LassoQuery& query,
                                                  const PlannerWorkspace& ws);

}  // namespace couplet::planner
