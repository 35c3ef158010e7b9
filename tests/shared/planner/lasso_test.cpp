#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "shared/planner/lasso.h"
#include "tests/shared/planner/support.h"

using namespace couplet;
using namespace couplet::planner;
using namespace couplet::planner::testing;

namespace {

constexpr std::size_t kV = 64;
constexpr std::size_t kE = 512;

StaticGraph<kV, kE>& graph_storage() {
  static StaticGraph<kV, kE> g;
  return g;
}
PlannerStorage<kV>& planner_storage() {
  static PlannerStorage<kV> s;
  return s;
}

GraphView build(const TestGraph& t) {
  REQUIRE(graph_storage().build(t.n, t.edges) == Status::kOk);
  return graph_storage().view();
}

bool is_accepting(const std::vector<std::uint32_t>& accepting, StateId s) {
  return std::find(accepting.begin(), accepting.end(), s) != accepting.end();
}

// A lasso of g: starts at start, states[γ] accepting, every step (and the closing one) an edge
// whose weight and req the plan records, costs the sums of those weights.
void check_plan_is_lasso(const GraphView& g, const Plan& plan, StateId start,
                         const std::vector<std::uint32_t>& accepting) {
  REQUIRE(plan.size() >= 1);
  REQUIRE(plan.gamma() < plan.size());
  CHECK(plan.state(0) == start);
  CHECK(is_accepting(accepting, plan.state(plan.gamma())));
  double prefix = 0.0;
  double suffix = 0.0;
  for (std::uint32_t i = 0; i < plan.size(); ++i) {
    const std::uint32_t j = plan.next(i);
    CHECK(j == (i + 1 < plan.size() ? i + 1 : plan.gamma()));
    const auto e = edge_between(g, plan.state(i), plan.state(j));
    REQUIRE(e.has_value());
    CHECK(plan.weight(i) == g.weights[*e]);
    CHECK(plan.requirement(i) == g.requirement[*e]);
    (i < plan.gamma() ? prefix : suffix) += static_cast<double>(plan.weight(i));
  }
  CHECK(plan.prefix_cost() == prefix);
  CHECK(plan.suffix_cost() == suffix);
}

}  // namespace

TEST_CASE("lasso matches brute-force enumeration on 600 small random products, α ∈ {0, ½, 1, 2}") {
  std::mt19937 rng(8675309);
  const PlannerWorkspace ws = planner_storage().workspace();
  PlanBuffer<64> plan;
  const double alphas[] = {0.0, 0.5, 1.0, 2.0};
  int found = 0;
  int unreachable = 0;
  int acyclic = 0;
  for (int i = 0; i < 600; ++i) {
    CAPTURE(i);
    const WeightKind kind = i % 7 == 0   ? WeightKind::kReal
                            : i % 2 == 0 ? WeightKind::kSmallIntegers
                                         : WeightKind::kHalves;
    const std::uint32_t n = std::uniform_int_distribution<std::uint32_t>(1, 7)(rng);
    const std::uint32_t m = std::uniform_int_distribution<std::uint32_t>(0, 2 * n + 2)(rng);
    const TestGraph t = random_graph(rng, n, m, kind, i % 6 == 0);
    const GraphView g = build(t);
    std::vector<std::uint32_t> accepting;
    for (std::uint32_t v = 0; v < n; ++v)
      if (std::uniform_int_distribution<int>(0, 2)(rng) == 0) accepting.push_back(v);
    if (!accepting.empty() && i % 4 == 0) accepting.push_back(accepting.front());  // a repeat
    const StateId start = std::uniform_int_distribution<StateId>(0, n - 1)(rng);

    for (const double alpha : alphas) {
      CAPTURE(alpha);
      const BruteLasso want = brute_force_lasso(t, start, accepting, alpha);
      const LassoQuery q{start, accepting, alpha};
      LassoReport report;
      const Status s = plan_lasso(g, q, ws, plan, report);
      const Result<LassoVerdict> diagnosis = diagnose_lasso(g, q, ws);
      REQUIRE(diagnosis.ok());
      CHECK(*diagnosis == report.verdict);
      if (!want.found) {
        CHECK(s == Status::kNotFound);
        CHECK(plan.empty());
        CHECK(report.verdict == (want.any_accepting_reachable
                                     ? LassoVerdict::kNoAcceptingCycle
                                     : LassoVerdict::kNoAcceptingReachable));
        if (alpha == 1.0) ++(want.any_accepting_reachable ? acyclic : unreachable);
        continue;
      }
      REQUIRE(s == Status::kOk);
      CHECK(report.verdict == LassoVerdict::kFound);
      if (alpha == 1.0) ++found;
      check_plan_is_lasso(g, plan, start, accepting);
      if (kind == WeightKind::kReal) {
        CHECK(plan.total_cost(alpha) == doctest::Approx(want.total).epsilon(1e-9));
      } else {
        CHECK(plan.total_cost(alpha) == want.total);
        CHECK(plan.prefix_cost() == want.prefix);
        CHECK(plan.state(plan.gamma()) == want.accepting);
      }
    }
  }
  // The sample covers all three outcomes.
  CHECK(found > 100);
  CHECK(unreachable > 10);
  CHECK(acyclic > 10);
}

