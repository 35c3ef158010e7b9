// The centralized baseline the paper compares against (Sec. VIII-E): the joint product of every
// agent's FTS and NBA under the true global labels, with no couple-edges (collaboration is
// explicit in the joint state), searched for an optimal joint lasso.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/automata/buchi.h"
#include "host/scenario/scenario.h"

namespace couplet::build {

// An exact non-negative integer, for joint state counts no machine type holds (the paper's depot
// has ≈ 9 × 10^38).
struct BigCount {
  std::string decimal = "1";  // exact, no leading zeros

  [[nodiscard]] int magnitude() const { return static_cast<int>(decimal.size()) - 1; }
  // "9.1 × 10^38" (two significant digits); the exact figure when below 10^6.
  [[nodiscard]] std::string approx() const;
  [[nodiscard]] bool exceeds(std::uint64_t limit) const;
  // The value when it fits (≤ 2^64 − 1).
  [[nodiscard]] std::uint64_t to_u64() const;
};
[[nodiscard]] BigCount product_of(std::span<const std::uint64_t> factors);

// Π over agents of (regions of its partial workspace × states of its group's NBA).
[[nodiscard]] BigCount joint_state_count(const scenario::Scenario& scenario,
                                         std::span<const automata::Buchi> per_group);

struct CentralizedLimits {
  std::uint64_t max_states = 10'000'000;  // refuse when joint_state_count is larger
  std::uint64_t max_edges = 20'000'000;   // refuse when the reachable joint graph is larger
};

struct AgentLasso {
  std::string agent;
  std::string group;
  // Region names along the joint lasso: prefix from the start to the loop state (inclusive),
  // suffix from the step after the loop state around to it again (inclusive).
  std::vector<std::string> prefix;
  std::vector<std::string> suffix;
  std::vector<std::uint32_t> prefix_buchi;  // NBA state at each prefix entry
  std::vector<std::uint32_t> suffix_buchi;
  double prefix_cost = 0.0;  // this agent's share of the joint costs
  double suffix_cost = 0.0;
};

struct CentralizedResult {
  BigCount joint_states;  // the full joint state count (reachable or not)
  std::uint64_t reachable_states = 0;
  std::uint64_t reachable_edges = 0;
  std::size_t agent_count = 0;
  bool found = false;          // false: no joint lasso exists
  double suffix_weight = 1.0;  // α
  double prefix_cost = 0.0;
  double suffix_cost = 0.0;
  double cost = 0.0;              // prefix_cost + α · suffix_cost
  std::size_t prefix_length = 0;  // transitions
  std::size_t suffix_length = 0;
  std::vector<AgentLasso> agents;  // in the scenario's agent order
  double seconds = 0.0;
};

// The optimal joint lasso. A joint state holds every agent's (region, NBA state); a joint step
// moves every agent along one edge of its FTS (waiting is the self-loop) and one NBA edge whose
// guard holds on the global label of the joint state being left, restricted to its task's
// propositions. The step costs the sum of the agents' edge weights, each as the agents' planner
// holds it (single precision; a waiting agent pays run.self_loop_weight).
//
// The lasso is `couplet plan`'s (docs/design.md §3.7, §3.12) for a team: a prefix from the initial
// joint state to a loop state s at which SOME agent is accepting, and a nonempty cycle from s back
// to s along which every agent is accepting at least once (s itself counts), minimising
// cost(prefix) + α·cost(cycle), α = run.suffix_weight. It is the lasso of the generalized Büchi
// product degeneralized from whichever agent's accepting set gives the cheapest one, so the
// optimum does not depend on the order of the agents; for one agent it is exactly plan_lasso's
// objective. Equal totals go to the lower prefix cost, as in shared/planner/lasso.h.
//
// Search: a Dijkstra gives the prefixes; the candidate loop states (in components that hold
// every agent's accepting states) are tried by increasing lower bound, each with an A* over
// (state, set of agents seen accepting) for its cycle, until no bound can beat the best lasso
// (bounds: per-agent distances to accepting states in the joint graph, and the sum over agents of
// their distances in relaxations of their own products). Tracking the set rather than
// degeneralizing with a counter leaves the order in which a cycle meets the agents free. Equal
// optima are broken by that order (bound, prefix cost, state discovery order), so the answer is
// deterministic. Throws UserError when the joint state count exceeds limits.max_states (with the
// exact figure) or the reachable graph exceeds limits.max_edges. `per_group[g]` is the NBA of
// group g's task.
[[nodiscard]] CentralizedResult solve_centralized(const scenario::Scenario& scenario,
                                                  const std::vector<automata::Buchi>& per_group,
                                                  const CentralizedLimits& limits = {});

// The refusal message for a joint product above the limit (shared by the CLI and the solver).
[[nodiscard]] std::string too_many_states_message(const BigCount& count, std::uint64_t limit);

[[nodiscard]] nlohmann::json to_json(const CentralizedResult& result);
// Human-readable summary, several lines.
[[nodiscard]] std::string format_text(const CentralizedResult& result);

}  // namespace couplet::build
