// A 100×100 4-connected grid (10,000 regions) × a 3-state automaton: the planner on the size of
// the grid-map benchmark, checked against reference searches.
#include <doctest/doctest.h>

#include <memory>
#include <vector>

#include "shared/planner/horizon.h"
#include "shared/planner/lasso.h"
#include "tests/shared/planner/support.h"

using namespace couplet;
using namespace couplet::planner;
using namespace couplet::planner::testing;

namespace {

constexpr std::uint32_t kSide = 100;
constexpr std::uint32_t kCells = kSide * kSide;
constexpr std::uint32_t kQ = 3;
constexpr std::size_t kV = kCells * kQ;
constexpr std::size_t kE = kV * 6;

// Propositions of the made-up task "GF (a ∧ F (b ∧ o))", o remote (a partner holds it):
// q0 waits for a, q1 waits for b (and needs o when leaving b), q2 (accepting) has just done both.
//   q0 → q0: ¬a   q0 → q1: a
//   q1 → q1: ¬b   q1 → q2: b ∧ o  (couple-edge, τ = {o} = requirement 0)
//   q2 → q0: ¬a   q2 → q1: a
struct Grid {
  std::vector<char> wall = std::vector<char>(kCells, 0);
  std::vector<char> a = std::vector<char>(kCells, 0);
  std::vector<char> b = std::vector<char>(kCells, 0);
  TestGraph product;
  std::vector<StateId> accepting;
};

std::uint32_t cell(std::uint32_t x, std::uint32_t y) {
  return y * kSide + x;
}
StateId state(std::uint32_t c, std::uint32_t q) {
  return c * kQ + q;
}

Grid make_grid() {
  Grid g;
  for (std::uint32_t y = 0; y < 90; ++y) g.wall[cell(50, y)] = 1;  // a wall with a gap at the top
  for (std::uint32_t x = 20; x < 80; ++x) g.wall[cell(x, 40)] = 1;
  g.a[cell(10, 80)] = 1;
  g.b[cell(90, 10)] = 1;
  g.b[cell(70, 95)] = 1;
  g.product.n = static_cast<std::uint32_t>(kV);
  const auto add = [&](std::uint32_t from_cell, std::uint32_t to_cell, float w) {
    const bool la = g.a[from_cell] != 0;
    const bool lb = g.b[from_cell] != 0;
    auto edge = [&](std::uint32_t qs, std::uint32_t qt, std::uint8_t req) {
      g.product.edges.push_back({state(from_cell, qs), state(to_cell, qt), w, req});
    };
    // Guards read the label of the region being left (docs/design.md §3.6).
    edge(0, la ? 1 : 0, kNoRequirement);
    if (lb)
      edge(1, 2, 0);
    else
      edge(1, 1, kNoRequirement);
    edge(2, la ? 1 : 0, kNoRequirement);
  };
  for (std::uint32_t y = 0; y < kSide; ++y)
    for (std::uint32_t x = 0; x < kSide; ++x) {
      const std::uint32_t c = cell(x, y);
      if (g.wall[c]) continue;
      add(c, c, 0.0f);  // waiting costs nothing
      if (x + 1 < kSide && !g.wall[cell(x + 1, y)]) {
        add(c, cell(x + 1, y), 1.0f);
        add(cell(x + 1, y), c, 1.0f);
      }
      if (y + 1 < kSide && !g.wall[cell(x, y + 1)]) {
        add(c, cell(x, y + 1), 1.0f);
        add(cell(x, y + 1), c, 1.0f);
      }
    }
  for (std::uint32_t c = 0; c < kCells; ++c)
    if (!g.wall[c]) g.accepting.push_back(state(c, 2));
  return g;
}

struct Storage {
  StaticGraph<kV, kE> graph;
  PlannerStorage<kV> planner;
  PlanBuffer<kMaxPlanLength> plan;
};

}  // namespace

TEST_CASE("grid product 100×100 × 3: the lasso is optimal and carries req where it leaves b") {
  const Grid grid = make_grid();
  REQUIRE(grid.product.edges.size() <= kE);
  auto storage = std::make_unique<Storage>();  // the host's one block at setup
  REQUIRE(storage->graph.build(grid.product.n, grid.product.edges) == Status::kOk);
  const GraphView g = storage->graph.view();
  const StateId start = state(cell(0, 0), 0);
  const double alpha = 1.0;
  LassoReport report;
  REQUIRE(plan_lasso(g, LassoQuery{start, grid.accepting, alpha}, storage->planner.workspace(),
                     storage->plan, report) == Status::kOk);
  const Plan& plan = storage->plan;

  // Reference: textbook Dijkstra for the prefix to every accepting state and for its cycle.
  const std::vector<double> prefix = reference_from(grid.product, start);
  double best = kInf;
  for (const StateId acc : grid.accepting) {
    if (prefix[acc] == kInf) continue;
    const std::vector<double> back = reference_dijkstra(grid.product, {Source{acc, 0.0}}, true);
    double cycle = kInf;
    for (std::uint32_t i = g.begin(acc); i < g.end(acc); ++i)
      cycle = std::min(cycle, static_cast<double>(g.weights[i]) + back[g.targets[i]]);
    best = std::min(best, prefix[acc] + alpha * cycle);
  }
  REQUIRE(best < kInf);
  CHECK(plan.total_cost(alpha) == best);
  CHECK(report.accepting_reachable >= 2);

  // A real lasso through a and b; req exactly at the states that leave b in q1.
  CHECK(plan.state(0) == start);
  CHECK(plan.state(plan.gamma()) % kQ == 2);
  bool saw_a = false;
  bool saw_b = false;
  for (std::uint32_t i = 0; i < plan.size(); ++i) {
    const StateId s = plan.state(i);
    const auto e = edge_between(g, s, plan.state(plan.next(i)));
    REQUIRE(e.has_value());
    const std::uint32_t c = s / kQ;
    CHECK(grid.wall[c] == 0);
    if (i >= plan.gamma()) {
      saw_a = saw_a || grid.a[c] != 0;
      saw_b = saw_b || grid.b[c] != 0;
    }
    const bool leaves_b_in_q1 = grid.b[c] != 0 && s % kQ == 1;
    CHECK((plan.requirement(i) == 0) == leaves_b_in_q1);
  }
  CHECK(saw_a);
  CHECK(saw_b);
  CHECK(plan.couple_edge_count() >= 2);  // one in the prefix, one per lap

  // The horizon from the start finds the first couple-edge and the cell before it.
  const Result<Horizon> h = plan_horizon(plan, HorizonQuery{0, 1.0, 1e6});
  REQUIRE(h.ok());
  REQUIRE(h->request.has_value());
  CHECK(grid.b[plan.state(h->request->index) / kQ] != 0);
  CHECK(plan.next(h->request->wait_index) == h->request->index);
  CHECK(h->request->wait_time == *plan_walk_cost(plan, 0, h->request->wait_index));
}
