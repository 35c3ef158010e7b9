// The pruned lasso search (cycle lower bounds from one search over every candidate) chooses what
// the exhaustive one (tests/shared/planner/lasso_reference.h) chooses: the same accepting state,
// prefix, cycle and total, to the bit, and it searches no more cycles.
#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "shared/planner/lasso.h"
#include "tests/shared/planner/lasso_reference.h"
#include "tests/shared/planner/support.h"

using namespace couplet;
using namespace couplet::planner;
using namespace couplet::planner::testing;

namespace {

constexpr std::size_t kV = 2048;
constexpr std::size_t kE = 16384;

StaticGraph<kV, kE>& graph_storage() {
  static StaticGraph<kV, kE> g;
  return g;
}
PlannerStorage<kV>& planner_storage() {
  static PlannerStorage<kV> s;
  return s;
}
PlannerStorage<kV>& reference_storage() {
  static PlannerStorage<kV> s;
  return s;
}

struct Compared {
  bool found = false;
  std::uint32_t searches = 0;
  std::uint32_t reference_searches = 0;
};

// Plans with both searches and requires the same outcome.
Compared compare(const GraphView& g, StateId start, const std::vector<StateId>& accepting,
                 double alpha) {
  static PlanBuffer<2 * kV> plan;
  LassoReport report;
  const Status s = plan_lasso(g, LassoQuery{start, accepting, alpha}, planner_storage().workspace(),
                              plan, report);
  const ReferenceLasso want =
      reference_lasso(g, start, accepting, alpha, reference_storage().workspace());
  Compared out;
  out.reference_searches = want.cycle_searches;
  out.searches = report.cycle_searches;
  CHECK(report.accepting_reachable == want.reachable);
  if (!want.found) {
    CHECK(s == Status::kNotFound);
    return out;
  }
  REQUIRE(s == Status::kOk);
  out.found = true;
  CHECK(plan.state(plan.gamma()) == want.accepting);
  CHECK(plan.total_cost(alpha) == want.total);
  CHECK(plan.prefix_cost() == want.prefix);
  CHECK(plan.suffix_cost() == want.cycle);
  CHECK(report.cycle_searches <= want.cycle_searches);
  return out;
}

// A product-shaped graph: a w x h 4-connected grid (unit or random weights) times a ring of k ≥ 2
// automaton states; the step from (cell, q) reads the cell: at the cell of checkpoint q it moves
// to q + 1 (mod k), elsewhere it stays at q. Accepting: the states a step after checkpoint k − 1
// was read (automaton state 0 entered), so each accepting cycle visits all k checkpoints, like a
// patrol task's product; `layer` also makes every cell at automaton state 0 accepting while its
// checkpoint is elsewhere — a whole layer of accepting states, each one's cycle a patrol.
struct Product {
  TestGraph graph;
  std::vector<StateId> accepting;
};

Product patrol_product(std::mt19937& rng, std::uint32_t w, std::uint32_t h, std::uint32_t k,
                       bool real_weights, bool layer) {
  Product p;
  const std::uint32_t cells = w * h;
  p.graph.n = cells * k;
  std::vector<std::uint32_t> checkpoint(k);
  for (auto& c : checkpoint) c = std::uniform_int_distribution<std::uint32_t>(0, cells - 1)(rng);
  std::uniform_real_distribution<float> weight(0.5f, 2.0f);
  std::vector<char> accepting(p.graph.n, 0);
  for (std::uint32_t q = 0; q < k; ++q)
    for (std::uint32_t cell = 0; cell < cells; ++cell) {
      const std::uint32_t x = cell % w, y = cell / w;
      const std::uint32_t next_q = cell == checkpoint[q] ? (q + 1) % k : q;
      const auto add = [&](std::uint32_t to_cell) {
        const float wt = real_weights ? weight(rng) : 1.0f;
        const StateId to = next_q * cells + to_cell;
        p.graph.edges.push_back({q * cells + cell, to, wt, kNoRequirement});
        if (q == k - 1 && next_q == 0) accepting[to] = 1;
      };
      if (x > 0) add(cell - 1);
      if (x + 1 < w) add(cell + 1);
      if (y > 0) add(cell - w);
      if (y + 1 < h) add(cell + w);
    }
  if (layer)
    for (std::uint32_t cell = 0; cell < cells; ++cell) accepting[cell] = 1;
  for (StateId v = 0; v < p.graph.n; ++v)
    if (accepting[v] != 0) p.accepting.push_back(v);
  return p;
}

}  // namespace

