// Initial plans on the host (paper Sec. IV-B, docs/design.md §3.7): the same shared planner the
// agents run, on a product and a workspace sized to the loaded model (not the firmware's
// capacities), so `couplet plan` and an agent booting from the same model agree state for state,
// and the host plans models no agent could hold.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "host/build/pipeline.h"
#include "shared/planner/lasso.h"

namespace couplet::build {

struct AgentPlan {
  std::string agent;
  std::size_t group = 0;
  bool found = false;
  planner::LassoVerdict verdict = planner::LassoVerdict::kFound;
  std::string why;                    // when not found: which part of the task cannot be met
  std::vector<std::uint32_t> states;  // product states, prefix ⊕ suffix
  std::vector<std::uint8_t> req;      // requirement index of the edge leaving each state
  std::uint32_t gamma = 0;
  double prefix_cost = 0.0;
  double suffix_cost = 0.0;
  std::uint32_t couple_edges = 0;
  double seconds = 0.0;  // lasso search only
  std::uint32_t cycle_searches = 0;
};

// Owns the planner's storage, resized by every load() to the product's states and edges.
class HostPlanner {
 public:
  HostPlanner();
  ~HostPlanner();
  HostPlanner(const HostPlanner&) = delete;
  HostPlanner& operator=(const HostPlanner&) = delete;

  // Loads a group's product (its graph in image edge order). Throws UserError when it exceeds
  // what 32-bit state ids and edge offsets address.
  void load(const Product& product);
  // Plans from product state `start` with suffix weight α; `exhaustive` without the cycle
  // bounds (planner::plan_lasso_exhaustive: the same plan, for comparison).
  [[nodiscard]] AgentPlan plan(std::uint32_t start, double alpha, bool exhaustive = false);

  static constexpr std::size_t kMaxStates = std::size_t{1} << 30;
  static constexpr std::size_t kMaxEdges = std::size_t{1} << 31;

 private:
  struct Storage;
  std::unique_ptr<Storage> s_;
};

// Plans every agent of the scenario (or only `only_agent` when not empty).
[[nodiscard]] std::vector<AgentPlan> plan_agents(const scenario::Scenario& scenario,
                                                 const BuildResult& models,
                                                 const std::string& only_agent = "");

}  // namespace couplet::build
