// A group's complete agent model C_n (paper Sec. IV-A, Algorithm 1; docs/design.md §3.6): the
// reachable part of FTS × NBA, with couple-edges where a guard needs remote propositions, and its
// conversion to the content of a model image.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "host/automata/buchi.h"
#include "host/build/fts.h"
#include "host/image/model_data.h"
#include "host/scenario/scenario.h"
#include "shared/logic/guard.h"
#include "shared/planner/graph.h"

namespace couplet::build {

// Added to a couple-edge's distance: among plans of equal length, the one that needs the fewest
// collaborations (requests, elections, helpers' detours) wins. 1 mm changes no real choice.
inline constexpr double kCoupleEdgeCost = 1e-3;

struct ProductState {
  std::uint32_t region = 0;  // local region index in the FTS
  std::uint32_t buchi = 0;   // NBA state
  bool operator==(const ProductState&) const = default;
};

struct ProductEdge {
  std::uint32_t from = 0;
  std::uint32_t to = 0;
  double weight = 0.0;  // the FTS edge's distance (self-loops: run.self_loop_weight)
  std::uint8_t requirement = planner::kNoRequirement;  // index into Product::requirements

  [[nodiscard]] bool is_couple() const { return requirement != planner::kNoRequirement; }
};

struct Product {
  std::vector<ProductState> states;  // in breadth-first discovery order from the starts
  std::vector<bool> accepting;       // per state: its NBA state is accepting
  std::vector<ProductEdge> edges;    // grouped by ascending source, as StaticGraph::build keeps
  std::vector<PropSet> requirements;  // distinct τ sets, in order of first use; ≤ kMaxRequirements
  std::vector<std::uint32_t> starts;  // product state of each agent of the group, in agent order

  [[nodiscard]] std::size_t state_count() const { return states.size(); }
  [[nodiscard]] std::size_t edge_count() const { return edges.size(); }
  [[nodiscard]] std::size_t couple_edge_count() const;
  [[nodiscard]] std::size_t accepting_count() const;
  // Linear search; for tests and messages, not for planning.
  [[nodiscard]] std::optional<std::uint32_t> find(std::uint32_t region, std::uint32_t buchi) const;
};

// Algorithm 1 as fixed by docs/design.md §3.6: ⟨π_m, q_s⟩ → ⟨π_n, q_t⟩ when π_m → π_n in the FTS
// and the guard of q_s → q_t holds on L(π_m); otherwise, when it holds on L(π_m) ∪ R for remote R,
// a couple-edge with τ = smallest_requirement (Algorithm 1, lines 14–18). Only states reachable
// from ⟨start of each agent, initial NBA state⟩ are built. `nba.props` must be `fts.props`.
// Throws UserError when there are more than kMaxRequirements distinct τ sets (naming the group),
// std::invalid_argument when the automaton is malformed.
[[nodiscard]] Product build_product(const Fts& fts, const automata::Buchi& nba);

// Refuses a model the agent firmware cannot hold (shared/core/capacity.h): UserError naming
// the group, the limit and the size needed, e.g. "group 'collectors': product has 9000 states;
// the firmware holds at most 8192 (kMaxProductStates)".
void check_firmware_capacity(const scenario::Scenario& scenario, const Fts& fts,
                             const automata::Buchi& nba, const Product& product);

// The deployment-wide proposition table: the sorted union of every task's propositions. A
// proposition's global id is its index here; all images of one deployment must use one table.
[[nodiscard]] std::vector<std::string> global_propositions(
    std::span<const automata::Buchi> per_group);

// Index of each agent in the scenario's order over all groups (the deployment's agent table).
[[nodiscard]] std::uint32_t agent_index(const scenario::Scenario& scenario, std::size_t group,
                                        std::size_t agent);

// Everything group `group`'s model image holds. Rebuilds the group's FTS from the scenario (it
// is deterministic) and checks the firmware capacities first. `global_props` is
// global_propositions() over all groups; it must contain every proposition of `nba`.
[[nodiscard]] image::ModelData to_model_data(const scenario::Scenario& scenario, std::size_t group,
                                             const automata::Buchi& nba, const Product& product,
                                             std::span<const std::string> global_props);

}  // namespace couplet::build