TEST_CASE("lasso at an accepting start with a self-loop has an empty prefix") {
  const std::vector<EdgeInput> edges = {{0, 0, 2.0f}, {0, 1, 1.0f}, {1, 0, 0.5f, 3}};
  const GraphView g = build(TestGraph{2, edges});
  PlanBuffer<8> plan;
  const std::vector<StateId> accepting = {0};
  REQUIRE(plan_lasso(g, LassoQuery{0, accepting, 1.0}, planner_storage().workspace(), plan) ==
          Status::kOk);
  // 0 → 1 → 0 costs 1.5 < the self-loop's 2; the edge 1 → 0 is a couple-edge: req at state 1.
  REQUIRE(plan.size() == 2);
  CHECK(plan.gamma() == 0);
  CHECK(plan.state(0) == 0);
  CHECK(plan.state(1) == 1);
  CHECK(plan.prefix_cost() == 0.0);
  CHECK(plan.suffix_cost() == 1.5);
  CHECK(plan.requirement(0) == kNoRequirement);
  CHECK(plan.requirement(1) == 3);
  CHECK(plan.couple_edge_count() == 1);

  // With α = 0 only the prefix counts; the suffix is still the cheapest cycle.
  REQUIRE(plan_lasso(g, LassoQuery{0, accepting, 0.0}, planner_storage().workspace(), plan) ==
          Status::kOk);
  CHECK(plan.suffix_cost() == 1.5);
}

TEST_CASE("lasso trades prefix against suffix by α") {
  // 0 → 1 (cost 1), 1 has a cycle of cost 10; 0 → 2 (cost 5), 2 has a cycle of cost 1.
  const std::vector<EdgeInput> edges = {
      {0, 1, 1.0f}, {1, 3, 5.0f}, {3, 1, 5.0f}, {0, 2, 5.0f}, {2, 2, 1.0f}};
  const GraphView g = build(TestGraph{4, edges});
  const std::vector<StateId> accepting = {1, 2};
  PlanBuffer<8> plan;
  const PlannerWorkspace ws = planner_storage().workspace();
  REQUIRE(plan_lasso(g, LassoQuery{0, accepting, 0.1}, ws, plan) == Status::kOk);
  CHECK(plan.state(plan.gamma()) == 1);  // 1 + 0.1·10 = 2 < 5 + 0.1
  REQUIRE(plan_lasso(g, LassoQuery{0, accepting, 1.0}, ws, plan) == Status::kOk);
  CHECK(plan.state(plan.gamma()) == 2);  // 5 + 1 = 6 < 1 + 10
  CHECK(plan.size() == 2);
  CHECK(plan.gamma() == 1);
}