TEST_CASE("pruned lasso equals the exhaustive one on 3000 random graphs, α ∈ {0, ½, 1, 10}") {
  std::mt19937 rng(20261224);
  const double alphas[] = {0.0, 0.5, 1.0, 10.0};
  int found = 0;
  int fewer = 0;
  for (int i = 0; i < 3000; ++i) {
    CAPTURE(i);
    const WeightKind kind = i % 11 == 0  ? WeightKind::kZero
                            : i % 5 == 0 ? WeightKind::kReal
                            : i % 2 == 0 ? WeightKind::kSmallIntegers
                                         : WeightKind::kHalves;
    const std::uint32_t n = std::uniform_int_distribution<std::uint32_t>(1, 300)(rng);
    const std::uint32_t m = std::uniform_int_distribution<std::uint32_t>(0, 4 * n)(rng);
    const TestGraph t = random_graph(rng, n, m, kind, i % 6 == 0);
    REQUIRE(graph_storage().build(t.n, t.edges) == Status::kOk);
    const GraphView g = graph_storage().view();
    std::vector<StateId> accepting;
    const int one_in = std::uniform_int_distribution<int>(1, 8)(rng);
    for (std::uint32_t v = 0; v < n; ++v)
      if (std::uniform_int_distribution<int>(1, one_in)(rng) == 1) accepting.push_back(v);
    if (!accepting.empty() && i % 4 == 0) accepting.push_back(accepting.front());
    const StateId start = std::uniform_int_distribution<StateId>(0, n - 1)(rng);
    const double alpha = alphas[i % 4];
    CAPTURE(alpha);
    const Compared c = compare(g, start, accepting, alpha);
    found += c.found ? 1 : 0;
    fewer += c.searches < c.reference_searches ? 1 : 0;
  }
  MESSAGE(found << " of 3000 with a lasso, " << fewer << " with fewer cycle searches");
  CHECK(found > 1500);
  CHECK(fewer > 100);
}

TEST_CASE("pruned lasso on patrol-shaped products: same optimum, far fewer cycle searches") {
  std::mt19937 rng(4242);
  std::uint32_t searches = 0;
  std::uint32_t reference = 0;
  for (int i = 0; i < 24; ++i) {
    CAPTURE(i);
    const std::uint32_t w = std::uniform_int_distribution<std::uint32_t>(4, 20)(rng);
    const std::uint32_t h = std::uniform_int_distribution<std::uint32_t>(4, 20)(rng);
    const std::uint32_t k = std::uniform_int_distribution<std::uint32_t>(2, 5)(rng);
    const Product p = patrol_product(rng, w, h, k, i % 3 == 0, i % 4 < 2);
    REQUIRE(graph_storage().build(p.graph.n, p.graph.edges) == Status::kOk);
    const GraphView g = graph_storage().view();
    const StateId start = std::uniform_int_distribution<StateId>(0, p.graph.n - 1)(rng);
    const Compared c = compare(g, start, p.accepting, i % 2 == 0 ? 10.0 : 1.0);
    CHECK(c.found);
    searches += c.searches;
    reference += c.reference_searches;
  }
  MESSAGE(searches << " cycle searches against " << reference << " exhaustive");
  CHECK(searches * 2 < reference);
}
