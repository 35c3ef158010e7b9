#include "host/build/plan.h"

#include <chrono>

#include "host/util/error.h"
#include "shared/core/csr.h"
#include "shared/planner/graph.h"
#include "shared/planner/path.h"
#include "shared/planner/storage.h"

namespace couplet::build {

// Named, not anonymous: HostPlanner::Storage (external linkage) holds these.
namespace host_planner {

// A plan over vectors: the base-from-member idiom of planner::PlanBuffer, sized at run time.
struct PlanArrays {
  explicit PlanArrays(std::size_t n) : states(n), req(n), weights(n) {}
  std::vector<planner::StateId> states;
  std::vector<std::uint8_t> req;
  std::vector<float> weights;
};

class VectorPlan : private PlanArrays, public planner::Plan {
 public:
  explicit VectorPlan(std::size_t n)
      : PlanArrays(n), planner::Plan(PlanArrays::states, PlanArrays::req, PlanArrays::weights) {}
};

// One search's arrays, as many states as the loaded product has.
struct SearchArrays {
  std::vector<double> dist;
  std::vector<planner::StateId> prev;
  std::vector<std::uint32_t> heap, position;
  std::vector<std::uint8_t> flags;

  void resize(std::size_t n) {
    dist.resize(n);
    prev.resize(n);
    heap.resize(n);
    position.resize(n);
    flags.resize(n);
  }
  [[nodiscard]] planner::SearchSpace space() { return {dist, prev, heap, position, flags}; }
};

}  // namespace host_planner

struct HostPlanner::Storage {
  std::uint32_t state_count = 0;
  std::vector<std::uint32_t> offsets{0};
  std::vector<planner::StateId> targets;
  std::vector<float> weights;
  std::vector<std::uint8_t> requirement;
  host_planner::SearchArrays first, second;
  std::vector<std::uint32_t> scratch;
  std::unique_ptr<host_planner::VectorPlan> plan;
  std::vector<planner::StateId> accepting;

  [[nodiscard]] planner::GraphView view() const {
    return {state_count, offsets, targets, weights, requirement};
  }
  [[nodiscard]] planner::PlannerWorkspace workspace() {
    return {first.space(), second.space(), scratch};
  }
};

HostPlanner::HostPlanner() : s_(std::make_unique<Storage>()) {}
HostPlanner::~HostPlanner() = default;

void HostPlanner::load(const Product& p) {
  // State ids, edge offsets and the heap's markers are 32-bit; a plan is at most a prefix and a
  // cycle of distinct states.
  if (p.state_count() > kMaxStates || p.edge_count() > kMaxEdges)
    throw UserError("product of " + std::to_string(p.state_count()) + " states and " +
                    std::to_string(p.edge_count()) + " edges exceeds the host planner's " +
                    std::to_string(kMaxStates) + " states / " + std::to_string(kMaxEdges) +
                    " edges");
  Storage& s = *s_;
  const auto n = static_cast<std::uint32_t>(p.state_count());
  const std::size_t m = p.edge_count();
  s.state_count = 0;
  s.offsets.assign(std::size_t{n} + 1, 0);
  s.targets.resize(m);
  s.weights.resize(m);
  s.requirement.resize(m);
  for (const ProductEdge& e : p.edges) {
    const auto w = static_cast<float>(e.weight);
    if (e.from >= n || e.to >= n || !(w >= 0.0f) || !(w < planner::kInfinity))
      throw UserError("product graph is malformed");
  }
  scatter_csr(
      n, s.offsets.data(),
      [&](const auto& f) {
        for (const ProductEdge& e : p.edges)
          f(e.from, e.to, static_cast<float>(e.weight), e.requirement);
      },
      [&](std::uint32_t i, planner::StateId to, float w, std::uint8_t r) {
        s.targets[i] = to;
        s.weights[i] = w;
        s.requirement[i] = r;
      });
  s.state_count = n;
  s.first.resize(n);
  s.second.resize(n);
  s.scratch.resize(n);
  s.plan = std::make_unique<host_planner::VectorPlan>(2 * std::size_t{n} + 1);
  s.accepting.clear();
  for (std::uint32_t i = 0; i < n; ++i)
    if (p.accepting[i]) s.accepting.push_back(i);
}

AgentPlan HostPlanner::plan(std::uint32_t start, double alpha, bool exhaustive) {
  AgentPlan out;
  const auto g = s_->view();
  planner::LassoQuery q{start, s_->accepting, alpha};
  planner::LassoReport report;
  const auto t0 = std::chrono::steady_clock::now();
  const Status st = exhaustive
                        ? planner::plan_lasso_exhaustive(g, q, s_->workspace(), *s_->plan, report)
                        : planner::plan_lasso(g, q, s_->workspace(), *s_->plan, report);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.verdict = report.verdict;
  out.cycle_searches = report.cycle_searches;
  if (st == Status::kNotFound) return out;
  if (st != Status::kOk) throw UserError(std::string("planning failed: ") + to_string(st));
  out.found = true;
  const auto& plan = *s_->plan;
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