TEST_CASE("no lasso: the verdict says whether acceptance is unreachable or acyclic") {
  const PlannerWorkspace ws = planner_storage().workspace();
  PlanBuffer<8> plan;
  LassoReport report;
  {
    const std::vector<EdgeInput> edges = {{0, 1, 1.0f}, {1, 1, 1.0f}, {2, 2, 1.0f}};
    const GraphView g = build(TestGraph{3, edges});
    const std::vector<StateId> accepting = {2};
    CHECK(plan_lasso(g, LassoQuery{0, accepting, 1.0}, ws, plan, report) == Status::kNotFound);
    CHECK(report.verdict == LassoVerdict::kNoAcceptingReachable);
    CHECK(report.accepting_reachable == 0);
    CHECK(*diagnose_lasso(g, LassoQuery{0, accepting, 1.0}, ws) ==
          LassoVerdict::kNoAcceptingReachable);
  }
  {
    const std::vector<EdgeInput> edges = {{0, 1, 1.0f}, {1, 2, 1.0f}, {2, 2, 1.0f}};
    const GraphView g = build(TestGraph{3, edges});
    const std::vector<StateId> accepting = {1};
    CHECK(plan_lasso(g, LassoQuery{0, accepting, 1.0}, ws, plan, report) == Status::kNotFound);
    CHECK(report.verdict == LassoVerdict::kNoAcceptingCycle);
    CHECK(report.accepting_reachable == 1);
    CHECK(*diagnose_lasso(g, LassoQuery{0, accepting, 1.0}, ws) == LassoVerdict::kNoAcceptingCycle);
  }
}

TEST_CASE("lasso errors are values: bad α, bad ids, too small storage or plan") {
  const std::vector<EdgeInput> edges = {{0, 1, 1.0f}, {1, 2, 1.0f}, {2, 3, 1.0f}, {3, 0, 1.0f}};
  const GraphView g = build(TestGraph{4, edges});
  const std::vector<StateId> accepting = {2};
  const PlannerWorkspace ws = planner_storage().workspace();
  PlanBuffer<8> plan;
  CHECK(plan_lasso(g, LassoQuery{0, accepting, -1.0}, ws, plan) == Status::kInvalidArgument);
  CHECK(plan_lasso(g, LassoQuery{0, accepting, kInfinity}, ws, plan) == Status::kInvalidArgument);
  CHECK(plan_lasso(g, LassoQuery{4, accepting, 1.0}, ws, plan) == Status::kOutOfRange);
  const std::vector<StateId> bad = {7};
  CHECK(plan_lasso(g, LassoQuery{0, bad, 1.0}, ws, plan) == Status::kOutOfRange);
  PlannerStorage<3> tiny;
  CHECK(plan_lasso(g, LassoQuery{0, accepting, 1.0}, tiny.workspace(), plan) ==
        Status::kCapacityExceeded);
  CHECK(diagnose_lasso(g, LassoQuery{0, accepting, 1.0}, tiny.workspace()).status() ==
        Status::kCapacityExceeded);
  // The lasso 0 1 | 2 3 0 1 (γ = 2) needs 6 plan states.
  PlanBuffer<5> short_plan;
  CHECK(plan_lasso(g, LassoQuery{0, accepting, 1.0}, ws, short_plan) == Status::kCapacityExceeded);
  CHECK(short_plan.empty());
  REQUIRE(plan_lasso(g, LassoQuery{0, accepting, 1.0}, ws, plan) == Status::kOk);
  CHECK(plan.size() == 6);
  CHECK(plan.gamma() == 2);
  // A copy owns its storage.
  PlanBuffer<8> copy = plan;
  plan.clear();
  CHECK(copy.size() == 6);
  CHECK(copy.state(3) == 3);
  CHECK(copy.prefix_cost() == 2.0);
  CHECK(copy.suffix_cost() == 4.0);
}
