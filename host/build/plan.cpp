#include "host/build/plan.h"

#include <chrono>

#include "host/util/error.h"
#include "shared/planner/graph.h"
#include "shared/planner/path.h"
#include "shared/planner/storage.h"

namespace couplet::build {

struct HostPlanner::Storage {
  planner::StaticGraph<kStates, kEdges> graph;
  planner::PlannerStorage<kStates> work;
  planner::PlanBuffer<kPlanLength> plan;
  std::vector<planner::EdgeInput> edges;
  std::vector<planner::StateId> accepting;
};

HostPlanner::HostPlanner() : s_(std::make_unique<Storage>()) {}
HostPlanner::~HostPlanner() = default;

void HostPlanner::load(const Product& p) {
  if (p.state_count() > kStates || p.edge_count() > kEdges)
    throw UserError("product of " + std::to_string(p.state_count()) + " states and " +
                    std::to_string(p.edge_count()) + " edges exceeds the host planner's " +
                    std::to_string(kStates) + " states / " + std::to_string(kEdges) + " edges");
  s_->edges.clear();
  for (const ProductEdge& e : p.edges)
    s_->edges.push_back({e.from, e.to, static_cast<float>(e.weight), e.requirement});
  if (s_->graph.build(static_cast<std::uint32_t>(p.state_count()), s_->edges) != Status::kOk)
    throw UserError("product graph is malformed");
  s_->accepting.clear();
  for (std::uint32_t i = 0; i < p.state_count(); ++i)
    if (p.accepting[i]) s_->accepting.push_back(i);
}

AgentPlan HostPlanner::plan(std::uint32_t start, double alpha) {
  AgentPlan out;
  const auto g = s_->graph.view();
  planner::LassoQuery q{start, s_->accepting, alpha};
  planner::LassoReport report;
  const auto t0 = std::chrono::steady_clock::now();
  const Status st = planner::plan_lasso(g, q, s_->work.workspace(), s_->plan, report);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.verdict = report.verdict;
  if (st == Status::kNotFound) return out;
  if (st != Status::kOk) throw UserError(std::string("planning failed: ") + to_string(st));
  out.found = true;
  const auto& plan = s_->plan;
  for (std::uint32_t i = 0; i < plan.size(); ++i) {
    out.states.push_back(plan.state(i));
    out.req.push_back(plan.requirement(i));
  }
  out.gamma = plan.gamma();
  out.prefix_cost = plan.prefix_cost();
  out.suffix_cost = plan.suffix_cost();
  out.couple_edges = plan.couple_edge_count();
  return out;
}

namespace {

// Cheap reasons for a missing lasso: accepting states unreachable even with every couple-edge,
// or reachable only through couple-edges asking for a proposition no group can provide.
std::string explain(const scenario::Scenario& s, const BuildResult& m, std::size_t g,
                    const AgentPlan& p) {
  const GroupBuild& gb = m.groups[g];
  std::string why = p.verdict == planner::LassoVerdict::kNoAcceptingReachable
                        ? "no accepting state of the task's automaton is reachable from the start"
                        : "accepting states are reachable but none lies on a cycle (the task "
                          "cannot be repeated forever)";
  if (gb.product.accepting_count() == 0)
    why = "the task's automaton accepts nothing (it is unsatisfiable)";
  std::vector<std::string> unprovidable;
  for (PropSet req : gb.product.requirements)
    for (std::size_t b = 0; b < gb.nba.props.size(); ++b)
      if (((req >> b) & 1u) && provider_groups(s, gb.nba.props[b]) == 0)
        unprovidable.push_back(gb.nba.props[b]);
  if (!unprovidable.empty())
    why += "; couple-edges need '" + unprovidable.front() + "', which no group can provide";
  return why;
}

}  // namespace

std::vector<AgentPlan> plan_agents(const scenario::Scenario& s, const BuildResult& m,
                                   const std::string& only_agent) {
  HostPlanner planner;
  std::vector<AgentPlan> out;
  bool found_agent = only_agent.empty();
  for (std::size_t g = 0; g < s.groups.size(); ++g) {
    bool loaded = false;
    for (std::size_t a = 0; a < s.groups[g].agents.size(); ++a) {
      const auto& agent = s.groups[g].agents[a];
      if (!only_agent.empty() && agent.id != only_agent) continue;
      found_agent = true;
      if (!loaded) {
        planner.load(m.groups[g].product);
        loaded = true;
      }
      AgentPlan p = planner.plan(m.groups[g].product.starts[a], s.run.suffix_weight);
      p.agent = agent.id;
      p.group = g;
      if (!p.found) p.why = explain(s, m, g, p);
      out.push_back(std::move(p));
    }
  }
  if (!found_agent) throw UserError("no agent '" + only_agent + "' in " + s.path);
  return out;
}

}  // namespace couplet::build
